#pragma once
// Microphone layouts: points, lines, planes (grids) and spheres. Positions are relative to the
// hub at source time 0 in hub axes (m); whether they then travel with the hub is set by HubMotion.
#include <string>
#include <vector>

#include "common/case_model.hpp"
#include "common/vec3.hpp"

namespace rw::acoustics {

struct ObserverSet {
  std::vector<Vec3> positions_m;
  // "points", "line", "plane" or "sphere": tells the writers how to draw the set.
  std::string layout = "points";
  // Plane: n_u x n_v points, index = iv * n_u + iu, local axes u and v (for contour maps).
  // Sphere: n_u polar x n_v azimuthal points. Line: n_u points.
  int n_u = 0, n_v = 0;
  // Plane: coordinates along the two axes (m); line: distance along it (m);
  // sphere: polar and azimuth angles (rad).
  std::vector<double> u_coord, v_coord;
  // Plane: its centre and unit axes (hub axes), so maps can draw the rotor disc in (u, v).
  Vec3 origin_m, u_axis, v_axis;
};

ObserverSet point_observers(const std::vector<Vec3>& points_m);
// n points from start to end inclusive (n >= 2).
ObserverSet line_observers(const Vec3& start_m, const Vec3& end_m, int n);
// Rectangular grid centred at centre_m spanning [-half_u, half_u] x [-half_v, half_v] along the
// unit axes u_axis and v_axis (orthogonalised), n_u x n_v points (each >= 2).
ObserverSet plane_observers(const Vec3& centre_m, const Vec3& u_axis, const Vec3& v_axis,
                            double half_u_m, double half_v_m, int n_u, int n_v);
// Sphere of radius about centre: n_polar polar angles from 0 to pi inclusive (from +z) times
// n_azimuth azimuth angles over [0, 2 pi).
ObserverSet sphere_observers(const Vec3& centre_m, double radius_m, int n_polar, int n_azimuth);

// The microphones of one group of a case or noise job. Its coordinates are in the wind-tunnel frame
// (x along the free stream, z up, origin at the hub); the shaft is tilted aft by shaft_angle_rad
// relative to it, so they are turned into hub axes, where the tunnel flow is
// U (cos a, 0, sin a). Grids span origin ... origin + edge_u + edge_v.
ObserverSet observer_set(const ObserverGroup& group, double shaft_angle_rad = 0.0);

}  // namespace rw::acoustics
