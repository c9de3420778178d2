// What every section of the report shares: where the report and its files
// folder are, the section's own folder of plots inside it, and the helpers
// that put a plot or a link into the page. Conventions: a section's plots
// are drawn in files_dir (REPORT_files/sN_KIND/) from gnuplot scripts and
// data saved there; links are relative to the report's folder and
// percent-encoded; every text from an input goes through the Html writer.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/html.hpp"

namespace bladesail::report {

/// The report being written: counts plots drawn and not drawn.
struct ReportState {
  std::filesystem::path report_dir;  ///< The folder of the HTML file.
  std::ostream& err;                 ///< Notes (gnuplot missing) go here.
  int plots = 0, not_drawn = 0;
};

/// One section: its source folder, its anchor id ("s3") and its files folder.
struct SectionContext {
  ReportState& state;
  std::filesystem::path folder;     ///< The output folder the section shows.
  std::filesystem::path files_dir;  ///< Where its plots are written (created).
  std::string id;                   ///< Anchor, and the prefix of its SVG ids.
};

/// The href of `file` relative to the report's folder, percent-encoded.
std::string link_to(const ReportState& state, const std::filesystem::path& file);

/// Copies `script` from ctx.folder into ctx.files_dir with every data file it
/// names by relative path (quoted names ending in .csv or .dat), then draws
/// `svg` there. False (with a note on err) if it could not be drawn; false
/// without a note if the folder holds no such script.
bool copy_and_draw(SectionContext& ctx, const std::string& script, const std::string& svg);

/// A figure: the SVG files_dir/svg inlined with `caption` and links to the
/// standalone SVG and its script, or, when !drawn, a visible note saying how
/// to draw it. Counts the plot in ctx.state.
void figure(Html& html, SectionContext& ctx, const std::string& svg, const std::string& script,
            const std::string& caption, bool drawn);

/// The section's <h2> ("Run: NAME") and the line naming its folder.
void heading(Html& html, const SectionContext& ctx, const std::string& kind,
             const std::string& name);

/// A line of links to the files of ctx.folder that exist among `names`.
void file_links(Html& html, const SectionContext& ctx, const std::vector<std::string>& names);

/// The JSON number at `pointer` as text ("-" if absent or not a number).
std::string json_number(const nlohmann::json& j, const std::string& pointer, int digits = 4);
/// The JSON text at `pointer` ("" if absent); numbers and booleans as text.
std::string json_text(const nlohmann::json& j, const std::string& pointer);

/// The sections, one per output-folder kind (run_section.cpp, ...).
void run_section(Html& html, SectionContext& ctx);
void shol_section(Html& html, SectionContext& ctx);
void study_section(Html& html, SectionContext& ctx);
void regress_section(Html& html, SectionContext& ctx);
/// The Pareto front of a study folder holding pareto.json (pareto_section.cpp).
void pareto_part(Html& html, SectionContext& ctx);
/// A figure of the plot `stem` (.gp, .svg) of ctx.folder, redrawn in
/// ctx.files_dir; nothing if the folder holds no such script.
void folder_plot(Html& html, SectionContext& ctx, const std::string& stem,
                 const std::string& caption);

}  // namespace bladesail::report
