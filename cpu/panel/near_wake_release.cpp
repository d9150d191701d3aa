// Conversion of the released near-wake region into particles (near_wake.hpp explains the scheme).
#include <algorithm>
#include <cmath>

#include "cpu/panel/near_wake.hpp"

namespace rw::panel {

void NearWake::release(int b, const SurfacePanels& s, const double* g, double time_s,
                       particles::ParticleArrays& out) {
  if (!m_has_markers) return;
  const std::vector<Vec3>& E = m_end[b];
  const std::vector<Vec3>& M = m_markers[b];
  // Size of each released region (local wake panel) and the cores that follow from it.
  std::vector<double> size(m_ns);
  for (int j = 0; j < m_ns; ++j) {
    const double span = norm(E[j + 1] - E[j]);
    const double stream = 0.5 * (norm(M[j] - E[j]) + norm(M[j + 1] - E[j + 1]));
    size[j] = std::max(span, stream);
  }
  // Trailing vorticity along node line k: rings j = k - 1 and j = k share it (K&P 13.12).
  std::vector<Vec3> trail(m_ns + 1);
  for (int j = 0; j < m_ns; ++j) {
    const auto c = strip_corners(E, M, j, s.sense);
    const Vec3 e12 = c[2] - c[1], e30 = c[0] - c[3];
    // c1-c2 and c3-c0 lie on node lines j+1 and j for sense +1, j and j+1 for sense -1.
    const int k12 = s.sense > 0 ? j + 1 : j, k30 = s.sense > 0 ? j : j + 1;
    trail[k12] += e12 * g[j];
    trail[k30] += e30 * g[j];
  }
  for (int k = 0; k <= m_ns; ++k) {
    const double sz = k == 0 ? size[0] : (k == m_ns ? size[m_ns - 1] : 0.5 * (size[k - 1] + size[k]));
    if (norm(trail[k]) == 0.0) continue;
    out.push_back((E[k] + M[k]) * 0.5, trail[k], m_core_factor * sz,
                  wake_tag(b, WakeKind::trailing, k), time_s);
  }
  for (int j = 0; j < m_ns; ++j) {
    const auto c = strip_corners(E, M, j, s.sense);
    // Far edge c2 -> c3 with Gamma_j plus the previous near edge, now on the marker line from c3
    // to c2, with the previous strength.
    const Vec3 alpha = (c[2] - c[3]) * (m_pending[b][j].gamma - g[j]);
    if (norm(alpha) > 0.0)
      out.push_back((c[2] + c[3]) * 0.5, alpha, m_core_factor * size[j],
                    wake_tag(b, WakeKind::shed, j), time_s);
    m_pending[b][j] = Pending{c[0], c[1], g[j], m_core_factor * size[j]};
  }
}

}  // namespace rw::panel
