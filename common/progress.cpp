#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <ostream>

namespace rw {

Progress::Progress(long total_steps, double steps_per_revolution, std::ostream& out, bool terminal)
    : m_total(total_steps),
      m_steps_per_rev(steps_per_revolution),
      m_out(out),
      m_terminal(terminal),
      m_start(std::chrono::steady_clock::now()),
      m_last_print(m_start) {}

bool Progress::stderr_is_terminal() { return isatty(STDERR_FILENO) != 0; }

double Progress::remaining_seconds(long steps_left, double paced_seconds, long paced_steps) {
  return paced_steps > 0 ? paced_seconds * double(steps_left) / double(paced_steps) : 0.0;
}

void Progress::update(long steps_done, std::size_t particles) {
  const auto now = Clock::now();
  if (!m_started) {
    m_started = true;
    m_pace_from = m_revolution_start = Mark{m_start, steps_done - 1};
  }
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  const double since_print = std::chrono::duration<double>(now - m_last_print).count();
  const long revolution = long(steps_done / m_steps_per_rev);
  const bool new_revolution = revolution != m_last_revolution;
  if (new_revolution && m_last_revolution >= 0) {
    m_pace_from = m_revolution_start;
    m_revolution_start = Mark{now, steps_done};
  }
  const bool last = steps_done >= m_total;
  if (!last && !new_revolution && since_print < (m_terminal ? 0.2 : 10.0)) return;
  m_last_print = now;
  m_last_revolution = revolution;
  const double eta = remaining_seconds(m_total - steps_done,
                                       std::chrono::duration<double>(now - m_pace_from.at).count(),
                                       steps_done - m_pace_from.steps_done);
  char line[200];
  std::snprintf(line, sizeof line,
                "step %ld/%ld  rev %.2f/%.2f  particles %zu  elapsed %.0f s  ETA %.0f s",
                steps_done, m_total, steps_done / m_steps_per_rev, m_total / m_steps_per_rev,
                particles, elapsed, eta);
  if (m_terminal)
    m_out << '\r' << line << "\x1b[K" << std::flush;
  else
    m_out << line << '\n' << std::flush;
}

void Progress::finish() {
  if (m_terminal) m_out << '\n' << std::flush;
}

}  // namespace rw
