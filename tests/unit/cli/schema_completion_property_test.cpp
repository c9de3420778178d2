// Schema completion (core/schema complete()) over mutations of every bundled
// document of every kind: members removed anywhere, numbers changed, array
// items dropped. Whatever the mutation, complete() either raises an
// InputError or returns a document that
//  * is valid again and a fixed point: complete(complete(x)) == complete(x);
//  * keeps every value x gave (completion only adds defaults).
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/input_kinds.hpp"
#include "core/json_file.hpp"
#include "core/schema.hpp"
#include "support/property.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::coin;
using testing::for_all_cases;
using testing::Rng;
using testing::uniform;
using testing::uniform_int;

struct Bundled {
  fs::path file;
  json doc;
  const InputKind* kind;
};

const std::vector<Bundled>& bundled_documents() {
  static const std::vector<Bundled> kDocs = [] {
    std::vector<Bundled> docs;
    const fs::path root = BLADESAIL_SOURCE_DIR;
    // The fuzz seeds are written for the folder the JSON harnesses read them in.
    const std::vector<std::pair<const char*, const char*>> dirs{
        {"data/rotors", "data/rotors"},
        {"data/airfoils", "data/airfoils"},
        {"data/verification", "data/verification"},
        {"studies/examples", "studies/examples"},
        {"tests/fuzz/seeds", "studies/examples"}};
    for (const auto& [dir, as_if_in] : dirs) {
      for (const auto& entry : fs::directory_iterator(root / dir)) {
        if (entry.path().extension() != ".json") continue;
        json doc = read_json_file(entry.path());
        const InputKind* kind = doc.contains("kind") && doc["kind"].is_string()
                                    ? find_kind(doc["kind"].get<std::string>())
                                    : nullptr;
        const fs::path file = root / as_if_in / entry.path().filename();
        if (kind != nullptr) docs.push_back({file, std::move(doc), kind});
      }
    }
    return docs;
  }();
  return kDocs;
}

/// One random change somewhere in `v` (recursing into a random child).
void mutate(json& v, Rng& rng) {
  if (v.is_number()) {
    v = coin(rng) ? json(uniform(rng, -1e3, 1e3)) : json(uniform_int(rng, -3, 30));
    return;
  }
  if (!(v.is_object() || v.is_array()) || v.empty()) return;
  const std::size_t i =
      static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(v.size()) - 1));
  auto child = v.begin();
  std::advance(child, static_cast<std::ptrdiff_t>(i));
  if (coin(rng, 0.3)) {
    v.is_object() ? (void)v.erase(child.key()) : v.erase(i);  // remove the member / item
  } else {
    mutate(*child, rng);
  }
}

/// Every value of `x` is in `completed` at the same pointer (containers may have grown).
void expect_kept(const json& x, const json& completed) {
  const json flat = x.flatten();  // a named value: items() refers into it
  for (const auto& [pointer, leaf] : flat.items()) {
    const json::json_pointer p(pointer);
    if (leaf.is_null() && !x.at(p).is_null()) continue;  // an empty container, maybe filled
    ASSERT_TRUE(completed.contains(p)) << pointer << " lost by completion";
    EXPECT_EQ(completed.at(p), leaf) << pointer << " changed by completion";
  }
}

TEST(SchemaCompletionProperty, MutatedBundledDocumentsCompleteToAFixedPoint) {
  const auto& docs = bundled_documents();
  ASSERT_GE(docs.size(), 20u);
  int valid = 0, invalid = 0;
  for_all_cases([&](Rng& rng) {
    const Bundled& b =
        docs[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(docs.size()) - 1))];
    SCOPED_TRACE(b.file.string());
    json x = b.doc;
    for (int k = uniform_int(rng, 0, 3); k > 0; --k) mutate(x, rng);
    const schema::Context context = schema::context_for_file(b.file);
    json once;
    try {
      once = schema::complete(x, b.kind->schema(), context);
    } catch (const InputError& e) {
      ++invalid;
      EXPECT_FALSE(e.issues().empty());
      return;
    }
    ++valid;
    std::vector<InputIssue> issues;
    schema::validate(once, b.kind->schema(), context, issues);
    EXPECT_TRUE(issues.empty()) << "completed document invalid: " << issues.front().str();
    EXPECT_EQ(schema::complete(once, b.kind->schema(), context), once);
    expect_kept(x, once);
  });
  // Not vacuous: both outcomes occur often.
  EXPECT_GE(valid, testing::property_cases() / 10);
  EXPECT_GE(invalid, testing::property_cases() / 10);
}

TEST(SchemaCompletionProperty, EveryBundledDocumentIsAFixedPoint) {
  std::size_t filled = 0;
  for (const Bundled& b : bundled_documents()) {
    const schema::Context context = schema::context_for_file(b.file);
    const json once = schema::complete(b.doc, b.kind->schema(), context);
    EXPECT_EQ(schema::complete(once, b.kind->schema(), context), once) << b.file;
    filled += once != b.doc ? 1 : 0;
  }
  // The documents rely on defaults, so the fixed point is not the trivial one.
  EXPECT_GE(filled, bundled_documents().size() / 2);
}

}  // namespace
}  // namespace bladesail::cli
