#pragma once
// Shared set-up for the beam verification tests: uniform straight cantilevers along x.
#include <cmath>

#include "common/units.hpp"
#include "cpu/beam/beam_system.hpp"

namespace rw::beam::testing {

// Isotropic section with bending stiffness ei about both axes; the other stiffnesses are
// `stiff_factor` times ei / length^2 so the beam is practically inextensible and unshearable.
inline SectionProperties stiff_section(double ei, double length, double stiff_factor) {
  SectionProperties s;
  s.EI2 = s.EI3 = ei;
  s.EA = s.GA2 = s.GA3 = stiff_factor * ei / (length * length);
  s.GJ = ei;
  return s;
}

inline BeamSystem cantilever(const SectionProperties& s, double length, int n) {
  BeamSystem sys(straight_beam({0, 0, 0}, identity3(), length, n, s));
  sys.clamp(0);
  return sys;
}

// Observed order of convergence from three solutions on meshes h, h/2, h/4 (no reference needed).
inline double observed_order(double coarse, double medium, double fine) {
  return std::log2(std::abs(coarse - medium) / std::abs(medium - fine));
}

}  // namespace rw::beam::testing
