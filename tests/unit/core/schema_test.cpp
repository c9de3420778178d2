// The schema language: type rules, ranges, unknown keys with suggestions,
// defaults, variants and checks, each against a hand-written expectation.
#include "core/schema.hpp"
#include "core/schema_lookup.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace bladesail::schema {
namespace {

using nlohmann::json;

Node example() {
  Node stations =
      array(object("Station.", {required("r_over_R", number("r.").in_range(0, 1))}), "Stations.")
          .at_least_items(2);
  stations.check(strictly_increasing("r_over_R"));
  return object(
      "Root.",
      {
          required("radius_m", number("Radius.").positive()),
          optional("turning", choice("Sense.", {"counterclockwise", "clockwise"}),
                   "counterclockwise"),
          optional("blades", integer("Blades.").in_range(1, 12), 3),
          optional_absent("note", string("Note."), "no note"),
          optional("stations", stations, json::array({{{"r_over_R", 0.0}}, {{"r_over_R", 1.0}}})),
          optional(
              "airwake",
              variant("type", "Airwake.",
                      {{"horizontal", object("H.", {})},
                       {"linear", object("L.", {optional("gust_factor",
                                                         number("k.").dimensionless(), 0.2)})}}),
              json{{"type", "horizontal"}}),
      });
}

std::vector<InputIssue> issues_of(const json& doc) {
  std::vector<InputIssue> issues;
  Context context;
  context.file = "test.json";
  validate(doc, example(), context, issues);
  return issues;
}

TEST(Schema, ValidDocumentHasNoIssues) { EXPECT_TRUE(issues_of(json{{"radius_m", 7.6}}).empty()); }

TEST(Schema, WrongTypeNamesPointerExpectationAndValue) {
  const auto issues = issues_of(json{{"radius_m", "7.6"}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].str(), "test.json: /radius_m: expected a positive number, got \"7.6\"");
}

TEST(Schema, RangesAreChecked) {
  EXPECT_EQ(issues_of(json{{"radius_m", -2}})[0].message, "expected a positive number, got -2");
  EXPECT_EQ(issues_of(json{{"radius_m", 1}, {"blades", 13}})[0].message,
            "expected an integer in [1, 12], got 13");
  EXPECT_EQ(issues_of(json{{"radius_m", 1}, {"blades", 2.5}})[0].message,
            "expected an integer in [1, 12], got 2.5");
}

TEST(Schema, UnknownKeySuggestsTheClosestKnownKey) {
  const auto issues = issues_of(json{{"radius_m", 1}, {"radious_m", 2}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/radious_m");
  EXPECT_EQ(issues[0].message, "unknown key \"radious_m\"; did you mean \"radius_m\"?");
}

TEST(Schema, UnknownKeyFarFromAnyListsTheAllowedKeys) {
  const auto issues = issues_of(json{{"radius_m", 1}, {"zzzzzzzz", 2}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("allowed here: \"radius_m\""), std::string::npos);
}

TEST(Schema, MissingRequiredKeyIsReportedAtItsParent) {
  const auto issues = issues_of(json::object());
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/");
  EXPECT_EQ(issues[0].message, "missing required key \"radius_m\" (Radius.)");
}

TEST(Schema, ChoiceSuggestsTheClosestValue) {
  const auto issues = issues_of(json{{"radius_m", 1}, {"turning", "clockwize"}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("did you mean \"clockwise\"?"), std::string::npos);
}

TEST(Schema, StrictlyIncreasingCheckPointsAtTheOffendingItem) {
  const json doc{{"radius_m", 1},
                 {"stations", {{{"r_over_R", 0.0}}, {{"r_over_R", 0.5}}, {{"r_over_R", 0.4}}}}};
  const auto issues = issues_of(doc);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/stations/2/r_over_R");
}

TEST(Schema, ArrayLengthIsChecked) {
  const auto issues = issues_of(json{{"radius_m", 1}, {"stations", {{{"r_over_R", 0.0}}}}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "expected an array of at least 2 items, got 1");
}

TEST(Schema, VariantChecksTheSelectedAlternative) {
  EXPECT_TRUE(issues_of(json{{"radius_m", 1}, {"airwake", {{"type", "linear"}}}}).empty());
  auto issues = issues_of(json{{"radius_m", 1}, {"airwake", {{"type", "lineer"}}}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/airwake/type");
  EXPECT_NE(issues[0].message.find("did you mean \"linear\"?"), std::string::npos);
  // A key of another alternative is unknown here.
  issues =
      issues_of(json{{"radius_m", 1}, {"airwake", {{"type", "horizontal"}, {"gust_factor", 1}}}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/airwake/gust_factor");
}

TEST(Schema, DefaultsAreFilledInNestedObjectsAndVariants) {
  Context context;
  const json done =
      complete(json{{"radius_m", 1}, {"airwake", {{"type", "linear"}}}}, example(), context);
  EXPECT_EQ(done["turning"], "counterclockwise");
  EXPECT_EQ(done["blades"], 3);
  EXPECT_FALSE(done.contains("note"));
  EXPECT_EQ(done["airwake"]["gust_factor"], 0.2);
  EXPECT_EQ(done["stations"].size(), 2u);
}

TEST(Schema, CompleteThrowsWithEveryIssue) {
  Context context;
  context.file = "f.json";
  try {
    complete(json{{"radius_m", -1}, {"blades", 0}}, example(), context);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().size(), 2u);
  }
}

TEST(Schema, PointerTokensAreEscaped) {
  Node n = map_of(number("x").positive(), "Map.");
  std::vector<InputIssue> issues;
  validate(json{{"a/b~c", -1}}, n, Context{}, issues);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/a~1b~0c");
}

TEST(Schema, NonFiniteNumbersAreRejected) {
  std::vector<InputIssue> issues;
  validate(json(std::numeric_limits<double>::infinity()), number("x"), Context{}, issues);
  EXPECT_EQ(issues.size(), 1u);
}

TEST(Schema, EditDistanceIsLevenshtein) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("radius_m", "radius_m"), 0u);
}

TEST(Schema, UnitSuffixesMapToUnits) {
  EXPECT_EQ(unit_of_key("radius_m"), "m");
  EXPECT_EQ(unit_of_key("ei_flap_N_m2"), "N·m²");
  EXPECT_EQ(unit_of_key("mass_kg_per_m"), "kg/m");
  EXPECT_EQ(unit_of_key("rotor_speed_rad_per_s"), "rad/s");
  EXPECT_EQ(unit_of_key("lag_damper_N_m_s_per_rad"), "N·m·s/rad");
  EXPECT_EQ(unit_of_key("wind_speed_kt"), "kt");
  EXPECT_EQ(unit_of_key("retract_above_pct"), "%");
  EXPECT_FALSE(unit_of_key("gust_factor").has_value());
}

TEST(Schema, NodeAtFollowsObjectsArraysAndTheSelectedVariant) {
  const Node root = example();
  const json doc = {{"radius_m", 7.6},
                    {"stations", {{{"r_over_R", 0.0}}, {{"r_over_R", 1.0}}}},
                    {"airwake", {{"type", "linear"}, {"gust_factor", 0.3}}}};
  const Node* radius = node_at(root, doc, "/radius_m");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->doc, "Radius.");
  const Node* r = node_at(root, doc, "/stations/1/r_over_R");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->doc, "r.");
  EXPECT_TRUE(accepts_number(*r, 1.0));
  EXPECT_FALSE(accepts_number(*r, 1.5));
  EXPECT_EQ(range_description(*r), "a number in [0, 1]");
  const Node* gust = node_at(root, doc, "/airwake/gust_factor");
  ASSERT_NE(gust, nullptr);
  EXPECT_EQ(gust->doc, "k.");
  EXPECT_EQ(node_at(root, doc, "")->doc, "Root.");
  EXPECT_FALSE(accepts_number(*radius, 0.0));  // Positive: 0 excluded.
  EXPECT_FALSE(accepts_number(*radius, std::nan("")));
}

TEST(Schema, NodeAtIsNullWhenThePointerLeavesTheDocumentOrTheSchema) {
  const Node root = example();
  const json doc = {{"radius_m", 7.6},
                    {"stations", {{{"r_over_R", 0.0}}, {{"r_over_R", 1.0}}}},
                    {"airwake", {{"type", "horizontal"}}}};
  EXPECT_EQ(node_at(root, doc, "/stations/2/r_over_R"), nullptr);   // No third station.
  EXPECT_EQ(node_at(root, doc, "/stations/01/r_over_R"), nullptr);  // Leading zero.
  EXPECT_EQ(node_at(root, doc, "/airwake/gust_factor"), nullptr);   // Not in "horizontal".
  EXPECT_EQ(node_at(root, doc, "/airwake/type"), nullptr);          // The tag has no node.
  EXPECT_EQ(node_at(root, doc, "/blades"), nullptr);                // Not in the document.
  EXPECT_EQ(node_at(root, doc, "/radius_m/x"), nullptr);            // Below a leaf.
  EXPECT_EQ(node_at(root, doc, "radius_m"), nullptr);               // Malformed.
  EXPECT_EQ(node_at(root, doc, "/radius~2m"), nullptr);             // Bad escape.
}

}  // namespace
}  // namespace bladesail::schema
