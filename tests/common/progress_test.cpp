#include "common/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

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
