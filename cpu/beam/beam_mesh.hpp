#pragma once
// Discretised reference line: nodes 0..N and elements 0..N-1 (element i joins nodes i and i+1).
// Frames (all matrices map components in the named frame to components in frame a):
//   a  the frame the equations are written in: the rotating hub frame of a blade (x radial along
//      the unconed blade, z along the shaft, y = z x x towards the direction of motion), or any
//      fixed frame for a non-rotating beam;
//   b  the undeformed section frame (b1 tangent to the reference line, b2 chordwise to the leading
//      edge, b3 flapwise), given per node and at each element midpoint; it carries pre-twist,
//      precone and initial curvature;
//   B  the deformed section frame, B = R(theta) b with theta the Wiener-Milenkovic parameters of
//      the rotation of the section measured in frame a.
#include <functional>
#include <vector>

#include "cpu/beam/section_properties.hpp"
#include "cpu/beam/small_matrix.hpp"

namespace rw::beam {

struct BeamElement {
  double length = 0.0;        // arc length of the undeformed element [m]
  M3<double> frame{};         // C_ab at the element midpoint
  V3<double> midpoint{};      // undeformed midpoint position in a [m]
  SectionProperties section;  // properties at the midpoint
  Mat6 compliance = Mat6::Zero();
  Mat6 mass = Mat6::Zero();
};

struct BeamMesh {
  std::vector<V3<double>> node_position;  // undeformed node positions in a [m]
  std::vector<M3<double>> node_frame;     // C_ab at the nodes
  std::vector<double> node_arc;           // arc length from node 0 [m]
  std::vector<BeamElement> elements;
  int n_elements() const { return static_cast<int>(elements.size()); }
  int n_nodes() const { return static_cast<int>(node_position.size()); }
};

// A reference line given by its arc-length parametrisation s in [0, length]: position(s) in a,
// frame(s) = C_ab(s) and the section at s. Nodes at s_j from `node_arc` (increasing, first 0,
// last `length`); element data at the midpoints (second-order accurate, like the rest of the
// scheme).
struct CurveDescription {
  std::function<V3<double>(double)> position;
  std::function<M3<double>(double)> frame;
  std::function<SectionProperties(double)> section;
};
BeamMesh build_mesh(const CurveDescription& curve, const std::vector<double>& node_arc);

// Equally spaced nodes on [0, length].
std::vector<double> uniform_arc(double length, int n_elements);

// A straight uniform beam from `origin` along the first column of `frame`.
BeamMesh straight_beam(const V3<double>& origin, const M3<double>& frame, double length,
                       int n_elements, const SectionProperties& section);

// Elementary rotations (active, right-handed) about the coordinate axes [rad].
M3<double> rotation_x(double angle);
M3<double> rotation_y(double angle);
M3<double> rotation_z(double angle);

}  // namespace rw::beam
