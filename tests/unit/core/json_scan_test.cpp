// JSON numbers outside the double range and duplicate keys are input errors
// with their line and column (nlohmann aborts on the first and silently keeps
// the last value on the second).
#include "core/json_scan.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_file.hpp"

namespace bladesail {
namespace {

/// The issues parse_json_text raises for `text` (empty if it parses).
std::vector<InputIssue> issues_of(const std::string& text) {
  try {
    (void)parse_json_text(text, "doc.json");
  } catch (const InputError& e) {
    return e.issues();
  }
  return {};
}

TEST(JsonNumbers, OutOfRangeNumbersNameLineColumnAndPointer) {
  for (const char* number : {"1e400", "-1e400", "123456789e301"}) {
    const std::string text = std::string("{\n  \"a\": {\"b\": [1,\n    ") + number + "]}\n}";
    const auto issues = issues_of(text);
    ASSERT_EQ(issues.size(), 1u) << number;
    EXPECT_EQ(issues[0].file, "doc.json");
    EXPECT_EQ(issues[0].pointer, "/a/b/1");
    EXPECT_NE(issues[0].message.find("line 3, column 5"), std::string::npos) << issues[0].message;
    EXPECT_NE(issues[0].message.find(number), std::string::npos) << issues[0].message;
    EXPECT_NE(issues[0].message.find("outside the range of a double"), std::string::npos);
  }
}

TEST(JsonNumbers, LargeFiniteAndUnderflowingNumbersAreAccepted) {
  EXPECT_TRUE(issues_of("[1.7e308, -1.7e308, 1e-400, 0.5]").empty());
  EXPECT_EQ(parse_json_text("[1e-400]", "x")[0].get<double>(), 0.0);
}

TEST(JsonDuplicateKeys, TopLevelDuplicateNamesBothPositions) {
  const auto issues =
      issues_of("{\n  \"name\": \"a\",\n  \"kind\": \"case\",\n    \"name\": \"b\"\n}");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "");
  EXPECT_NE(issues[0].message.find("duplicate key \"name\" in the top-level object"),
            std::string::npos)
      << issues[0].message;
  EXPECT_NE(issues[0].message.find("first at line 2, column 3, again at line 4, column 5"),
            std::string::npos)
      << issues[0].message;
}

TEST(JsonDuplicateKeys, NestedObjectsAndArraysOfObjectsGiveThePointer) {
  const std::string text =
      "{\"a\": {\"x\": 1, \"y\": {\"x\": 2}},\n"
      " \"b\": [{\"k\": 1}, {\"k\": 2, \"j\": [], \"k\": 3}],\n"
      " \"c/d\": {\"z\": {}, \"z\": null}}";
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].pointer, "/b/1");
  EXPECT_NE(issues[0].message.find("\"k\" in the object at /b/1: first at line 2, column 19, "
                                   "again at line 2, column 36"),
            std::string::npos)
      << issues[0].message;
  EXPECT_EQ(issues[1].pointer, "/c~1d");
}

TEST(JsonDuplicateKeys, KeysAreComparedAfterDecodingEscapes) {
  EXPECT_EQ(issues_of(R"({"ab": 1, "a\u0062": 2})").size(), 1u);
  EXPECT_EQ(issues_of(R"({"a\"b": 1, "a\u0022b": 2})").size(), 1u);
  EXPECT_EQ(issues_of("{\"\\ud83d\\ude00\": 1, \"\xF0\x9F\x98\x80\": 2}").size(), 1u);
  EXPECT_EQ(issues_of(R"({"a\/b": 1, "a/b": 2})").size(), 1u);
  // Different keys, and equal keys in different objects, are fine.
  EXPECT_TRUE(issues_of(R"({"ab": 1, "a\u0063": 2, "s": "{\"ab\": 1, \"ab\": 2}"})").empty());
  EXPECT_TRUE(issues_of(R"([{"a": 1}, {"a": 2}, {"b": {"a": 3}, "a": 4}])").empty());
}

TEST(JsonDuplicateKeys, ReadingAFileNamesTheFile) {
  const auto file = std::filesystem::temp_directory_path() / "bladesail_dup_keys.json";
  std::ofstream(file) << "{\"kind\": \"rotor\", \"kind\": \"case\"}";
  try {
    (void)read_json_file(file);
    ADD_FAILURE() << "duplicate key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).file, file.string());
  }
  std::filesystem::remove(file);
}

TEST(JsonScan, DeepNestingDoesNotRecurse) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_TRUE(scan_json_text(deep, "x").empty());
}

}  // namespace
}  // namespace bladesail
