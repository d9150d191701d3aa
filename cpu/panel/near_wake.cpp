#include "cpu/panel/near_wake.hpp"

#include <algorithm>
#include <cmath>

namespace rw::panel {

NearWake::NearWake(int blades, int ns, double length_factor, double core_factor,
                   int max_shed_per_edge)
    : m_blades(blades),
      m_ns(ns),
      m_max_shed_per_edge(max_shed_per_edge),
      m_length_factor(length_factor),
      m_core_factor(core_factor),
      m_end(blades, std::vector<Vec3>(ns + 1)),
      m_markers(blades, std::vector<Vec3>(ns + 1)),
      m_pending(blades, std::vector<Pending>(ns)) {}

void NearWake::place_strip(int b, const SurfacePanels& s, const Vec3& free_stream, double dt) {
  m_end[b] = placed_strip(s, free_stream, dt);
}

std::vector<Vec3> NearWake::placed_strip(const SurfacePanels& s, const Vec3& free_stream,
                                         double dt) const {
  std::vector<Vec3> end(m_ns + 1);
  for (int j = 0; j <= m_ns; ++j) {
    const double speed = norm(free_stream - s.te_vel[j]);
    end[j] = s.te[j] + s.te_dir[j] * (m_length_factor * speed * dt);
  }
  return end;
}

void NearWake::place_straight(int b, const SurfacePanels& s, const Vec3& direction, double length) {
  const Vec3 d = direction / norm(direction);
  for (int j = 0; j <= m_ns; ++j) m_end[b][j] = s.te[j] + d * length;
}

void NearWake::start_markers_from_strip_ends() {
  m_markers = m_end;
  m_has_markers = true;
}

void NearWake::add_pending(SegmentSet& segments, const std::vector<double>* core_per_strip) const {
  for (const auto& blade : m_pending)
    for (std::size_t j = 0; j < blade.size(); ++j) {
      const Pending& p = blade[j];
      if (p.gamma != 0.0)
        segments.add(p.a, p.b, p.gamma, core_per_strip ? (*core_per_strip)[j] : p.core);
    }
}

}  // namespace rw::panel
