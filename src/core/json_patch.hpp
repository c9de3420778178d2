// Changing one number of a JSON document, addressed by a JSON pointer (RFC 6901),
// as a design study sets a design variable ("target": "/controls/collective_deg")
// in a case or rotor document before completing and loading it.
//
// The pointer must already lead to a number: a patch never creates keys or
// changes a value's type, so a mistyped target is an error, not a new key the
// schema would then reject far from its cause (or, worse, a silent default).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace bladesail {

/// Sets the number at `pointer` in `doc` to `value`. Throws InputError (`file`,
/// `pointer`, what is wrong) if the pointer is malformed, does not resolve, or
/// resolves to something other than a number, or if `value` is not finite;
/// `doc` is then unchanged.
void patch_number(nlohmann::json& doc, const std::string& pointer, double value,
                  const std::string& file = "");

}  // namespace bladesail
