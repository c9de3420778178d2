#include "core/json_patch.hpp"

#include <cmath>

#include "core/error.hpp"

namespace bladesail {

namespace {
/// How a non-number looks in a message.
std::string kind_of(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "true or false";
    case nlohmann::json::value_t::null:
      return "null";
    default:
      return "a number";
  }
}
}  // namespace

void patch_number(nlohmann::json& doc, const std::string& pointer, double value,
                  const std::string& file) {
  auto fail = [&](const std::string& why) { throw InputError(file, pointer, why); };
  if (!std::isfinite(value)) fail("cannot set a number that is not finite");
  nlohmann::json::json_pointer p;
  try {
    p = nlohmann::json::json_pointer(pointer);
  } catch (const nlohmann::json::exception&) {
    fail("malformed JSON pointer (expected \"\" or \"/key/...\", with ~0 for ~ and ~1 for /)");
  }
  // contains() is false for a missing key, an index out of range or a
  // non-numeric index: the pointer does not resolve, whatever the reason.
  bool resolves = false;
  try {
    resolves = doc.contains(p);
  } catch (const nlohmann::json::exception&) {
    resolves = false;  // e.g. an array index with a leading zero
  }
  if (!resolves) fail("no value at this pointer (expected a number to set)");
  nlohmann::json& target = doc.at(p);
  if (!target.is_number()) fail("expected a number to set here, found " + kind_of(target));
  target = value;
}

}  // namespace bladesail
