#include "cpu/particles/far_nodes.hpp"

#include "cpu/particles/pair_interactions.hpp"

namespace rw::particles::cpu {
namespace {

// The loops over far nodes read the arrays through restrict pointers and keep every value in a
// register, so that they vectorise; velocity and gradient are two loops (with all twelve sums in
// one the loop stays scalar, as the pair loops' in pair_interactions.cpp).
#define RW_FAR_NODE_HEAD                            \
  const float* __restrict cx = far.f[0].data();     \
  const float* __restrict cy = far.f[1].data();     \
  const float* __restrict cz = far.f[2].data();     \
  const float* __restrict ax = far.f[3].data();     \
  const float* __restrict ay = far.f[4].data();     \
  const float* __restrict az = far.f[5].data();     \
  const float* __restrict m0 = far.f[6].data();     \
  const float* __restrict m1 = far.f[7].data();     \
  const float* __restrict m2 = far.f[8].data();     \
  const float* __restrict m3 = far.f[9].data();     \
  const float* __restrict m4 = far.f[10].data();    \
  const float* __restrict m5 = far.f[11].data();    \
  const float* __restrict m6 = far.f[12].data();    \
  const float* __restrict m7 = far.f[13].data();    \
  const float* __restrict m8 = far.f[14].data();    \
  const float* __restrict core2 = far.f[15].data(); \
  const std::size_t n = far.count

#define RW_FAR_NODE_TERMS                                                                \
  const Vec3f R{x - cx[q], y - cy[q], z - cz[q]};                                        \
  const Vec3f A{ax[q], ay[q], az[q]};                                                    \
  const Vec3f M0{m0[q], m1[q], m2[q]}, M1{m3[q], m4[q], m5[q]}, M2{m6[q], m7[q], m8[q]}; \
  float g1, g2, g3;                                                                      \
  wl_radial_terms(dot(R, R), core2[q], g1, g2, g3)

RW_PARTICLE_CLONES Vec3f far_velocity_loop(const FarNodes& far, float x, float y, float z) {
  RW_FAR_NODE_HEAD;
  float ux = 0, uy = 0, uz = 0;
#pragma omp simd reduction(+ : ux, uy, uz)
  for (std::size_t q = 0; q < n; ++q) {
    RW_FAR_NODE_TERMS;
    const Vec3f v = multipole_velocity(R, A, M0, M1, M2, g1, g2);
    ux += v.x;
    uy += v.y;
    uz += v.z;
  }
  return {ux, uy, uz};
}

RW_PARTICLE_CLONES void far_gradient_loop(const FarNodes& far, float x, float y, float z,
                                          float* out) {
  RW_FAR_NODE_HEAD;
  float s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0, s8 = 0;
#pragma omp simd reduction(+ : s0, s1, s2, s3, s4, s5, s6, s7, s8)
  for (std::size_t q = 0; q < n; ++q) {
    RW_FAR_NODE_TERMS;
    const Jacobian3T<float> d = multipole_velocity_gradient(R, A, M0, M1, M2, g1, g2, g3);
    s0 += d.x.x;
    s1 += d.x.y;
    s2 += d.x.z;
    s3 += d.y.x;
    s4 += d.y.y;
    s5 += d.y.z;
    s6 += d.z.x;
    s7 += d.z.y;
    s8 += d.z.z;
  }
  const float sums[9] = {s0, s1, s2, s3, s4, s5, s6, s7, s8};
  for (int k = 0; k < 9; ++k) out[k] = sums[k];
}

#undef RW_FAR_NODE_HEAD
#undef RW_FAR_NODE_TERMS

}  // namespace

Vec3f far_velocity(const FarNodes& far, float x, float y, float z) {
  return far_velocity_loop(far, x, y, z);
}
void far_gradient(const FarNodes& far, float x, float y, float z, float* g) {
  far_gradient_loop(far, x, y, z, g);
}

}  // namespace rw::particles::cpu
