#include "cpu/acoustics/observers.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw::acoustics {

ObserverSet point_observers(const std::vector<Vec3>& points_m) {
  ObserverSet s;
  s.positions_m = points_m;
  s.layout = "points";
  s.n_u = static_cast<int>(points_m.size());
  s.n_v = 1;
  return s;
}

ObserverSet line_observers(const Vec3& start_m, const Vec3& end_m, int n) {
  if (n < 2) throw Error("line_observers: at least 2 points are needed");
  ObserverSet s;
  s.layout = "line";
  s.n_u = n;
  s.n_v = 1;
  const double length = norm(end_m - start_m);
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    s.positions_m.push_back(start_m + f * (end_m - start_m));
    s.u_coord.push_back(f * length);
  }
  return s;
}

ObserverSet plane_observers(const Vec3& centre_m, const Vec3& u_axis, const Vec3& v_axis,
                            double half_u_m, double half_v_m, int n_u, int n_v) {
  if (n_u < 2 || n_v < 2) throw Error("plane_observers: at least 2 x 2 points are needed");
  const Vec3 eu = u_axis / norm(u_axis);
  Vec3 ev = v_axis - dot(v_axis, eu) * eu;  // Gram-Schmidt so the grid is rectangular
  ev = ev / norm(ev);
  ObserverSet s;
  s.layout = "plane";
  s.origin_m = centre_m;
  s.u_axis = eu;
  s.v_axis = ev;
  s.n_u = n_u;
  s.n_v = n_v;
  for (int i = 0; i < n_u; ++i) s.u_coord.push_back(-half_u_m + 2.0 * half_u_m * i / (n_u - 1));
  for (int j = 0; j < n_v; ++j) s.v_coord.push_back(-half_v_m + 2.0 * half_v_m * j / (n_v - 1));
  for (int j = 0; j < n_v; ++j)
    for (int i = 0; i < n_u; ++i)
      s.positions_m.push_back(centre_m + s.u_coord[i] * eu + s.v_coord[j] * ev);
  return s;
}

ObserverSet sphere_observers(const Vec3& centre_m, double radius_m, int n_polar, int n_azimuth) {
  if (n_polar < 2 || n_azimuth < 1)
    throw Error("sphere_observers: need n_polar >= 2, n_azimuth >= 1");
  ObserverSet s;
  s.layout = "sphere";
  s.n_u = n_polar;
  s.n_v = n_azimuth;
  for (int i = 0; i < n_polar; ++i) s.u_coord.push_back(pi * i / (n_polar - 1));
  for (int j = 0; j < n_azimuth; ++j) s.v_coord.push_back(2.0 * pi * j / n_azimuth);
  for (int j = 0; j < n_azimuth; ++j)
    for (int i = 0; i < n_polar; ++i) {
      const double th = s.u_coord[i], ph = s.v_coord[j];
      s.positions_m.push_back(centre_m + radius_m * Vec3{std::sin(th) * std::cos(ph),
                                                         std::sin(th) * std::sin(ph),
                                                         std::cos(th)});
    }
  return s;
}

namespace {

// Tunnel frame to hub axes: a rotation about y taking (1, 0, 0) to (cos a, 0, sin a).
Vec3 tunnel_to_hub(const std::vector<double>& v, double a) {
  return {std::cos(a) * v[0] - std::sin(a) * v[2], v[1], std::sin(a) * v[0] + std::cos(a) * v[2]};
}

}  // namespace

ObserverSet observer_set(const ObserverGroup& g, double a) {
  switch (g.kind) {
    case ObserverKind::point:
      return point_observers({tunnel_to_hub(g.origin, a)});
    case ObserverKind::line:
      return line_observers(tunnel_to_hub(g.origin, a), tunnel_to_hub(g.end, a), g.count_u);
    case ObserverKind::grid: {
      const Vec3 u = tunnel_to_hub(g.axis_u, a), v = tunnel_to_hub(g.axis_v, a);
      return plane_observers(tunnel_to_hub(g.origin, a) + 0.5 * u + 0.5 * v, u / norm(u),
                             v / norm(v), 0.5 * norm(u), 0.5 * norm(v), g.count_u, g.count_v);
    }
    case ObserverKind::sphere:
      return sphere_observers(tunnel_to_hub(g.origin, a), g.radius, g.count_u, g.count_v);
  }
  throw Error("observer group '" + g.name + "': unknown kind");
}

}  // namespace rw::acoustics
