// Conversion of the released near-wake region into particles (near_wake.hpp explains the scheme).
#include <algorithm>
#include <cmath>

#include "cpu/panel/near_wake.hpp"

namespace rw::panel {

namespace {

// An edge of vector `edge` (m) with circulation `gamma` (m^2/s) and midpoint `mid`, between rows
// of other particles spaced `across` apart, becomes n particles (n = 1 unless split) at spacing
// |edge| / n close to `across`, each with core factor * max(spacing, across): the particle sheet
// then overlaps in both directions (Winckelmans & Leonard 1993: cores must exceed the spacing).
// No core is smaller than min_core, the smallest the particle step can integrate.
void emit_edge(const Vec3& mid, const Vec3& edge, double gamma, double across, double core_factor,
               double min_core, int max_split, std::int32_t tag, double time_s,
               particles::ParticleArrays& out) {
  const double len = norm(edge);
  if (len == 0.0 || gamma == 0.0) return;
  int n = max_split > 1 && across > 0.0 ? static_cast<int>(std::ceil(len / across - 1e-9)) : 1;
  n = std::clamp(n, 1, std::max(max_split, 1));
  const double spacing = len / n;
  const double core = std::max(core_factor * std::max(spacing, across), min_core);
  for (int k = 0; k < n; ++k) {
    const double f = (k + 0.5) / n - 0.5;
    out.push_back(mid + edge * f, edge * (gamma / n), core, tag, time_s);
  }
}

}  // namespace

void NearWake::release(int b, const SurfacePanels& s, const double* g, double time_s,
                       double min_core, particles::ParticleArrays& out) {
  if (!m_has_markers) return;
  const std::vector<Vec3>& E = m_end[b];
  const std::vector<Vec3>& M = m_markers[b];
  // Sides of each released region (local wake panel): span width and streamwise length.
  std::vector<double> span(m_ns), stream(m_ns);
  for (int j = 0; j < m_ns; ++j) {
    span[j] = norm(E[j + 1] - E[j]);
    stream[j] = 0.5 * (norm(M[j] - E[j]) + norm(M[j + 1] - E[j + 1]));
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
    // Trailing lines are spaced by the strip widths on either side.
    const double across =
        k == 0 ? span[0] : (k == m_ns ? span[m_ns - 1] : 0.5 * (span[k - 1] + span[k]));
    // Trailing edges stay one particle each: split, the long edges of the narrow tip strips of a
    // cosine-spaced blade would become rows of particles with cores of the tip-strip width at tip
    // vortex strength, which the explicit stretching step cannot integrate at rotor time steps
    // (it diverges at 10 deg steps); one particle keeps its core at the released length.
    const Vec3 edge = M[k] - E[k];
    const double l2 = norm2(edge);
    if (l2 == 0.0) continue;
    emit_edge((E[k] + M[k]) * 0.5, edge, dot(trail[k], edge) / l2, across, m_core_factor, min_core,
              1, wake_tag(b, WakeKind::trailing, k), time_s, out);
  }
  for (int j = 0; j < m_ns; ++j) {
    const auto c = strip_corners(E, M, j, s.sense);
    // Far edge c2 -> c3 with Gamma_j plus the previous near edge, now on the marker line from c3
    // to c2, with the previous strength; shed rows are spaced by the streamwise length.
    emit_edge((c[2] + c[3]) * 0.5, c[2] - c[3], m_pending[b][j].gamma - g[j], stream[j],
              m_core_factor, min_core, m_max_shed_per_edge, wake_tag(b, WakeKind::shed, j), time_s,
              out);
    // The pending line is as sharp as the strip's far edge it cancels (up to the newest shed
    // vorticity) at the collocation points: same (lattice) regularisation, no particle core.
    m_pending[b][j] = Pending{c[0], c[1], g[j], 0.0};
  }
}

}  // namespace rw::panel
