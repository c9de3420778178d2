#include "report/document.hpp"

#include <ostream>
#include <string>
#include <vector>

#include "core/output_file.hpp"
#include "core/version.hpp"
#include "report/folders.hpp"
#include "report/section.hpp"

namespace bladesail::report {

namespace fs = std::filesystem;

namespace {

// Our own style: readable on screen, one section per printed page, nothing
// wider than the page.
constexpr const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1100px;
       padding: 0 1em; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; } h2 { border-bottom: 2px solid #446; padding-bottom: .2em; }
table { border-collapse: collapse; margin: .5em 0 1em; font-size: .9em; max-width: 100%; }
th, td { border: 1px solid #bbb; padding: .2em .5em; text-align: left; vertical-align: top;
         overflow-wrap: anywhere; }
th { background: #eef; } table.keys td.key { font-weight: bold; background: #f6f6fa; }
.pass { color: #060; } .fail { color: #a00; font-weight: bold; } .bound { color: #a60; }
.active { color: #a60; } .note { background: #fff4d6; border-left: 4px solid #e0a000;
        padding: .4em .8em; }
figure { margin: 1em 0; } figure svg { width: 100%; height: auto; max-width: 900px; }
figcaption { font-size: .9em; color: #444; } .folder, .files { font-size: .85em; }
nav ul { list-style: none; padding-left: 1.2em; }
@media print {
  body { margin: 0; max-width: none; }
  section.report-section { break-before: page; page-break-before: always; }
  nav { break-after: page; }
  figure, tr { break-inside: avoid; page-break-inside: avoid; }
  a { color: inherit; text-decoration: none; }
}
)";

/// One section to write: its folder node and anchor id, in document order.
struct Entry {
  const Folder* folder;
  std::string id;
};

void flatten(const Folder& f, std::vector<Entry>& out) {
  std::string id = "s";  // (not "s" + to_string(): GCC 12 warns falsely, -Wrestrict)
  id += std::to_string(out.size() + 1);
  out.push_back({&f, id});
  for (const Folder& child : f.children) flatten(child, out);
}

const std::string& id_of(const std::vector<Entry>& entries, const Folder& f) {
  for (const Entry& e : entries) {
    if (e.folder == &f) return e.id;
  }
  return entries.front().id;  // every folder of the tree is an entry
}

std::string folder_title(const Folder& f, const fs::path& root) {
  const fs::path rel = f.path.lexically_relative(root);
  const std::string where =
      rel.empty() || rel == "." ? f.path.filename().string() : rel.generic_string();
  return kind_name(f.kind) + ": " + where;
}

/// One item of the contents and, nested, its children's.
void contents_item(Html& html, const Folder& f, const std::vector<Entry>& entries,
                   const fs::path& root) {
  html.open("li");
  html.element("a", folder_title(f, root), {{"href", "#" + id_of(entries, f)}});
  if (!f.children.empty()) {
    html.open("ul");
    for (const Folder& child : f.children) contents_item(html, child, entries, root);
    html.close("ul");
  }
  html.close("li");
}

void contents(Html& html, const Folder& tree, const std::vector<Entry>& entries) {
  html.open("nav", {{"class", "contents"}});
  html.element("h2", "Contents");
  html.open("ul");
  contents_item(html, tree, entries, tree.path);
  html.close("ul");
  html.close("nav");
}

/// A collection's own section: its folder and links to what it holds.
void collection_section(Html& html, SectionContext& ctx, const Folder& f,
                        const std::vector<Entry>& entries) {
  heading(html, ctx, "Folder", f.path.filename().string());
  html.open("ul");
  for (const Folder& child : f.children) {
    html.open("li");
    html.element("a", folder_title(child, f.path), {{"href", "#" + id_of(entries, child)}});
    html.close("li");
  }
  html.close("ul");
}

void write_section(Html& html, ReportState& state, const Entry& e, const fs::path& files_dir,
                   const std::vector<Entry>& entries) {
  const Folder& f = *e.folder;
  SectionContext ctx{state, f.path, files_dir / (e.id + "_" + kind_name(f.kind)), e.id};
  std::error_code ec;
  fs::remove_all(ctx.files_dir, ec);  // our own folder: no plot older than this report
  if (f.kind != FolderKind::kCollection) prepare_output_dir(ctx.files_dir, "--out");
  html.open("section", {{"id", e.id}, {"class", "report-section " + kind_name(f.kind)}});
  switch (f.kind) {
    case FolderKind::kRun:
      run_section(html, ctx);
      break;
    case FolderKind::kShol:
      shol_section(html, ctx);
      break;
    case FolderKind::kStudy:
    case FolderKind::kPareto:
      study_section(html, ctx);
      break;
    case FolderKind::kRegress:
      regress_section(html, ctx);
      break;
    case FolderKind::kCollection:
      collection_section(html, ctx, f, entries);
      break;
  }
  html.close("section");
}

}  // namespace

fs::path default_report_file(const fs::path& dir) { return dir / "report.html"; }

namespace {

/// `dir` absolute, normal and without a trailing separator ("." and "x/"
/// name their folders in titles).
fs::path folder_path(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  return p.has_filename() || !p.has_parent_path() ? p : p.parent_path();
}

}  // namespace

ReportOutcome write_report(const fs::path& input, const fs::path& file, std::ostream& err) {
  const fs::path dir = folder_path(input);
  ReportOutcome outcome;
  outcome.file = file;
  const fs::path report_dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  outcome.files_dir = report_dir / (file.stem().string() + "_files");
  const Folder tree = scan_folder(dir, outcome.files_dir);
  prepare_output_dir(report_dir, "--out");
  std::vector<Entry> entries;
  flatten(tree, entries);
  ReportState state{report_dir, err};
  Html html;
  html.raw("<!DOCTYPE html>\n");
  html.open("html", {{"lang", "en"}});
  html.open("head");
  html.empty("meta", {{"charset", "utf-8"}});
  html.element("title", "bladesail report: " + dir.string());
  html.open("style");
  html.raw(kStyle);
  html.close("style");
  html.close("head");
  html.open("body");
  html.element("h1", "bladesail report: " + dir.string());
  html.element("p", std::string("Made by bladesail ") + program_version() + " from the folder " +
                        dir.string() + ".");
  if (entries.size() > 1) contents(html, tree, entries);
  for (const Entry& e : entries) write_section(html, state, e, outcome.files_dir, entries);
  html.close("body");
  html.close("html");
  write_file_atomic(file, html.finish());
  outcome.sections = static_cast<int>(entries.size());
  outcome.plots = state.plots;
  outcome.not_drawn = state.not_drawn;
  return outcome;
}

}  // namespace bladesail::report
