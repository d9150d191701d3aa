#pragma once
// Progress of a time-marching run: step, revolution, particles and ETA. On a terminal one line is
// redrawn in place; otherwise (logs, CI) plain lines at most every few seconds and at each revolution.
#include <chrono>
#include <cstddef>
#include <iosfwd>

namespace rw {

class Progress {
 public:
  Progress(long total_steps, double steps_per_revolution, std::ostream& out, bool terminal);
  // Call after each step (1-based count of steps done).
  void update(long steps_done, std::size_t particles);
  void finish();

  // Whether stderr is a terminal.
  static bool stderr_is_terminal();

 private:
  long m_total;
  double m_steps_per_rev;
  std::ostream& m_out;
  bool m_terminal;
  std::chrono::steady_clock::time_point m_start, m_last_print;
  long m_last_revolution = -1;
};

}  // namespace rw
