// The progress line of long work (shol, study, regress, long runs) on a
// terminal: "bladesail CMD: TEXT, 12 s, about 30 s left", redrawn in place
// (carriage return, erase to the end of the line) at most every
// kMinInterval, and erased when the work ends, before the command prints its
// one-line summary. Shown only when both standard output and standard error
// are terminals and --json is not given: a pipe, a file or a machine reader
// sees no control characters.
#pragma once

#include <chrono>
#include <iosfwd>
#include <optional>
#include <string>

namespace bladesail::cli {

class ProgressLine {
 public:
  /// `enabled`: usually ProgressLine::wanted(err, json).
  ProgressLine(std::ostream& err, std::string command, bool enabled);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// True if `err` is the process's stderr, stdout and stderr are terminals
  /// and not `json` (a command writing to other streams, as the tests drive
  /// it, draws nothing).
  static bool wanted(const std::ostream& err, bool json);
  bool enabled() const { return enabled_; }

  /// Redraws the line with `text` (throttled; `force` draws now). `fraction`
  /// in (0, 1] of the current phase done estimates the time left from the
  /// time since the phase began; none: no estimate.
  void update(const std::string& text, std::optional<double> fraction, bool force = false);
  /// A new phase (e.g. the next SHOL pass) begins now: `fraction` counts from here.
  void begin_phase();
  /// Erases the line (idempotent).
  void clear();
  double elapsed_s() const;

  /// "about 2 min 5 s left" style duration text: "12 s", "2 min 5 s", "1 h 3 min".
  static std::string duration(double seconds);

  static constexpr std::chrono::milliseconds kMinInterval{250};

 private:
  std::ostream& err_;
  std::string command_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, phase_, last_;
};

}  // namespace bladesail::cli
