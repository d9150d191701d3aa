// The documented finer Caradonna-Tung run (perf/README-panel.md): CT over the last revolution
// and section lift at the five pressure stations against the measurements, for any resolution
// and backend. Not a test: it runs for minutes on a GPU and far longer on the CPU.
//
//   validate_caradonna_tung [collective_deg=8] [nc=8] [ns=24] [dpsi_deg=5] [revolutions=4]
//                           [backend=cuda|cpu] [core_factor=2]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/backend.hpp"
#include "common/units.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "tests/panel/caradonna_tung_case.hpp"
#include "tests/panel/reference_data.hpp"

int main(int argc, char** argv) {
  using namespace rw;
  auto arg = [&](int k, double def) { return argc > k ? std::atof(argv[k]) : def; };
  const double collective = arg(1, 8.0), dpsi = arg(4, 5.0), revs = arg(5, 4.0);
  const int nc = static_cast<int>(arg(2, 8)), ns = static_cast<int>(arg(3, 24));
  const Backend backend = resolve_backend(argc > 6 ? argv[6] : "auto");
  Case c = panel::testing::caradonna_tung(collective, nc, ns, dpsi, revs);
  c.wake.core_size_factor = arg(7, 2.0);
  panel::RotorSolver s(c, backend);
  const int per_rev = static_cast<int>(std::lround(360.0 / dpsi));
  const int steps = static_cast<int>(std::lround(revs * per_rev));
  std::vector<double> cl(ns, 0.0), rR(ns, 0.0);
  double ct = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the revolutions stay on record if a step throws
  for (int k = 0; k < steps; ++k) {
    s.advance();
    if ((k + 1) % per_rev == 0)
      std::printf(
          "revolution %d: CT %.5f, particles %zu, put back after crossing a blade %zu, "
          "%.1f s\n",
          (k + 1) / per_rev, s.rotor_loads().ct, s.wake()->count(), s.crossings(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (k < steps - per_rev) continue;
    ct += s.rotor_loads().ct / per_rev;
    for (int b = 0; b < s.blades(); ++b)
      for (int j = 0; j < ns; ++j) cl[j] += s.section_loads(b)[j].cl / (per_rev * s.blades());
  }
  for (int j = 0; j < ns; ++j) rR[j] = s.section_loads(0)[j].r / c.rotor.radius;
  const auto ct_meas = panel::testing::measured_ct();
  const auto it = ct_meas.find(static_cast<int>(std::lround(collective)));
  std::printf("settings: %s, %d x %d panels, %.1f deg steps, %.1f revolutions, core factor %.1f\n",
              to_string(backend).c_str(), nc, ns, dpsi, revs, c.wake.core_size_factor);
  if (it != ct_meas.end())
    std::printf("CT %.5f measured %.5f error %+.1f %%\n", ct, it->second,
                100.0 * (ct / it->second - 1.0));
  else
    std::printf("CT %.5f\n", ct);
  if (std::lround(collective) == 8)
    for (const auto& [st, meas] : panel::testing::measured_section_cl()) {
      double v = cl.back();
      for (int j = 1; j < ns; ++j)
        if (st <= rR[j]) {
          v = cl[j - 1] + (cl[j] - cl[j - 1]) * (st - rR[j - 1]) / (rR[j] - rR[j - 1]);
          break;
        }
      std::printf("r/R %.2f: cl %.4f measured %.4f error %+.4f\n", st, v, meas, v - meas);
    }
  return 0;
}
