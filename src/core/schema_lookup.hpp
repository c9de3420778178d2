// Looking up the schema of one value of a document: which schema::Node
// describes the value a JSON pointer addresses, and the range that node
// allows. A design study uses it to check a design variable's bounds against
// the schema range of the value it sets (optim/study.hpp).
//
// Defined in schema.cpp (beside the range rules validation applies), declared
// apart so that the many files including schema.hpp do not depend on it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/schema.hpp"

namespace bladesail::schema {

/// The schema node that describes the value at `pointer` (RFC 6901) of
/// `document`, a document valid against `root` (e.g. completed): follows object
/// fields, array items, map values and, in a variant, the alternative the
/// document's tag selects. nullptr if the pointer is malformed or leaves the
/// document or the schema (a variant's tag key itself has no node).
const Node* node_at(const Node& root, const nlohmann::json& document, const std::string& pointer);

/// Whether `x` is finite and lies in the range of a number or integer node (its
/// minimum and maximum, exclusive or not; no range: every finite x).
bool accepts_number(const Node& node, double x);

/// The range of a number or integer node as validation messages say it: "a
/// number in [0, 1]", "a positive number", "a number".
std::string range_description(const Node& node);

}  // namespace bladesail::schema
