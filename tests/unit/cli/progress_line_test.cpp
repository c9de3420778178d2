// The terminal progress line: in-place redraw, throttling, erasing, the
// duration text, and silence when disabled or not on a terminal.
#include "cli/progress_line.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include <iostream>
#include <sstream>
#include <thread>

namespace bladesail::cli {
namespace {

TEST(ProgressLine, DurationText) {
  EXPECT_EQ(ProgressLine::duration(0.4), "0 s");
  EXPECT_EQ(ProgressLine::duration(12.0), "12 s");
  EXPECT_EQ(ProgressLine::duration(125.0), "2 min 5 s");
  EXPECT_EQ(ProgressLine::duration(3780.0), "1 h 3 min");
  EXPECT_EQ(ProgressLine::duration(-3.0), "0 s");
}

TEST(ProgressLine, DrawsInPlaceAndErases) {
  std::ostringstream err;
  {
    ProgressLine line(err, "shol", true);
    line.update("pass 1: 3/24 transients", 0.125);
    EXPECT_EQ(err.str().rfind("\r\x1b[Kbladesail shol: pass 1: 3/24 transients, 0 s", 0), 0u)
        << err.str();
    EXPECT_NE(err.str().find("left"), std::string::npos);  // an estimate at 1/8 done
    line.clear();
    EXPECT_EQ(err.str().substr(err.str().size() - 4), "\r\x1b[K");
    const std::size_t after_clear = err.str().size();
    line.clear();  // idempotent: nothing drawn since
    EXPECT_EQ(err.str().size(), after_clear);
  }
}

TEST(ProgressLine, ThrottlesUnlessForced) {
  std::ostringstream err;
  ProgressLine line(err, "study", true);
  line.update("a", std::nullopt);
  const std::size_t first = err.str().size();
  line.update("b", std::nullopt);  // within kMinInterval of the first
  EXPECT_EQ(err.str().size(), first);
  line.update("c", std::nullopt, true);
  EXPECT_NE(err.str().find("study: c, "), std::string::npos);
  std::this_thread::sleep_for(ProgressLine::kMinInterval);
  line.update("d", 1.0);  // done: no estimate
  EXPECT_NE(err.str().find("study: d, 0 s"), std::string::npos);
  EXPECT_EQ(err.str().find("left"), std::string::npos);
}

TEST(ProgressLine, SilentWhenDisabled) {
  std::ostringstream err;
  {
    ProgressLine line(err, "regress", false);
    line.update("x", 0.5, true);
    line.clear();
  }
  EXPECT_TRUE(err.str().empty());
  EXPECT_FALSE(ProgressLine::wanted(std::cerr, true));  // --json: never
  EXPECT_FALSE(ProgressLine::wanted(err, false));       // not the process's stderr
  if (isatty(fileno(stdout)) == 0) {
    EXPECT_FALSE(ProgressLine::wanted(std::cerr, false));
  }
}

}  // namespace
}  // namespace bladesail::cli
