// `bladesail regress [DIR|FILE...] [--update] [--threads N] [--out DIR]
// [--json]`: re-runs regression studies (optim/regression.hpp) and compares
// each optimum with its stored baseline (docs/regression.md).
//
// Arguments: regression files, or folders whose *.json files of kind
// "regression" are taken in file-name order (other kinds are skipped, so a
// folder may hold its study files too); none: the folder studies/regression
// of the working directory. Every file is loaded and checked before any
// study runs, so bad input costs nothing.
//
// Prints the table (regression, quantity, stored, now, tolerance, PASS/FAIL),
// a FAIL line with the reason for each failed regression, and a final line.
// --update: records each converged re-run as the new baseline (the file is
// rewritten atomically, its other blocks kept) and prints the changes; a
// re-run that did not converge is not recorded. --out DIR: each study's
// outputs (as `bladesail study` writes them) in DIR/<file stem>/ and the
// table in DIR/regress.json and DIR/regress.csv (with --update only
// regress.json: there is no table); without it nothing is written but,
// with --update, the regression files. No record of an earlier
// run is ever reused (a regression must compute every transient anew).
//
// Exit 0: every regression passed (every baseline recorded); 1: any failed;
// 2: bad input; 130/143: interrupted (SIGINT/SIGTERM; running transients
// finish, no further study starts, nothing is recorded as a baseline). The
// hidden --interrupt-after N raises SIGINT after N finished case evaluations
// (a test hook).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "analysis/provenance.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/long_run.hpp"
#include "cli/progress_line.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "core/output_file.hpp"
#include "core/version.hpp"
#include "optim/regression.hpp"
#include "optim/study_outputs.hpp"
#include "report/gnuplot.hpp"

namespace bladesail::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Options {
  std::vector<std::string> inputs;
  std::string out;
  bool update = false, json = false;
  int threads = 1;
  long interrupt_after = 0;
};

/// Whether a JSON file in a folder is a regression file. A file that does
/// not parse counts as one: loading it then reports the problem.
bool is_regression_file(const fs::path& file) {
  try {
    const json doc = read_json_file(file);
    return doc.is_object() && doc.value("kind", json()) == "regression";
  } catch (const InputError&) {
    return true;
  }
}

