#include "cpu/acoustics/noise_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "common/error.hpp"
#include "cpu/acoustics/f1a_kernels.hpp"
#include "cpu/acoustics/retarded_time.hpp"

namespace rw::acoustics {
namespace {

// Observers handled together by one thread: each element's samples are read from memory once
// per tile and reused from cache for the tile's observers.
constexpr int kObserverTile = 8;

// Interpolant of p(t) on one interval [t_k, t_k+1): cubic Lagrange through t[k-1..k+2] on the
// uneven reception times (error O(dt^4)) or linear through t[k..k+1] (O(dt^2)). The Lagrange
// denominators are set up once per interval, then each query costs a few products.
struct IntervalInterpolant {
  double t0, t1, t2, t3;  // nodes
  double c0, c1, c2, c3;  // p_i / prod_{m != i} (t_i - t_m)
  bool linear;
  double p0, slope;

  IntervalInterpolant(const double* t, const double* p, int k, Interpolation how) {
    linear = how == Interpolation::linear;
    if (linear) {
      t0 = t[k];
      p0 = p[k];
      slope = (p[k + 1] - p[k]) / (t[k + 1] - t[k]);
      t1 = t2 = t3 = c0 = c1 = c2 = c3 = 0.0;
      return;
    }
    t0 = t[k - 1], t1 = t[k], t2 = t[k + 1], t3 = t[k + 2];
    c0 = p[k - 1] / ((t0 - t1) * (t0 - t2) * (t0 - t3));
    c1 = p[k] / ((t1 - t0) * (t1 - t2) * (t1 - t3));
    c2 = p[k + 1] / ((t2 - t0) * (t2 - t1) * (t2 - t3));
    c3 = p[k + 2] / ((t3 - t0) * (t3 - t1) * (t3 - t2));
    p0 = slope = 0.0;
  }
  double operator()(double tq) const {
    if (linear) return p0 + slope * (tq - t0);
    const double d0 = tq - t0, d1 = tq - t1, d2 = tq - t2, d3 = tq - t3;
    return c0 * d1 * d2 * d3 + c1 * d0 * d2 * d3 + c2 * d0 * d1 * d3 + c3 * d0 * d1 * d2;
  }
};

// One observer's state while the elements are folded in.
struct ObserverWork {
  Vec3 x0;
  Vec3 v_obs;
  double c = 0.0;
  // Uniform grid ts + j dtg, j < n (periodic: j taken mod n), or explicit times.
  double ts = 0.0, dtg = 0.0;
  int n = 0;
  const std::vector<double>* explicit_t = nullptr;
  bool periodic = false;
  Interpolation how = Interpolation::cubic;
  // Extended arrays: index i holds source step k = i - 1 (so k = -1 .. n_steps + 1 fit).
  std::vector<double> t_ext, p_ext;
  std::vector<double>* thickness = nullptr;
  std::vector<double>* loading = nullptr;
};

// Reception time of sample y emitted at tau; rvec = x(t) - y and r = |rvec| = c (t - tau).
inline double reception(const ObserverWork& w, double tau, const Vec3& y, Vec3& rvec, double& r) {
  const Vec3 d = w.x0 + tau * w.v_obs - y;
  const double s = emission_delay_s(d, w.v_obs, w.c);
  rvec = d + s * w.v_obs;
  r = w.c * s;
  return tau + s;
}

// Folds the element's series (already in w.t_ext / w.p_ext) into out.
void accumulate(const ObserverWork& w, int n_steps, std::vector<double>& out) {
  const double* t = w.t_ext.data() + 1;  // t[k], k = -1 .. n_steps + 1
  const double* p = w.p_ext.data() + 1;
  if (w.explicit_t) {
    for (std::size_t j = 0; j < w.explicit_t->size(); ++j) {
      const double tq = (*w.explicit_t)[j];
      // Interval k with t[k] <= tq < t[k+1], stencil k-1..k+2 inside 0..n_steps-1.
      const double* it = std::upper_bound(t, t + n_steps, tq);
      const int k = static_cast<int>(it - t) - 1;
      if (k < 1 || k > n_steps - 3)
        throw Error("evaluate_noise: observer time " + std::to_string(tq) +
                    " s lies outside the window covered by the source history");
      out[j] += IntervalInterpolant(t, p, k, w.how)(tq);
    }
    return;
  }
  const int k_begin = w.periodic ? 0 : 1;
  const int k_end = w.periodic ? n_steps : n_steps - 2;  // intervals [t_k, t_k+1), k < k_end
  const double inv_dtg = 1.0 / w.dtg;
  for (int k = k_begin; k < k_end; ++k) {
    // Grid points in [t_k, t_k+1): each point falls in exactly one interval.
    long j_lo = static_cast<long>(std::ceil((t[k] - w.ts) * inv_dtg));
    long j_hi = static_cast<long>(std::ceil((t[k + 1] - w.ts) * inv_dtg)) - 1;
    if (!w.periodic) {
      j_lo = std::max(j_lo, 0L);
      j_hi = std::min(j_hi, static_cast<long>(w.n) - 1);
    }
    if (j_hi < j_lo) continue;
    const IntervalInterpolant f(t, p, k, w.how);
    // Periodic: reception times lie within about one period of the grid start, so wrapping by
    // whole periods takes a step or two (an integer modulo per point would cost more).
    long jj = j_lo;
    if (w.periodic) {
      while (jj < 0) jj += w.n;
      while (jj >= w.n) jj -= w.n;
    }
    for (long j = j_lo; j <= j_hi; ++j) {
      out[jj] += f(w.ts + j * w.dtg);
      if (++jj == w.n) jj = 0;
    }
  }
}

// Fills w.t_ext / w.p_ext for one element, extending periodically when asked.
template <class Sample, class Pressure>
void element_series(ObserverWork& w, const EmissionSet& es, const Sample* samples,
                    Pressure pressure) {
  const int n = es.n_steps;
  for (int k = 0; k < n; ++k) {
    const double tau = es.tau0_s + k * es.dtau_s;
    Vec3 rvec;
    double r;
    w.t_ext[k + 1] = reception(w, tau, samples[k].y_m, rvec, r);
    w.p_ext[k + 1] = pressure(samples[k], rvec, r);
  }
  // Formulation 1A is singular where M_r reaches 1; reception times then stop increasing.
  for (int k = 1; k < n; ++k)
    if (!(w.t_ext[k + 1] > w.t_ext[k]))
      throw Error(
          "evaluate_noise: a source moves at or above the speed of sound towards an observer "
          "(M_r >= 1): Formulation 1A does not apply");
  if (es.periodic) {
    const double period = es.period_s();
    w.t_ext[0] = w.t_ext[n] - period;
    w.p_ext[0] = w.p_ext[n];
    w.t_ext[n + 1] = w.t_ext[1] + period;
    w.p_ext[n + 1] = w.p_ext[1];
    w.t_ext[n + 2] = w.t_ext[2] + period;
    w.p_ext[n + 2] = w.p_ext[2];
  }
}

// Sets up the observer's time grid and output arrays.
void prepare(ObserverWork& w, ObserverSignal& sig, const EmissionSet& es, const HubMotion& motion,
             const ObserverTimeGrid& grid) {
  const int n = es.n_steps;
  if (grid.mode == ObserverTimeGrid::Mode::explicit_times) {
    w.explicit_t = &grid.times_s;
    sig.t_s = grid.times_s;
  } else if (grid.mode == ObserverTimeGrid::Mode::periodic) {
    // Start one hub-distance delay after the first emission (any start would do).
    const Vec3 hub0 = es.tau0_s * motion.hub_velocity_m_s;
    Vec3 rvec;
    double r;
    w.ts = reception(w, es.tau0_s, hub0, rvec, r);
    w.n = grid.n_samples;
    w.dtg = es.period_s() / w.n;
  } else {
    // Window every element covers with a full cubic stencil: samples 1 .. n-2.
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    auto cover = [&](const auto& samples) {
      const std::size_t count = samples.size() / n;
      for (std::size_t e = 0; e < count; ++e) {
        Vec3 rv;
        double r;
        lo = std::max(lo, reception(w, es.tau0_s + es.dtau_s, samples[e * n + 1].y_m, rv, r));
        hi = std::min(
            hi, reception(w, es.tau0_s + (n - 2) * es.dtau_s, samples[e * n + n - 2].y_m, rv, r));
      }
    };
    cover(es.thickness);
    cover(es.compact_thickness);
    cover(es.loading);
    if (!(hi > lo)) throw Error("evaluate_noise: the source history covers no common window");
    w.n = grid.n_samples;
    w.ts = lo;
    w.dtg = (hi - lo) / (w.n - 1) * (1.0 - 1e-12);  // keep the last point strictly inside
  }
  if (!w.explicit_t) {
    sig.t_s.resize(w.n);
    for (int j = 0; j < w.n; ++j) sig.t_s[j] = w.ts + j * w.dtg;
  }
  sig.thickness_pa.assign(sig.t_s.size(), 0.0);
  sig.loading_pa.assign(sig.t_s.size(), 0.0);
  w.thickness = &sig.thickness_pa;
  w.loading = &sig.loading_pa;
  w.t_ext.assign(n + 3, 0.0);
  w.p_ext.assign(n + 3, 0.0);
}

}  // namespace

Vec3 observer_position(const Vec3& x0_m, const HubMotion& motion, double t_s) {
  return x0_m + t_s * observer_velocity(motion);
}

NoiseResult evaluate_noise(const EmissionSet& es, const ObserverSet& observers,
                           const Medium& medium, const HubMotion& motion,
                           const ObserverTimeGrid& grid) {
  const int n = es.n_steps;
  if (n < 4) throw Error("evaluate_noise: at least 4 source time steps are needed");
  if (grid.mode == ObserverTimeGrid::Mode::periodic && !es.periodic)
    throw Error("evaluate_noise: a periodic observer grid needs a periodic source history");
  if (es.periodic && !motion.observers_move_with_hub && norm(motion.hub_velocity_m_s) > 0.0)
    throw Error(
        "evaluate_noise: ground-fixed observers of a moving hub receive an aperiodic signal; "
        "give an aperiodic source history spanning the time of interest");
  if (grid.mode != ObserverTimeGrid::Mode::explicit_times && grid.n_samples < 2)
    throw Error("evaluate_noise: at least 2 observer time samples are needed");
  const double c = medium.sound_speed_m_s;
  const double rho0 = medium.density_kg_m3;
  const Vec3 v_obs = observer_velocity(motion);
  if (norm(v_obs) >= c || norm(motion.hub_velocity_m_s) >= c)
    throw Error("evaluate_noise: hub and observers must move subsonically");

  NoiseResult result;
  result.periodic = grid.mode == ObserverTimeGrid::Mode::periodic;
  result.period_s = result.periodic ? es.period_s() : 0.0;
  const int n_obs = static_cast<int>(observers.positions_m.size());
  result.signals.resize(n_obs);
  const long n_thk = static_cast<long>(es.thickness_elements());
  const long n_cpt = static_cast<long>(es.compact_elements());
  const long n_ld = static_cast<long>(es.loading_elements());
  const int n_tiles = (n_obs + kObserverTile - 1) / kObserverTile;

  auto thickness_p = [c](const ThicknessSample& s, const Vec3& rv, double r) {
    return f1a_thickness_pa(emission_geometry(rv, r, s.v_m_s, s.a_m_s2, c), s.q_kg_s, s.q_dot_kg_s2,
                            c);
  };
  auto compact_p = [c, rho0](const CompactThicknessSample& s, const Vec3& rv, double) {
    return compact_thickness_pa(rv, s.v_m_s, s.a_m_s2, s.j_m_s3, s.volume_m3, rho0, c);
  };
  auto loading_p = [c](const LoadingSample& s, const Vec3& rv, double r) {
    return f1a_loading_pa(emission_geometry(rv, r, s.v_m_s, s.a_m_s2, c), s.v_m_s, s.force_n,
                          s.force_dot_n_s, c);
  };

  // Exceptions may not leave an OpenMP region: the first one is kept and rethrown after it.
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1)
  for (int tile = 0; tile < n_tiles; ++tile) {
    try {
      const int o_begin = tile * kObserverTile;
      const int o_end = std::min(n_obs, o_begin + kObserverTile);
      std::vector<ObserverWork> works(o_end - o_begin);
      for (int o = o_begin; o < o_end; ++o) {
        ObserverWork& w = works[o - o_begin];
        w.x0 = observers.positions_m[o];
        w.v_obs = v_obs;
        w.c = c;
        w.how = grid.interpolation;
        w.periodic = es.periodic && grid.mode == ObserverTimeGrid::Mode::periodic;
        prepare(w, result.signals[o], es, motion, grid);
      }
      for (long e = 0; e < n_thk; ++e)
        for (ObserverWork& w : works) {
          element_series(w, es, &es.thickness[e * n], thickness_p);
          accumulate(w, n, *w.thickness);
        }
      for (long e = 0; e < n_cpt; ++e)
        for (ObserverWork& w : works) {
          element_series(w, es, &es.compact_thickness[e * n], compact_p);
          accumulate(w, n, *w.thickness);
        }
      for (long e = 0; e < n_ld; ++e)
        for (ObserverWork& w : works) {
          element_series(w, es, &es.loading[e * n], loading_p);
          accumulate(w, n, *w.loading);
        }
    } catch (...) {
#pragma omp critical(rw_acoustics_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return result;
}

}  // namespace rw::acoustics
