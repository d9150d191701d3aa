// OpenMP all-pairs sums. Targets are spread over threads in chunks; for one target the loop over
// all sources is an `omp simd` reduction over FP32 SoA arrays, compiled three times
// (target_clones: AVX-512, AVX2+FMA, baseline SSE2) and picked at load time for the CPU at hand,
// so the build needs no -march flag. The file is built with -ffp-contract=fast (a*b+c fused, no
// reassociation beyond the simd reduction the pragma allows; not -ffast-math) and -fno-math-errno
// (sqrt need not set errno, which would keep it scalar; the results are the same).
//
// Why FP32 is enough: particle strengths and positions carry ~1e-3 discretisation error already;
// a sum of N terms in FP32 has a relative rounding error ~ sqrt(N) * 6e-8 (about 6e-5 at N = 1e6,
// pairwise-like in the simd lanes), measured against the FP64 reference in the tests.
#include "cpu/particles/pair_interactions.hpp"

#include <omp.h>

#include "common/vortex_kernels.hpp"

namespace rw::particles::cpu {
namespace {

// Sums over all sources for one target (alpha_t unused in velocity and gradient modes).
// out: U[3], then A[3] and G[3] (stretching) or A[3], G unused, and M[9] (gradient).

// The nine gradient moments M_ij = sum fp (r x alpha)_i r_j of one target, out[9]. A loop of its
// own: with them in the velocity loop (15 reductions) GCC leaves the loop scalar, 20 times slower.
// Its head repeats target_sums' on purpose: moving the pair terms into a helper returning them
// (a struct, structured bindings) left every mode's loop scalar.
template <Kernel K>
RW_PARTICLE_CLONES void gradient_moments(const SourceArrays& s, float tx, float ty, float tz,
                                         float* out) {
  float M0 = 0, M1 = 0, M2 = 0, M3 = 0, M4 = 0, M5 = 0, M6 = 0, M7 = 0, M8 = 0;
  const float* __restrict sx = s.x;
  const float* __restrict sy = s.y;
  const float* __restrict sz = s.z;
  const float* __restrict sax = s.alpha_x;
  const float* __restrict say = s.alpha_y;
  const float* __restrict saz = s.alpha_z;
  const float* __restrict ssg = s.sigma;
  const std::size_t n = s.count;
#pragma omp simd reduction(+ : M0, M1, M2, M3, M4, M5, M6, M7, M8)
  for (std::size_t q = 0; q < n; ++q) {
    const Vec3f r{tx - sx[q], ty - sy[q], tz - sz[q]};
    const Vec3f a{sax[q], say[q], saz[q]};
    const float r2 = dot(r, r);
    float f, fp;
    if constexpr (K == Kernel::winckelmans_leonard) {
      wl_factors(r2, ssg[q] * ssg[q], f, fp);
    } else {
      gaussian_factors(r2, ssg[q], f, fp);
    }
    const Vec3f c = cross(r, a);
    const Vec3f qv{fp * r.x, fp * r.y, fp * r.z};
    M0 += c.x * qv.x;
    M1 += c.x * qv.y;
    M2 += c.x * qv.z;
    M3 += c.y * qv.x;
    M4 += c.y * qv.y;
    M5 += c.y * qv.z;
    M6 += c.z * qv.x;
    M7 += c.z * qv.y;
    M8 += c.z * qv.z;
  }
  const float m[9] = {M0, M1, M2, M3, M4, M5, M6, M7, M8};
  for (int k = 0; k < 9; ++k) out[k] = m[k];
}

template <Kernel K, PairMode M>
RW_PARTICLE_CLONES void target_sums(const SourceArrays& s, float tx, float ty, float tz, float atx,
                                    float aty, float atz, float* out) {
  float Ux = 0, Uy = 0, Uz = 0, Ax = 0, Ay = 0, Az = 0, Gx = 0, Gy = 0, Gz = 0;
  const float* __restrict sx = s.x;
  const float* __restrict sy = s.y;
  const float* __restrict sz = s.z;
  const float* __restrict sax = s.alpha_x;
  const float* __restrict say = s.alpha_y;
  const float* __restrict saz = s.alpha_z;
  const float* __restrict ssg = s.sigma;
  const std::size_t n = s.count;
#pragma omp simd reduction(+ : Ux, Uy, Uz, Ax, Ay, Az, Gx, Gy, Gz)
  for (std::size_t q = 0; q < n; ++q) {
    const Vec3f r{tx - sx[q], ty - sy[q], tz - sz[q]};
    const Vec3f a{sax[q], say[q], saz[q]};
    const float r2 = dot(r, r);
    float f, fp;
    if constexpr (K == Kernel::winckelmans_leonard) {
      wl_factors(r2, ssg[q] * ssg[q], f, fp);
    } else {
      gaussian_factors(r2, ssg[q], f, fp);
    }
    const Vec3f c = cross(r, a);
    Ux += f * c.x;
    Uy += f * c.y;
    Uz += f * c.z;
    if constexpr (M != PairMode::velocity) {
      Ax += f * a.x;
      Ay += f * a.y;
      Az += f * a.z;
    }
    if constexpr (M == PairMode::transposed) {
      const float h = fp * (atx * c.x + aty * c.y + atz * c.z);
      Gx += h * r.x;
      Gy += h * r.y;
      Gz += h * r.z;
    } else if constexpr (M == PairMode::classical) {
      const float h = fp * (atx * r.x + aty * r.y + atz * r.z);
      Gx += h * c.x;
      Gy += h * c.y;
      Gz += h * c.z;
    }
  }
  out[0] = Ux;
  out[1] = Uy;
  out[2] = Uz;
  out[3] = Ax;
  out[4] = Ay;
  out[5] = Az;
  out[6] = Gx;
  out[7] = Gy;
  out[8] = Gz;
  if constexpr (M == PairMode::gradient) gradient_moments<K>(s, tx, ty, tz, out + 9);
  (void)atx;
  (void)aty;
  (void)atz;
}

template <Kernel K, PairMode M>
void target_range(const SourceArrays& s, const TargetArrays& t, const PairOutputs& o,
                  std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const bool has_alpha = t.alpha_x != nullptr;
    const Vec3f at = has_alpha ? Vec3f{t.alpha_x[i], t.alpha_y[i], t.alpha_z[i]} : Vec3f{};
    float sum[18];
    target_sums<K, M>(s, t.x[i], t.y[i], t.z[i], at.x, at.y, at.z, sum);
    const Vec3f u = finish_velocity(Vec3f{sum[0], sum[1], sum[2]});
    o.u[i] += u.x;
    o.v[i] += u.y;
    o.w[i] += u.z;
    const PairSums<float> ps{
        {sum[0], sum[1], sum[2]}, {sum[3], sum[4], sum[5]}, {sum[6], sum[7], sum[8]}};
    if constexpr (M == PairMode::transposed || M == PairMode::classical) {
      const Vec3f da =
          M == PairMode::transposed ? finish_transposed(ps, at) : finish_classical(ps, at);
      o.dalpha_x[i] += da.x;
      o.dalpha_y[i] += da.y;
      o.dalpha_z[i] += da.z;
    } else if constexpr (M == PairMode::gradient) {
      float g[9];
      finish_gradient(sum + 9, ps.A, g);
      for (int k = 0; k < 9; ++k) o.grad[k][i] += g[k];
    }
  }
}

template <Kernel K>
void kernel_range(PairMode m, const SourceArrays& s, const TargetArrays& t, const PairOutputs& o,
                  std::size_t b, std::size_t e) {
  switch (m) {
    case PairMode::velocity:
      target_range<K, PairMode::velocity>(s, t, o, b, e);
      break;
    case PairMode::transposed:
      target_range<K, PairMode::transposed>(s, t, o, b, e);
      break;
    case PairMode::classical:
      target_range<K, PairMode::classical>(s, t, o, b, e);
      break;
    case PairMode::gradient:
      target_range<K, PairMode::gradient>(s, t, o, b, e);
      break;
  }
}

}  // namespace

