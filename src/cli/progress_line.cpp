#include "cli/progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <sstream>

namespace bladesail::cli {

namespace {
// Carriage return, then ANSI "erase to end of line": the line is redrawn in place.
constexpr const char* kRestart = "\r\x1b[K";
}  // namespace

ProgressLine::ProgressLine(std::ostream& err, std::string command, bool enabled)
    : err_(err),
      command_(std::move(command)),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      phase_(start_),
      last_(start_ - kMinInterval) {}

ProgressLine::~ProgressLine() { clear(); }

bool ProgressLine::wanted(const std::ostream& err, bool json) {
  return &err == &std::cerr && !json && isatty(fileno(stdout)) != 0 && isatty(fileno(stderr)) != 0;
}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string ProgressLine::duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  std::ostringstream os;
  if (s < 60) {
    os << s << " s";
  } else if (s < 3600) {
    os << s / 60 << " min " << s % 60 << " s";
  } else {
    os << s / 3600 << " h " << (s % 3600) / 60 << " min";
  }
  return os.str();
}

void ProgressLine::update(const std::string& text, std::optional<double> fraction, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < kMinInterval) return;
  last_ = now;
  err_ << kRestart << "bladesail " << command_ << ": " << text << ", " << duration(elapsed_s());
  if (fraction && *fraction > 0.0 && *fraction < 1.0) {
    const double phase = std::chrono::duration<double>(now - phase_).count();
    err_ << ", about " << duration(phase * (1.0 - *fraction) / *fraction) << " left";
  }
  err_ << std::flush;
  drawn_ = true;
}

void ProgressLine::begin_phase() { phase_ = std::chrono::steady_clock::now(); }

void ProgressLine::clear() {
  if (!drawn_) return;
  err_ << kRestart << std::flush;
  drawn_ = false;
}

}  // namespace bladesail::cli
