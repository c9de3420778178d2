// `bladesail report DIR [--out FILE.html]`: one self-contained HTML report
// of an output folder of run, shol, study or regress, or of a folder holding
// several (report/document.hpp); default FILE: DIR/report.html, with its
// plots' scripts, data and SVGs in FILE_files/ beside it. Prints where the
// report is. Exit 0 when written (plots gnuplot could not draw are noted
// in the report and on stderr), 2 when DIR is no output folder or a file in
// it cannot be read, 1 when the report cannot be written.
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "report/document.hpp"

namespace bladesail::cli {

void add_report_command(CLI::App& app, const Streams& io, Action& action) {
  struct Options {
    std::string dir, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Self-contained HTML report with plots of any output folder of the above");
  cmd->add_option("dir", o->dir,
                  "Output folder of run, shol, study or regress, or a folder of them")
      ->required();
  cmd->add_option("--out", o->out, "Report file (default DIR/report.html)");
  cmd->callback([&io, &action, o] {
    action = [&io, o] {
      const std::filesystem::path file =
          o->out.empty() ? report::default_report_file(o->dir) : std::filesystem::path(o->out);
      const report::ReportOutcome r = report::write_report(o->dir, file, io.err);
      io.out << "report: " << r.file.string() << " (" << r.sections << " sections, " << r.plots
             << " plots)\n  plots, scripts and data: " << r.files_dir.string() << "\n";
      if (r.not_drawn > 0) {
        io.err << "bladesail report: " << r.not_drawn << " of " << r.plots
               << " plots not drawn (gnuplot missing or failing); the report notes where each "
                  "would be\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace bladesail::cli
