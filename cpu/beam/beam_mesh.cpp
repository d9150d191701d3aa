#include "cpu/beam/beam_mesh.hpp"

#include <cmath>

#include "common/error.hpp"

namespace rw::beam {

BeamMesh build_mesh(const CurveDescription& curve, const std::vector<double>& node_arc) {
  if (node_arc.size() < 2) throw rw::InputError("beam mesh: at least one element is needed");
  BeamMesh mesh;
  mesh.node_arc = node_arc;
  for (double s : node_arc) {
    mesh.node_position.push_back(curve.position(s));
    mesh.node_frame.push_back(curve.frame(s));
  }
  for (std::size_t i = 0; i + 1 < node_arc.size(); ++i) {
    const double len = node_arc[i + 1] - node_arc[i];
    if (!(len > 0.0)) throw rw::InputError("beam mesh: node stations must increase strictly");
    const double s_mid = 0.5 * (node_arc[i] + node_arc[i + 1]);
    BeamElement e;
    e.length = len;
    e.frame = curve.frame(s_mid);
    e.midpoint = curve.position(s_mid);
    e.section = curve.section(s_mid);
    e.compliance = compliance_matrix(e.section);
    e.mass = mass_matrix(e.section);
    mesh.elements.push_back(e);
  }
  return mesh;
}

std::vector<double> uniform_arc(double length, int n_elements) {
  std::vector<double> s(n_elements + 1);
  for (int j = 0; j <= n_elements; ++j) s[j] = length * j / n_elements;
  return s;
}

BeamMesh straight_beam(const V3<double>& origin, const M3<double>& frame, double length,
                       int n_elements, const SectionProperties& section) {
  CurveDescription c;
  c.position = [=](double s) {
    return V3<double>{origin[0] + s * frame[0][0], origin[1] + s * frame[1][0],
                      origin[2] + s * frame[2][0]};
  };
  c.frame = [=](double) { return frame; };
  c.section = [=](double) { return section; };
  return build_mesh(c, uniform_arc(length, n_elements));
}

M3<double> rotation_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
M3<double> rotation_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}
M3<double> rotation_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

}  // namespace rw::beam
