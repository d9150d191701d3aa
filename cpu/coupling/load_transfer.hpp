#pragma once
// Transfers aerodynamic section loads (piecewise constant over aerodynamic strips) to the beam's
// elements (piecewise constant over elements) so that the total force and the total moment about
// the rotation axis are preserved exactly, not just in the limit of fine meshes.
//
// A strip load f over [a, b] splits over the elements it overlaps by length. Spreading the overlap
// share evenly over an element moves its point of application from the overlap centroid to the
// element centre; the moment that removes, (x_overlap - x_element) x F, is added back as an element
// distributed moment. Both sums therefore match the aerodynamic ones to rounding.
#include <array>
#include <vector>

namespace rw::coupling {

using Vec = std::array<double, 3>;

struct SpanLoads {
  std::vector<double> edges;  // m, n + 1 increasing span coordinates along the reference line
  std::vector<Vec> force;     // N/m, per interval, in the blade frame (x spanwise)
  std::vector<Vec> moment;    // N m/m, per interval, about the reference line
};

// Maps `aero` onto intervals given by `element_edges` (same span coordinate, same frame).
// Parts of strips outside the beam are an Error (the beam must cover the lifting surface).
SpanLoads transfer_loads(const SpanLoads& aero, const std::vector<double>& element_edges);

// Integrated force (N) and moment about the span origin (N m) of a distribution; the span
// coordinate runs along x, so a point load F at x contributes x e_x cross F.
struct Resultant {
  Vec force{}, moment{};
};
Resultant resultant(const SpanLoads& loads);

}  // namespace rw::coupling
