// A small schema language for bladesail's JSON inputs.
//
// One schema definition drives three things: the checks of `bladesail
// validate` (every issue reported with its JSON pointer), the defaults filled in
// before a loader reads a document, and the key tables of docs/file-formats.md.
// Loaders therefore never invent a default of their own: they read a document
// that `complete()` has checked and filled in.
//
// Conventions
//  * Units are part of the key name (`radius_m`, `wind_speed_kt`). A number
//    field whose name has no unit suffix must be marked `.dimensionless()`; a
//    test walks every schema and enforces this. `unit_of_key()` maps suffixes to
//    the unit shown in the documentation.
//  * Objects are closed: an unknown key is an error, with a did-you-mean
//    suggestion when a known key is close.
//  * Paths (`path()`) are relative to the folder of the file that holds them.
//
// Building a schema:
//   using namespace bladesail::schema;   // in .cpp files only
//   Node hub = object("Rotor hub.", {
//       required("radius_m", number("Rotor radius.").positive()),
//       optional("turning", choice("Sense of rotation seen from above.",
//                                  {"counterclockwise", "clockwise"}),
//                "counterclockwise"),
//   });
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace bladesail::schema {

/// Where a check happens: the file being checked and how to check files it refers to.
struct Context {
  std::filesystem::path file;      ///< The file being checked (for messages and relative paths).
  std::filesystem::path base_dir;  ///< Folder that relative paths are resolved against.
  /// Checks a referenced JSON input of the given kind and appends its issues.
  /// Unset: references are only checked for existence.
  std::function<void(const std::filesystem::path&, const std::string& kind,
                     std::vector<InputIssue>&)>
      check_reference;
};

/// Collects issues while walking a document.
class Report {
 public:
  Report(const Context& context, std::vector<InputIssue>& issues)
      : context_(context), issues_(issues) {}
  void add(const std::string& pointer, std::string message) const;
  const Context& context() const { return context_; }
  std::vector<InputIssue>& issues() const { return issues_; }

 private:
  const Context& context_;
  std::vector<InputIssue>& issues_;
};

/// A semantic check beyond the type rules (monotonic stations, cross-field rules).
/// `pointer` is the pointer of `value`; report issues through `report`.
struct Check {
  std::string doc;  ///< Shown in the documentation, e.g. "stations increase strictly".
  std::function<void(const nlohmann::json& value, const std::string& pointer, const Report& report)>
      run;
};

enum class Type { kNumber, kInteger, kBoolean, kString, kPath, kObject, kArray, kVariant, kMap };

struct Field;

/// A schema node. Build with the free functions below and refine with the
/// chainable setters; nodes are plain values and may be reused.
struct Node {
  // Defined in schema.cpp, where Node is complete: clang otherwise evaluates the
  // implicit constructor's noexcept inside this class, on the incomplete
  // std::pair<std::string, Node> of `alternatives`, and rejects the header.
  Node();

  Type type = Type::kObject;
  std::string doc;

  // Numbers and integers.
  std::optional<double> minimum, maximum;
  bool exclusive_minimum = false, exclusive_maximum = false;
  bool is_dimensionless = false;

  // Strings with a fixed set of values.
  std::vector<std::string> choices;

  // Paths: the kind of JSON input the path must hold ("" = any existing file).
  std::string reference_kind;

  // Arrays (items) and maps (values).
  std::shared_ptr<const Node> items;
  std::size_t min_items = 0;
  std::size_t max_items = std::numeric_limits<std::size_t>::max();

  // Objects.
  std::vector<Field> fields;

  // Variants: objects discriminated by a string key, e.g. {"type": "linear", ...}.
  std::string tag_key;
  std::vector<std::pair<std::string, Node>> alternatives;

  std::vector<Check> checks;

  Node& positive();
  Node& nonnegative();
  Node& at_least(double lo);
  Node& above(double lo);
  Node& at_most(double hi);
  Node& below(double hi);
  Node& in_range(double lo, double hi);
  Node& dimensionless();
  Node& items_between(std::size_t lo, std::size_t hi);
  Node& at_least_items(std::size_t lo);
  Node& check(Check c);
  Node& refers_to(std::string kind);
};

struct Field {
  std::string name;
  Node node;
  bool required = false;
  std::optional<nlohmann::json> default_value;  ///< Filled in by complete() when absent.
  std::string absent_means;  ///< For optional fields without a default: what absence means.
};

// Leaf builders.
Node number(std::string doc);
Node integer(std::string doc);
Node boolean(std::string doc);
Node string(std::string doc);
Node choice(std::string doc, std::vector<std::string> choices);
Node path(std::string doc);
// Containers.
Node array(Node items, std::string doc);
Node object(std::string doc, std::vector<Field> fields);
/// A map from free-form keys to values of one schema (e.g. a "sources" block).
Node map_of(Node values, std::string doc);
/// An object whose `tag_key` member selects one of the alternatives' fields.
Node variant(std::string tag_key, std::string doc,
             std::vector<std::pair<std::string, Node>> alternatives);

Field required(std::string name, Node node);
Field optional(std::string name, Node node, nlohmann::json default_value);
/// Optional without default: the loader treats absence as `absent_means` says.
Field optional_absent(std::string name, Node node, std::string absent_means);

/// Appends every issue of `value` against `node` (never throws for bad input).
void validate(const nlohmann::json& value, const Node& node, const Context& context,
              std::vector<InputIssue>& issues, const std::string& pointer = "");

/// Returns `value` with every absent defaulted field filled in. `value` must
/// be valid; invalid parts are copied unchanged.
nlohmann::json with_defaults(const nlohmann::json& value, const Node& node);

/// validate() then with_defaults(); throws InputError listing every issue.
nlohmann::json complete(const nlohmann::json& value, const Node& node, const Context& context);

/// The unit a key's suffix names ("radius_m" -> "m"), or nullopt if none.
std::optional<std::string> unit_of_key(std::string_view key);

/// Markdown key tables for the documentation, one row per key, nested keys as
/// JSON pointers relative to the document root.
std::string markdown(const Node& node, const std::string& title);

/// `pointer` extended by the member `key`, escaped as RFC 6901 requires ("a/b" -> "a~1b").
std::string child_pointer(const std::string& pointer, const std::string& key);

/// Levenshtein distance, used for did-you-mean suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Context for a document read from `file` (relative paths resolve beside it).
Context context_for_file(const std::filesystem::path& file);

// Common checks.
/// The numbers at member `key` of the array's items increase strictly.
Check strictly_increasing(std::string key);

}  // namespace bladesail::schema