void pair_interactions(Kernel kernel, PairMode mode, const SourceArrays& sources,
                       const TargetArrays& targets, const PairOutputs& out) {
  if (targets.count == 0 || sources.count == 0) return;
  // Chunks of 32 targets: enough of them to balance threads, each long enough (32 N pairs) that
  // scheduling costs nothing.
  constexpr std::size_t chunk = 32;
  const std::ptrdiff_t chunks = std::ptrdiff_t((targets.count + chunk - 1) / chunk);
  // Below ~1e6 pairs (about a millisecond on one core) threads cost more than they save,
  // especially on a loaded machine where waking them takes longer than the work.
  const bool parallel = double(targets.count) * double(sources.count) > 1e6;
#pragma omp parallel for schedule(dynamic, 1) if (parallel)
  for (std::ptrdiff_t c = 0; c < chunks; ++c) {
    const std::size_t b = std::size_t(c) * chunk;
    const std::size_t e = b + chunk < targets.count ? b + chunk : targets.count;
    pair_interactions_serial(kernel, mode, sources, targets, out, b, e);
  }
}

void pair_interactions_serial(Kernel kernel, PairMode mode, const SourceArrays& sources,
                              const TargetArrays& targets, const PairOutputs& out,
                              std::size_t begin, std::size_t end) {
  if (kernel == Kernel::winckelmans_leonard) {
    kernel_range<Kernel::winckelmans_leonard>(mode, sources, targets, out, begin, end);
  } else {
    kernel_range<Kernel::gaussian>(mode, sources, targets, out, begin, end);
  }
}

}  // namespace rw::particles::cpu
