#include "cpu/panel/wake_diagnosis.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "cpu/panel/near_wake.hpp"

namespace rw::panel {

std::string describe_strongest(const particles::ParticleArrays& cloud,
                               const std::vector<SurfacePanels>& surfaces, double time_s,
                               double omega) {
  if (cloud.size() == 0) return "The wake is empty.";
  std::size_t k = 0;
  for (std::size_t i = 1; i < cloud.size(); ++i)
    if (norm(cloud.alpha(i)) > norm(cloud.alpha(k))) k = i;
  const Vec3 x = cloud.position(k);
  double best = std::numeric_limits<double>::infinity();
  int blade = -1;
  double chord = 0.0;
  for (std::size_t b = 0; b < surfaces.size(); ++b) {
    const SurfacePanels& s = surfaces[b];
    for (int p = 0; p < s.panels(); ++p) {
      const double d = norm(x - s.colloc[p]);
      if (d >= best) continue;
      best = d;
      blade = static_cast<int>(b);
      chord = 0.0;
      const int j = p / s.nc;
      for (int i = 0; i < s.nc; ++i) chord += s.dc[j * s.nc + i];
    }
  }
  const std::int32_t tag = cloud.tag[k];
  const double age = time_s - cloud.birth_time[k];
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "Strongest particle: %s particle of blade %d, node %d, released %.3g s (%.3g "
                "revolutions) ago, core %.3g mm, at (%.4g, %.4g, %.4g) m in hub axes, %.3g local "
                "chords from blade %d.",
                tag_kind(tag) == WakeKind::trailing ? "trailing" : "shed", tag_blade(tag),
                tag_node(tag), age, omega > 0.0 ? age * omega / (2.0 * std::numbers::pi) : 0.0,
                1e3 * cloud.sigma[k], x.x, x.y, x.z, chord > 0.0 ? best / chord : 0.0, blade);
  return buf;
}

}  // namespace rw::panel
