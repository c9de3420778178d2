#include "cli/input_kinds.hpp"

#include <algorithm>

#include "aero/airfoil.hpp"
#include "aero/section_schema.hpp"
#include "analysis/case_schema.hpp"
#include "analysis/shol.hpp"
#include "core/csv_table.hpp"
#include "core/json_file.hpp"
#include "environment/airwake_grid.hpp"
#include "environment/environment_loader.hpp"
#include "operation/operation_loader.hpp"
#include "optim/regression.hpp"
#include "optim/regression_schema.hpp"
#include "optim/study.hpp"
#include "optim/study_schema.hpp"
#include "rotor/rotor.hpp"

namespace bladesail::cli {

namespace {

using nlohmann::json;

/// A CSV data table a path may refer to, with the columns it must have.
struct DataKind {
  std::string name;
  std::vector<std::string> columns;
  /// Full check of the file (replaces the column check when set).
  void (*check)(const std::filesystem::path&, std::vector<InputIssue>&) = nullptr;
};

const std::vector<DataKind>& data_kinds() {
  static const std::vector<DataKind> kKinds{
      {"airfoil_table", {"alpha_deg", "cl", "cd", "cm"}},
      {"profile", {"time_s", "rotor_speed_pct"}, &operation::check_profile_file},
      {"airwake",
       {"spot", "direction_deg", "x_m", "y_m", "u_over_V", "v_over_V", "w_over_V"},
       &environment::check_airwake_file},
      {"spectrum", {"frequency_hz", "psd"}, &environment::check_spectrum_file},
  };
  return kKinds;
}

void check_data_file(const std::filesystem::path& file, const DataKind& kind,
                     std::vector<InputIssue>& issues) {
  if (kind.check != nullptr) return kind.check(file, issues);
  try {
    const CsvTable table = CsvTable::read(file);
    for (const auto& c : kind.columns) {
      if (!table.has_column(c)) {
        issues.push_back(
            {file.string(), "", "missing column \"" + c + "\" of a " + kind.name + " table"});
      }
    }
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
}

void check_file(const std::filesystem::path& file, const std::string& expected_kind, int depth,
                std::vector<InputIssue>& issues);
/// check_file() after the file has been read and parsed.
void check_document(const json& doc, const std::filesystem::path& file,
                    const std::string& expected_kind, int depth, std::vector<InputIssue>& issues);

/// A valid case or SHOL file is also loaded, as `run` and `shol` would load
/// it: the checks that need the rotor and the data (bounded work,
/// analysis/work_limits.hpp; whether a case's airwake data cover its wind)
/// then fail in `validate` too. A study is loaded as `study` will load it:
/// its pointers, bounds and expanded cases are checked against the base
/// documents (optim/study.hpp). A regression file is loaded with its study
/// and its names checked against the study's design variables
/// (optim/regression.hpp).
void check_work(const std::filesystem::path& file, const std::string& kind,
                std::vector<InputIssue>& issues) {
  try {
    if (kind == "case") (void)analysis::load_case(file);
    if (kind == "shol") (void)analysis::load_shol(file);
    if (kind == "study") (void)optim::load_study(file);
    if (kind == "regression") (void)optim::load_regression(file);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
}

/// "a rotor", "an airfoil".
std::string with_article(const std::string& kind) {
  const bool vowel = !kind.empty() && std::string("aeiou").find(kind[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + kind;
}

schema::Context context_with_references(const std::filesystem::path& file, int depth) {
  schema::Context context = schema::context_for_file(file);
  context.check_reference = [depth](const std::filesystem::path& ref, const std::string& kind,
                                    std::vector<InputIssue>& out) {
    check_file(ref, kind, depth + 1, out);
  };
  return context;
}

void check_file(const std::filesystem::path& file, const std::string& expected_kind, int depth,
                std::vector<InputIssue>& issues) {
  for (const auto& dk : data_kinds()) {
    if (dk.name == expected_kind) return check_data_file(file, dk, issues);
  }
  if (depth > 8) {
    issues.push_back({file.string(), "", "files refer to each other more than 8 levels deep"});
    return;
  }
  if (!expected_kind.empty() && file.extension() == ".csv") {
    issues.push_back(
        {file.string(), "",
         "expected " + with_article(expected_kind) + " file (JSON) here, got a CSV table"});
    return;
  }
  json doc;
  try {
    doc = read_json_file(file);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    return;
  }
  check_document(doc, file, expected_kind, depth, issues);
}

void check_document(const json& doc, const std::filesystem::path& file,
                    const std::string& expected_kind, int depth, std::vector<InputIssue>& issues) {
  std::vector<std::string> names;
  for (const auto& k : input_kinds()) names.push_back(k.name);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
  if (!doc.is_object() || !doc.contains("kind")) {
    issues.push_back({file.string(), "", "missing required key \"kind\" (one of " + list + ")"});
    return;
  }
  const InputKind* kind =
      doc["kind"].is_string() ? find_kind(doc["kind"].get<std::string>()) : nullptr;
  if (kind == nullptr) {
    issues.push_back(
        {file.string(), "/kind", "expected one of " + list + ", got " + doc["kind"].dump()});
    return;
  }
  if (!expected_kind.empty() && kind->name != expected_kind) {
    issues.push_back({file.string(), "/kind",
                      "expected " + with_article(expected_kind) + " file here, got kind \"" +
                          kind->name + "\""});
    return;
  }
  const std::size_t before = issues.size();
  schema::validate(doc, kind->schema(), context_with_references(file, depth), issues);
  if (issues.size() == before) check_work(file, kind->name, issues);
}

}  // namespace

const std::vector<InputKind>& input_kinds() {
  static const std::vector<InputKind> kKinds{
      {"rotor", "Rotor files (kind \"rotor\")", &rotor::rotor_schema},
      {"case", "Case files (kind \"case\")", &analysis::case_schema},
      {"shol", "SHOL files (kind \"shol\")", &analysis::shol_schema},
      {"study", "Study files (kind \"study\")", &optim::study_schema},
      {"regression", "Regression files (kind \"regression\")", &optim::regression_schema},
      {"airfoil", "Airfoil descriptors (kind \"airfoil\")", &aero::airfoil_schema},
      {"section", "Section driver files (kind \"section\")", &aero::section_schema},
  };
  return kKinds;
}

const InputKind* find_kind(std::string_view name) {
  const auto& kinds = input_kinds();
  const auto it =
      std::find_if(kinds.begin(), kinds.end(), [&](const InputKind& k) { return k.name == name; });
  return it == kinds.end() ? nullptr : &*it;
}

std::vector<InputIssue> validate_file(const std::filesystem::path& file) {
  std::vector<InputIssue> issues;
  check_file(file, "", 0, issues);
  return issues;
}

std::vector<InputIssue> validate_text(const std::string& text, const std::filesystem::path& file,
                                      const std::string& expected_kind) {
  std::vector<InputIssue> issues;
  try {
    check_document(parse_json_text(text, file.string()), file, expected_kind, 0, issues);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
  return issues;
}

std::string file_formats_markdown() {
  std::string out;
  for (const auto& k : input_kinds()) out += schema::markdown(k.schema(), k.title) + "\n";
  out +=
      "### Data tables (CSV)\n\nReferenced by paths in the files above. A header row of "
      "column names, then numbers; lines starting with `#` are comments.\n\n"
      "| table | required columns |\n|---|---|\n";
  for (const auto& dk : data_kinds()) {
    std::string cols;
    for (const auto& c : dk.columns) cols += (cols.empty() ? "`" : ", `") + c + "`";
    out += "| " + dk.name + " | " + cols + " |\n";
  }
  return out;
}

}  // namespace bladesail::cli
