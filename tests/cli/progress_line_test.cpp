// The terminal's progress line: drawn in place, cleared around permanent messages, quiet when
// not a terminal; the durations its time-left estimate prints.
#include <gtest/gtest.h>

#include <sstream>

#include "varplan/progress_line.h"

namespace varplan::cli {
namespace {

constexpr const char* kClear = "\r\033[K";

TEST(ProgressLine, DrawsInPlaceAndRedrawsAfterAMessage) {
  std::ostringstream err;
  {
    ProgressLine line(err, true, std::chrono::milliseconds(0));
    line.show("bench: 1/4 done");
    line.message("bench: a seed 1: success");
    EXPECT_EQ(err.str(), std::string(kClear) + "bench: 1/4 done" + kClear + "bench: a seed 1: success\n" +
                             "bench: 1/4 done");
  }
  EXPECT_TRUE(err.str().ends_with(kClear));  // the line is cleared when the command ends
}

TEST(ProgressLine, NotATerminalPrintsOnlyTheMessages) {
  std::ostringstream err;
  {
    ProgressLine line(err, false, std::chrono::milliseconds(0));
    line.show("optimiser: iteration 3");
    line.message("varplan: success");
  }
  EXPECT_EQ(err.str(), "varplan: success\n");
}

TEST(ProgressLine, StaysQuietForTheFirstSecondsAndOnAStreamThatIsNotStderr) {
  std::ostringstream err;
  ProgressLine quick(err, true, std::chrono::milliseconds(60000));
  quick.show("seed: 4096 milestones");
  EXPECT_EQ(err.str(), "");
  ProgressLine not_stderr(err, true);  // the public constructor: a string stream is no terminal
  EXPECT_FALSE(not_stderr.active());
}

TEST(ProgressLine, ShortDurations) {
  EXPECT_EQ(shortDuration(42.4), "42 s");
  EXPECT_EQ(shortDuration(200.0), "3 min 20 s");
  EXPECT_EQ(shortDuration(3720.0), "1 h 02 min");
  EXPECT_EQ(shortDuration(-5.0), "0 s");
}

}  // namespace
}  // namespace varplan::cli
