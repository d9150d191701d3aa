#include "common/progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <thread>

namespace rw {
namespace {

// Off a terminal: plain lines, one per revolution (time-throttled otherwise) and one at the end,
// each naming step, revolution, particle count and ETA.
TEST(Progress, PlainLinesOffTerminalAtEachRevolutionAndAtTheEnd) {
  std::ostringstream out;
  Progress p(8, 4.0, out, false);
  for (long s = 1; s <= 8; ++s) p.update(s, 100 * s);
  p.finish();
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("step 1/8  rev 0.25/2.00  particles 100"), std::string::npos);
  EXPECT_NE(text.find("step 4/8  rev 1.00/2.00  particles 400"), std::string::npos);
  EXPECT_NE(text.find("step 8/8  rev 2.00/2.00  particles 800"), std::string::npos);
  EXPECT_NE(text.find("ETA 0 s"), std::string::npos);
  EXPECT_EQ(text.find("step 2/8"), std::string::npos);  // throttled within a revolution
}

// A restarted run's ETA comes from the steps it took itself: 490 steps left at the pace of its
// first 9 (at least 20 ms) is at least 1 s. Counting the 500 steps before the restart as taken in
// no time would promise the end in 0 s.
TEST(Progress, RestartedRunPacesItsEtaOnItsOwnSteps) {
  std::ostringstream out;
  Progress p(1000, 10.0, out, false);
  p.update(501, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  p.update(510, 1);
  const std::string text = out.str();
  const std::size_t at = text.rfind("ETA ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GE(std::stod(text.substr(at + 4)), 1.0) << text;
}

TEST(Progress, EtaAtThePaceOfTheStepsGiven) {
  EXPECT_DOUBLE_EQ(Progress::remaining_seconds(300, 20.0, 100), 60.0);
  EXPECT_DOUBLE_EQ(Progress::remaining_seconds(300, 0.0, 0), 0.0);
}

TEST(Progress, RedrawsOneLineOnATerminal) {
  std::ostringstream out;
  Progress p(2, 1.0, out, true);
  p.update(1, 5);
  p.update(2, 10);
  p.finish();
  EXPECT_EQ(out.str().front(), '\r');
  EXPECT_EQ(out.str().back(), '\n');
}

}  // namespace
}  // namespace rw
