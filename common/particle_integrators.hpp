#pragma once
// Explicit Runge-Kutta schemes of the particle engine in Williamson's 2N-storage form
// (J. H. Williamson, Low-storage Runge-Kutta schemes, J. Comput. Phys. 35, 48-56, 1980):
//   for stage k = 0..s-1:   dq <- A_k dq + dt f(t + c_k dt, y);   y <- y + B_k dq
// so every scheme needs one extra copy of the state (dq) besides the right-hand side. Both backends
// run the same tableau. Host and device code (plain numbers only).
#include "common/particle_types.hpp"

namespace rw::particles {

struct LowStorageTableau {
  int stages = 0;
  double A[3] = {0.0, 0.0, 0.0};
  double B[3] = {0.0, 0.0, 0.0};
  double c[3] = {0.0, 0.0, 0.0};
  int order = 0;
};

// Forward Euler: y += dt f(y).
// Midpoint: y1 = y + dt/2 f(y); y += dt f(y1)      -> A = {0, -1/2}, B = {1/2, 1}, c = {0, 1/2}.
// Heun:     y1 = y + dt f(y); y += dt/2 (f(y) + f(y1)) -> A = {0, -1}, B = {1, 1/2}, c = {0, 1}
//   (stage 2: dq = -dt k1 + dt k2, y = y0 + dt k1 + (dt k2 - dt k1)/2).
// Williamson's third-order scheme (his table 1, case 7): A = {0, -5/9, -153/128},
//   B = {1/3, 15/16, 8/15}, c = {0, 1/3, 3/4}.
constexpr LowStorageTableau tableau(Integrator integrator) {
  switch (integrator) {
    case Integrator::euler:
      return {1, {0.0}, {1.0}, {0.0}, 1};
    case Integrator::rk2_midpoint:
      return {2, {0.0, -0.5}, {0.5, 1.0}, {0.0, 0.5}, 2};
    case Integrator::heun:
      return {2, {0.0, -1.0}, {1.0, 0.5}, {0.0, 1.0}, 2};
    case Integrator::rk3_williamson:
      return {3,
              {0.0, -5.0 / 9.0, -153.0 / 128.0},
              {1.0 / 3.0, 15.0 / 16.0, 8.0 / 15.0},
              {0.0, 1.0 / 3.0, 3.0 / 4.0},
              3};
  }
  return {};
}

}  // namespace rw::particles
