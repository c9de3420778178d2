#include "report/gnuplot.hpp"

#include <ostream>

#include "core/process.hpp"

namespace bladesail::report {

namespace fs = std::filesystem;

bool draw_plot(const fs::path& dir, const std::string& script, const std::string& svg,
               const std::string& command, std::ostream& err) {
  const std::string log = fs::path(script).stem().string() + "_gnuplot.log";
  const ProcessResult r = run_process({"gnuplot", {script}, dir, {}, log});
  std::error_code ec;
  const bool log_empty = fs::file_size(dir / log, ec) == 0 && !ec;
  if (log_empty) fs::remove(dir / log, ec);
  if (r.succeeded()) return true;
  fs::remove(dir / svg, ec);  // a partial plot is no plot
  err << "bladesail " << command << ": gnuplot could not draw " << svg << ": " << r.describe();
  if (!log_empty) err << " (see " << (dir / log).string() << ")";
  err << "; install gnuplot-nox, then run `gnuplot " << script << "` in " << dir.string() << "\n";
  return false;
}

}  // namespace bladesail::report
