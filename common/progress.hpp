#pragma once
// Progress of a time-marching run: step, revolution, particles and ETA. On a terminal one line is
// redrawn in place; otherwise (logs, CI) plain lines at most every few seconds and at each
// revolution.
#include <chrono>
#include <cstddef>
#include <iosfwd>

namespace rw {

class Progress {
 public:
  Progress(long total_steps, double steps_per_revolution, std::ostream& out, bool terminal);
  // Call after each step (1-based count of steps done; a restarted run starts past 1).
  void update(long steps_done, std::size_t particles);
  void finish();

  // Whether stderr is a terminal.
  static bool stderr_is_terminal();

  // Seconds left for steps_left steps at the pace of the last `paced_steps` steps, taken in
  // paced_seconds: 0 before any pace is known.
  static double remaining_seconds(long steps_left, double paced_seconds, long paced_steps);

 private:
  long m_total;
  double m_steps_per_rev;
  std::ostream& m_out;
  bool m_terminal;
  using Clock = std::chrono::steady_clock;
  struct Mark {
    Clock::time_point at;
    long steps_done;
  };
  Clock::time_point m_start, m_last_print;
  long m_last_revolution = -1;
  // The pace is read from the first step this run took, then from one revolution back: a particle
  // wake's steps get dearer as it grows, and a restarted run's earlier steps took no time here.
  Mark m_pace_from{}, m_revolution_start{};
  bool m_started = false;
};

}  // namespace rw
