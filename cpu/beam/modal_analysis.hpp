#pragma once
// Natural frequencies and modes of the beam linearised about its current (steady) state.
// The time-discrete residual with rate(q) = a0 q + history is affine in a0 once the history is
// chosen to make every rate vanish at the linearisation point, so one evaluation at a0 = 0 gives
// the stiffness K (including centrifugal stiffening and the steady loads) and one at a0 = 1 gives
// K + D, D being the derivative with respect to the rates (mass and gyroscopic terms). Modes
// exp(s t) phi satisfy (K + s D) phi = 0, solved as the standard eigenproblem of -K^-1 D
// (eigenvalue 1/s) restricted to the unknowns that carry rates.
#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "cpu/beam/beam_system.hpp"

namespace rw::beam {

struct BeamMode {
  double frequency = 0.0;  // damped natural frequency Im(s) [rad/s]
  double growth = 0.0;     // Re(s) [1/s] (zero for a conservative system)
  Eigen::VectorXcd shape;  // eigenvector over all unknowns of the BeamSystem
  // Fractions of the modal displacement in the three kinds, measured at the nodes in the
  // undeformed section frame: flap (b3), lag (b2), torsion (rotation about b1).
  double flap_share = 0.0, lag_share = 0.0, torsion_share = 0.0, axial_share = 0.0;
};

// The lowest `count` modes with positive frequency, sorted by frequency.
std::vector<BeamMode> modal_analysis(const BeamSystem& system, int count);

}  // namespace rw::beam
