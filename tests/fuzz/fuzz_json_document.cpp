// The body of the JSON harnesses (fuzz_json_kind.cpp gives the kind): one
// JSON input kind through the path `bladesail validate` and the loaders take:
// parsing, schema validation (with the files the document refers to),
// completion with defaults and, for the kinds whose builder does no physics,
// the builder.
//
// The document is read as if it were <base>/fuzz_input.json, so relative
// paths in the seeds (the bundled files) resolve to the bundled data.
// Properties checked on every valid document:
//  * complete() accepts what validate_text() accepted, and is idempotent:
//    complete(complete(x)) == complete(x);
//  * the builder raises at most an InputError.
#include <cstdlib>

#include "aero/airfoil.hpp"
#include "aero/section_driver.hpp"
#include "cli/input_kinds.hpp"
#include "core/json_file.hpp"
#include "core/schema.hpp"
#include "fuzz_json_document.hpp"
#include "fuzz_support.hpp"
#include "rotor/rotor.hpp"

namespace {

using bladesail::InputError;
using nlohmann::json;

void build(const std::string& kind, const json& completed, const std::filesystem::path& file) {
  const std::filesystem::path base = file.parent_path();
  if (kind == "rotor") {
    (void)bladesail::rotor::rotor_from_json(completed, base);
  } else if (kind == "airfoil") {
    (void)bladesail::aero::airfoil_from_json(completed, base, file.string());
  } else if (kind == "section") {
    (void)bladesail::aero::section_case_from_json(completed, base, file.string());
  }
}

}  // namespace

void bladesail::fuzz::json_document(const std::string& kind, const std::filesystem::path& file,
                                    const std::uint8_t* data, std::size_t size) {
  namespace bs = bladesail;
  const std::string text = bs::fuzz::text_of(data, size);
  if (!bs::cli::validate_text(text, file, kind).empty()) return;
  // Valid: the loaders' own path must accept it too, and agree with itself.
  const bs::cli::InputKind* k = bs::cli::find_kind(kind);
  const bs::schema::Context context = bs::schema::context_for_file(file);
  const json doc = bs::parse_json_text(text, file.string());
  const json once = bs::schema::complete(doc, k->schema(), context);
  const json twice = bs::schema::complete(once, k->schema(), context);
  if (once != twice) std::abort();
  bs::fuzz::expect_input_error_or_success([&] { build(kind, once, file); });
}
