#include "report/section.hpp"

#include <cctype>
#include <cstdio>
#include <ostream>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_file.hpp"
#include "report/gnuplot.hpp"
#include "report/svg.hpp"

namespace bladesail::report {

namespace fs = std::filesystem;

namespace {

/// The quoted literals of a gnuplot script ('' inside '...' is a quote).
std::vector<std::string> quoted_literals(const std::string& script) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < script.size(); ++i) {
    if (script[i] == '#' && (i == 0 || script[i - 1] == '\n')) {
      i = script.find('\n', i);  // a comment line
      if (i == std::string::npos) break;
      continue;
    }
    const char q = script[i];
    if (q != '\'' && q != '"') continue;
    std::string literal;
    std::size_t j = i + 1;
    for (; j < script.size(); ++j) {
      if (script[j] == q && q == '\'' && j + 1 < script.size() && script[j + 1] == '\'') {
        literal += '\'';
        ++j;
      } else if (script[j] == q) {
        break;
      } else {
        literal += script[j];
      }
    }
    out.push_back(literal);
    i = j;
  }
  return out;
}

/// A data file a script names: relative, inside its folder, .csv or .dat.
bool is_data_name(const std::string& name) {
  const fs::path p(name);
  if (p.empty() || p.is_absolute()) return false;
  for (const fs::path& part : p) {
    if (part == "..") return false;
  }
  return p.extension() == ".csv" || p.extension() == ".dat";
}

void copy_data(const fs::path& from, const fs::path& to) {
  const InputFile in = read_input_file(from);
  fs::create_directories(to.parent_path());
  write_file_atomic(to, in.bytes);
}

}  // namespace

std::string link_to(const ReportState& state, const fs::path& file) {
  const fs::path rel = fs::absolute(file).lexically_normal().lexically_relative(
      fs::absolute(state.report_dir).lexically_normal());
  std::string href;
  for (const unsigned char c : rel.generic_string()) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      href += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      href += hex;
    }
  }
  return href;
}

bool copy_and_draw(SectionContext& ctx, const std::string& script, const std::string& svg) {
  std::error_code ec;
  if (!fs::is_regular_file(ctx.folder / script, ec)) return false;
  const InputFile gp = read_input_file(ctx.folder / script);
  for (const std::string& name : quoted_literals(gp.bytes)) {
    if (is_data_name(name) && fs::is_regular_file(ctx.folder / name, ec)) {
      copy_data(ctx.folder / name, ctx.files_dir / name);
    }
  }
  write_file_atomic(ctx.files_dir / script, gp.bytes);
  return draw_plot(ctx.files_dir, script, svg, "report", ctx.state.err);
}

void figure(Html& html, SectionContext& ctx, const std::string& svg, const std::string& script,
            const std::string& caption, bool drawn) {
  ++ctx.state.plots;
  html.open("figure");
  std::string markup;
  if (drawn) {
    try {
      const InputFile file = read_input_file(ctx.files_dir / svg);
      markup = inline_svg(file.bytes, ctx.id + "p" + std::to_string(ctx.state.plots) + "-");
    } catch (const std::exception& e) {  // unreadable or not an SVG: the note instead
      ctx.state.err << "bladesail report: cannot inline " << (ctx.files_dir / svg).string() << ": "
                    << e.what() << "\n";
      drawn = false;
    }
  }
  if (drawn) {
    html.raw(markup);
  } else {
    ++ctx.state.not_drawn;
    note(html, "Plot not drawn (gnuplot missing or failed): run `gnuplot " + script + "` in " +
                   ctx.files_dir.string() + " to draw " + svg + ".");
  }
  html.open("figcaption");
  html.text(caption + " ");
  if (drawn) html.element("a", "SVG", {{"href", link_to(ctx.state, ctx.files_dir / svg)}});
  html.text(" ");
  html.element("a", "script", {{"href", link_to(ctx.state, ctx.files_dir / script)}});
  html.close("figcaption");
  html.close("figure");
}

void folder_plot(Html& html, SectionContext& ctx, const std::string& stem,
                 const std::string& caption) {
  std::error_code ec;
  if (!fs::is_regular_file(ctx.folder / (stem + ".gp"), ec)) return;
  const bool drawn = copy_and_draw(ctx, stem + ".gp", stem + ".svg");
  figure(html, ctx, stem + ".svg", stem + ".gp", caption, drawn);
}

void heading(Html& html, const SectionContext& ctx, const std::string& kind,
             const std::string& name) {
  html.element("h2", kind + ": " + name);
  html.open("p", {{"class", "folder"}});
  html.text("Folder: ");
  html.element("a", ctx.folder.string(), {{"href", link_to(ctx.state, ctx.folder)}});
  html.close("p");
}

void file_links(Html& html, const SectionContext& ctx, const std::vector<std::string>& names) {
  html.open("p", {{"class", "files"}});
  html.text("Files: ");
  std::error_code ec;
  for (const std::string& name : names) {
    if (!fs::exists(ctx.folder / name, ec)) continue;
    html.element("a", name, {{"href", link_to(ctx.state, ctx.folder / name)}});
    html.text(" ");
  }
  html.close("p");
}

std::string json_number(const nlohmann::json& j, const std::string& pointer, int digits) {
  const nlohmann::json::json_pointer p(pointer);
  if (!j.contains(p) || !j.at(p).is_number()) return "-";
  return number_text(j.at(p).get<double>(), digits);
}

std::string json_text(const nlohmann::json& j, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  if (!j.contains(p)) return "";
  const nlohmann::json& v = j.at(p);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return number_text(v.get<double>(), 6);
  if (v.is_null()) return "";
  return v.dump();
}

}  // namespace bladesail::report