/// The regression files the arguments name, in order (a folder's sorted).
std::vector<fs::path> regression_files(const std::vector<std::string>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path input : inputs) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
      files.push_back(input);  // load_regression() says if it is missing or not one
      continue;
    }
    std::vector<fs::path> found;
    for (const fs::directory_entry& e : fs::directory_iterator(input)) {
      if (e.path().extension() == ".json" && e.is_regular_file() && is_regression_file(e.path())) {
        found.push_back(e.path());
      }
    }
    if (found.empty()) {
      throw InputError(input.string(), "",
                       "no regression file (a *.json file of kind \"regression\") in this folder");
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

/// Every file loaded, or one InputError listing the issues of all of them.
/// With --out, two files of one name would share DIR/<stem>/: refused.
std::vector<optim::Regression> load_all(const std::vector<fs::path>& files, const Options& o) {
  std::vector<optim::Regression> out;
  std::vector<InputIssue> issues;
  std::set<std::string> stems;
  for (const fs::path& f : files) {
    try {
      out.push_back(optim::load_regression(f, !o.update));
    } catch (const InputError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    }
    if (!o.out.empty() && !stems.insert(f.stem().string()).second) {
      issues.push_back({f.string(), "",
                        "another regression file is named \"" + f.filename().string() +
                            "\": their outputs would share the folder " +
                            (fs::path(o.out) / f.stem()).string() + "; rename one"});
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return out;
}

/// What happened to one regression file.
struct Outcome {
  optim::RegressionResult result;  ///< Comparison mode.
  bool updated = false;            ///< --update: the baseline was recorded.
  std::vector<optim::BaselineChange> changes;
  bool interrupted = false;
};

/// The study's outputs in dir, as `bladesail study` writes them.
void write_outputs(const optim::Study& study, const optim::StudySummary& s, const fs::path& dir,
                   std::ostream& err) {
  const bool interrupted = s.termination == optim::DriverTermination::kInterrupted;
  optim::write_study_outputs(study, s, dir, interrupted ? "INCOMPLETE: interrupted" : "");
  if (s.best) {
    (void)(report::draw_plot(dir, "convergence.gp", "convergence.svg", "regress", err) &&
           report::draw_plot(dir, "cases.gp", "cases.svg", "regress", err));
  }
}

Outcome run_one(const optim::Regression& r, const Options& o, optim::StudyOptions options,
                std::ostream& err) {
  const fs::path dir = o.out.empty() ? fs::path() : fs::path(o.out) / r.file.stem();
  if (!dir.empty()) {
    prepare_output_dir(dir, "--out");
    remove_stale_files({dir / "study.sqlite", dir / "convergence.svg", dir / "cases.svg",
                        dir / "convergence_gnuplot.log", dir / "cases_gnuplot.log"});
    options.record = dir / "study.sqlite";
  }
  Outcome out;
  std::optional<optim::StudySummary> summary;
  if (o.update) {
    summary = optim::solve(r.study, options);
    out.result.name = r.name;
    out.result.file = r.file;
    out.result.termination = optim::termination_name(summary->termination);
    out.result.reason = optim::not_converged_reason(*summary);
    // A signal after the last transient leaves a converged study, but the
    // user asked to stop: nothing is recorded (as the final message says).
    if (out.result.reason.empty() && options.cancel->load()) out.result.reason = "interrupted";
    if (out.result.reason.empty()) {
      const optim::RegressionBaseline b = optim::new_baseline(
          r.study, *summary, analysis::iso8601_utc(std::chrono::system_clock::now()));
      out.changes = optim::baseline_changes(r, b);
      optim::write_regression(r, b);
      out.updated = true;
    }
  } else {
    optim::RegressionRun run = optim::run_regression(r, options);
    summary = std::move(run.summary);
    out.result = std::move(run.result);
  }
  out.interrupted = summary && summary->termination == optim::DriverTermination::kInterrupted;
  if (summary && !dir.empty()) write_outputs(r.study, *summary, dir, err);
  return out;
}

// ------------------------------------------------------------ printing

std::string number(double x, int digits = 9) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size() + 1, ' ');
}

void print_table(const std::vector<Outcome>& outcomes, std::ostream& os) {
  std::vector<std::vector<std::string>> cells{
      {"regression", "quantity", "stored", "now", "tolerance", "result"}};
  for (const Outcome& o : outcomes) {
    for (const optim::RegressionRow& row : o.result.rows) {
      cells.push_back({o.result.name, row.quantity, number(row.stored), number(row.now),
                       number(row.tolerance, 3), row.pass ? "PASS" : "FAIL"});
    }
  }
  std::vector<std::size_t> width(6, 0);
  for (const auto& line : cells) {
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  }
  for (const auto& line : cells) {
    std::string text;
    for (std::size_t c = 0; c + 1 < line.size(); ++c) text += padded(line[c], width[c]);
    os << text << line.back() << "\n";
  }
  std::size_t passed = 0;
  for (const Outcome& o : outcomes) {
    if (o.result.passed) {
      ++passed;
    } else {
      os << "FAIL " << o.result.name << " (" << o.result.file.string() << "): " << o.result.reason
         << "\n";
    }
  }
  os << "bladesail regress: " << passed << " of " << outcomes.size() << " regressions pass"
     << (passed == outcomes.size() ? ""
                                   : " (" + std::to_string(outcomes.size() - passed) + " FAIL)")
     << "\n";
}

void print_updates(const std::vector<Outcome>& outcomes, std::ostream& os) {
  std::size_t updated = 0;
  for (const Outcome& o : outcomes) {
    if (!o.updated) {
      os << o.result.name << " (" << o.result.file.string()
         << "): baseline NOT updated: " << o.result.reason << "\n";
      continue;
    }
    ++updated;
    os << o.result.name << " (" << o.result.file.string() << "): baseline updated\n";
    for (const optim::BaselineChange& c : o.changes) {
      os << "  " << c.quantity << ": " << (c.old ? number(*c.old) : std::string("none")) << " -> "
         << number(c.now) << (c.old && *c.old == c.now ? " (unchanged)" : "") << "\n";
    }
  }
  os << "bladesail regress --update: " << updated << " of " << outcomes.size()
     << " baselines updated\n";
}

json report_json(const std::vector<Outcome>& outcomes, bool update) {
  json list = json::array();
  bool all = true;
  for (const Outcome& o : outcomes) {
    json entry = optim::result_json(o.result);
    if (update) {
      entry.erase("rows");
      entry.erase("passed");
      entry["updated"] = o.updated;
      json changes = json::array();
      for (const optim::BaselineChange& c : o.changes) {
        changes.push_back(
            {{"quantity", c.quantity}, {"old", c.old ? json(*c.old) : json()}, {"new", c.now}});
      }
      entry["changes"] = changes;
    }
    all = all && (update ? o.updated : o.result.passed);
    list.push_back(entry);
  }
  return {{"bladesail_version", program_version()},
          {update ? "all_updated" : "passed", all},
          {"regressions", list}};
}

// ------------------------------------------------------------ the command

int run_regress(const Options& o, const Streams& io) {
  const std::vector<std::string> inputs =
      o.inputs.empty() ? std::vector<std::string>{"studies/regression"} : o.inputs;
  const std::vector<optim::Regression> regressions = load_all(regression_files(inputs), o);
  if (!o.out.empty()) prepare_output_dir(o.out, "--out");
  const InterruptHandlers handlers;
  optim::StudyOptions options;
  options.threads = o.threads;
  options.cancel = handlers.token();
  ProgressLine line(io.err, "regress", ProgressLine::wanted(io.err, o.json));
  const auto finished = std::make_shared<long>(0);
  std::size_t current = 0;  // index of the running regression
  std::string name;
  if (line.enabled() || o.interrupt_after > 0) {
    options.progress = [&, n = o.interrupt_after](const optim::StudyProgress& p) {
      const double within = p.max_points ? static_cast<double>(p.points) / p.max_points : 0.0;
      line.update("regression " + std::to_string(current + 1) + "/" +
                      std::to_string(regressions.size()) + " (" + name + "): design point " +
                      std::to_string(p.points + 1) + "/" + std::to_string(p.max_points),
                  (static_cast<double>(current) + within) / regressions.size());
      if (++*finished == n) std::raise(SIGINT);
    };
  }
  std::vector<Outcome> outcomes;
  bool interrupted = false;
  for (; current < regressions.size(); ++current) {
    const optim::Regression& r = regressions[current];
    name = r.name;
    line.clear();
    io.err << "bladesail regress: " << (o.update ? "recording " : "running ") << r.name << " ("
           << r.file.string() << ")\n";
    outcomes.push_back(run_one(r, o, options, io.err));
    interrupted = outcomes.back().interrupted || handlers.signal() != 0;
    if (interrupted) break;
  }
  line.clear();
  const json report = report_json(outcomes, o.update);
  if (!o.out.empty()) {
    write_file_atomic(fs::path(o.out) / "regress.json", report.dump(2) + "\n");
    if (!o.update) {
      std::vector<optim::RegressionResult> results;
      for (const Outcome& x : outcomes) results.push_back(x.result);
      write_file_atomic(fs::path(o.out) / "regress.csv", optim::results_csv(results));
    }
  }
  if (o.json) {
    io.out << report.dump(2) << "\n";
  } else if (o.update) {
    print_updates(outcomes, io.out);
  } else {
    print_table(outcomes, io.out);
  }
  if (interrupted) {
    const int code = interrupted_exit_code(handlers.signal());
    io.err << "bladesail regress: exit " << code << ": interrupted after " << outcomes.size()
           << " of " << regressions.size() << " regressions; nothing of the interrupted one was "
           << "recorded as a baseline\n";
    return code;
  }
  return report[o.update ? "all_updated" : "passed"].get<bool>() ? kExitOk : kExitFailed;
}

}  // namespace

void add_regress_command(CLI::App& app, const Streams& io, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "regress",
      "Re-run regression studies and compare their optima with the stored baselines (exit 0 "
      "all pass, 1 any failure, 2 bad input); --update records new baselines");
  cmd->add_option("inputs", o->inputs,
                  "Regression files, or folders of them (their *.json files of kind "
                  "\"regression\"); default: studies/regression");
  cmd->add_flag("--update", o->update,
                "Record each converged re-run as the file's new baseline and print the changes");
  cmd->add_option("--threads", o->threads, "Transients run in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--out", o->out,
                  "Write each study's outputs in DIR/<file stem>/ and the table in "
                  "DIR/regress.json and DIR/regress.csv");
  cmd->add_flag("--json", o->json, "Print the table as JSON on stdout");
  cmd->add_option("--interrupt-after", o->interrupt_after,
                  "Test hook: raise SIGINT after N finished case evaluations")
      ->check(CLI::PositiveNumber)
      ->group("");  // hidden
  cmd->callback([&io, &action, o] { action = [&io, o] { return run_regress(*o, io); }; });
}

}  // namespace bladesail::cli
