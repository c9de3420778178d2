// patch_number (core/json_patch) over generated documents: the patched pointer
// reads back the new value, every other leaf is unchanged, and a pointer that
// does not lead to a number is an InputError naming it, the document untouched.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_patch.hpp"
#include "support/property.hpp"

namespace bladesail {
namespace {

using nlohmann::json;
using testing::for_all_cases;
using testing::Rng;
using testing::uniform;
using testing::uniform_int;

/// Keys include the characters a pointer must escape ("/" as ~1, "~" as ~0).
std::string key(Rng& rng) {
  static const std::vector<std::string> kKeys{"a", "radius_m", "x/y", "t~1", "~", "", "0", "k k"};
  return kKeys[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(kKeys.size()) - 1))];
}

json document(Rng& rng, int depth) {
  const int pick = uniform_int(rng, 0, depth > 3 ? 3 : 5);
  switch (pick) {
    case 0:
      return uniform(rng, -1e3, 1e3);
    case 1:
      return uniform_int(rng, -5, 5);
    case 2:
      return testing::coin(rng) ? json("text") : json(true);
    case 3:
      return nullptr;
    case 4: {
      json a = json::array();
      for (int i = uniform_int(rng, 0, 4); i > 0; --i) a.push_back(document(rng, depth + 1));
      return a;
    }
    default: {
      json o = json::object();
      for (int i = uniform_int(rng, 0, 4); i > 0; --i) o[key(rng)] = document(rng, depth + 1);
      return o;
    }
  }
}

TEST(PatchNumberProperty, SetsExactlyTheTargetedNumber) {
  int patched = 0;
  for_all_cases([&](Rng& rng) {
    json doc = json::object({{"root", document(rng, 0)}, {"n", 1.5}});
    const json flat = doc.flatten();  // pointer -> leaf value
    std::vector<std::string> numbers;
    for (const auto& [pointer, leaf] : flat.items()) {
      if (leaf.is_number()) numbers.push_back(pointer);
    }
    ASSERT_FALSE(numbers.empty());  // "/n" at least
    const std::string target = numbers[static_cast<std::size_t>(
        uniform_int(rng, 0, static_cast<int>(numbers.size()) - 1))];
    const double value = uniform(rng, -1e6, 1e6);
    patch_number(doc, target, value);
    ++patched;
    EXPECT_EQ(doc.at(json::json_pointer(target)).get<double>(), value) << target;
    json after = doc.flatten();
    after.erase(target);
    json before = flat;
    before.erase(target);
    EXPECT_EQ(after, before) << "patching " << target << " changed another value";
  });
  EXPECT_EQ(patched, testing::property_cases());
}

TEST(PatchNumberProperty, RefusesPointersThatDoNotLeadToANumber) {
  int refused = 0;
  for_all_cases([&](Rng& rng) {
    const json original = json::object({{"root", document(rng, 0)}, {"s", "text"}});
    // Every inner node and non-number leaf, plus pointers that resolve to nothing.
    std::vector<std::string> bad{"/s", "/missing", "/root/missing/deeper", "root", "/s/0", "/~2"};
    const json flat = original.flatten();  // a named value: items() refers into it
    for (const auto& [pointer, leaf] : flat.items()) {
      if (!leaf.is_number()) bad.push_back(pointer);
      const auto slash = pointer.rfind('/');
      if (slash != std::string::npos && slash > 0) bad.push_back(pointer.substr(0, slash));
    }
    const std::string target =
        bad[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(bad.size()) - 1))];
    json doc = original;
    try {
      patch_number(doc, target, 1.0, "study.json");
      ADD_FAILURE() << "no error for " << target << " in " << original.dump();
    } catch (const InputError& e) {
      ++refused;
      ASSERT_EQ(e.issues().size(), 1u);
      EXPECT_EQ(e.issues()[0].file, "study.json");
      EXPECT_EQ(e.issues()[0].pointer, target);
      EXPECT_FALSE(e.issues()[0].message.empty());
    }
    EXPECT_EQ(doc, original) << "a refused patch changed the document";
  });
  EXPECT_EQ(refused, testing::property_cases());
}

TEST(PatchNumber, MessagesSayWhatIsWrong) {
  json doc = {{"a", {{"b", 2.0}}}, {"list", {1, 2}}, {"name", "x"}};
  auto message = [&](const std::string& pointer, double value) {
    try {
      patch_number(doc, pointer, value);
    } catch (const InputError& e) {
      return e.issues().at(0).message;
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("/a", 1.0), "expected a number to set here, found an object");
  EXPECT_EQ(message("/name", 1.0), "expected a number to set here, found a string");
  EXPECT_EQ(message("/a/c", 1.0), "no value at this pointer (expected a number to set)");
  EXPECT_EQ(message("/list/2", 1.0), "no value at this pointer (expected a number to set)");
  EXPECT_EQ(message("a/b", 1.0).substr(0, 23), "malformed JSON pointer ");
  EXPECT_EQ(message("/a/b", std::nan("")), "cannot set a number that is not finite");
  patch_number(doc, "/list/1", 7.0);
  EXPECT_EQ(doc["list"][1], 7.0);
}

}  // namespace
}  // namespace bladesail
