#pragma once
// Residual of one element of the mixed variational intrinsic formulation (Hodges, Int. J. Solids
// Struct. 26(11), 1990; in the rotating frame as Shang 1995; discrete form of the GEBT/GXBeam
// family: Yu & Blair, Comput. Phys. Commun. 183, 2012). Written once as a template: on
// doubles it is the residual, on Dual<24> it also yields the exact element Jacobian.
//
// Element i joins nodes a = i and b = i + 1. Local unknowns (the global order, contiguous):
//   0..2 u_a, 3..5 theta_a | 6..8 F, 9..11 M, 12..14 V, 15..17 Omega | 18..20 u_b, 21..23 theta_b
// u, theta: node displacement in a and Wiener-Milenkovic parameters (section rotation in a);
// F, M: internal force and moment in B; V, Omega: inertial velocity and angular velocity of the
// section in B. Momenta [P; H] = mass [V; Omega] (kept as functions of V, Omega so sections with no
// rotary inertia stay regular). Local equations:
//   0..5   node-a share of force and moment equilibrium (a components)
//   6..8   (u_b - u_a) / L = R C (e1 + gamma) - C e1      from u' = R C (e1 + gamma) - C e1
//   9..11  Qm(theta) (theta_b - theta_a) / L = C kappa    from R^T R' = (C kappa)~
//   12..14 V = (R C)^T (u_dot + w x (x0 + u))
//   15..17 Omega = (R C)^T w + C^T Qm(theta) theta_dot
//   18..23 node-b share of equilibrium
// with theta, u at the midpoint as the mean of the nodal values, C = C_ab of the element, w the
// angular velocity of frame a. Equilibrium of the half element next to a node (a components):
//   +-(R C F) + L/2 (f - f_in) = 0,  +-(R C M) + L/2 (R C (e1 + gamma)) x (R C F) + L/2 (m - m_in)
// f_in = p_dot + w x p, m_in = h_dot + w x h + v x p, p = R C P, h = R C H, v = R C V
// (momentum balance about the moving reference point in the rotating frame).
// Time derivatives enter as rate = a0 * value + history (BDF2, backward Euler, or a0 = 0 and
// history = 0 for steady states), for the nodal u, theta and the element p, h.
#include <array>
#include <type_traits>

#include "cpu/beam/beam_loads.hpp"
#include "cpu/beam/dual_number.hpp"
#include "cpu/beam/section_properties.hpp"
#include "cpu/beam/wiener_milenkovic.hpp"

namespace rw::beam {

inline constexpr int kLocal = 24;

struct ElementInputs {
  double length = 0.0;
  M3<double> frame{};
  V3<double> x0_mid{};
  const Mat6* compliance = nullptr;
  const Mat6* mass = nullptr;
  double mass_per_length = 0.0;
  V3<double> cg{};         // centre of gravity in B [m]
  V3<double> omega{};      // angular velocity of frame a [rad/s], a components
  V3<double> gravity{};    // [m/s^2], a components
  DistributedLoad load{};  // already scaled
  double a0 = 0.0;         // rate coefficient
  std::array<double, 6> hist_a{}, hist_b{}, hist_momenta{};
  bool b_other_chart = false;  // express theta_b on theta_a's chart before averaging
};

template <class S>
V3<S> v3(const S* p) {
  return {p[0], p[1], p[2]};
}

// Momenta p, h (a components) of the element for the state x (double evaluation).
template <class S>
void element_momenta(const ElementInputs& in, const S* x, V3<S>& p, V3<S>& h);

// The rotation-dependent part of the element (R, Qm and what they act on) depends on the six
// rotation parameters only, so on duals it is carried with 6 directions and widened afterwards:
// the same exact derivatives at a fraction of the cost.
template <class S>
struct RotationScalar {
  using type = S;  // plain numbers stay plain
  static type input(const S* x, int, int k) { return x[k]; }
  static S widen(const type& v) { return v; }
};
template <>
struct RotationScalar<Dual<kLocal>> {
  using type = Dual<6>;
  // Local index k (3..5 theta_a, 21..23 theta_b) as the rotation direction slot.
  static type input(const Dual<kLocal>* x, int slot, int k) { return type::variable(x[k].v, slot); }
  static Dual<kLocal> widen(const type& v) {
    Dual<kLocal> w(v.v);
    for (int k = 0; k < 3; ++k) {
      w.d[3 + k] = v.d[k];
      w.d[21 + k] = v.d[3 + k];
    }
    return w;
  }
};

template <class S>
void element_residual(const ElementInputs& in, const S* x, S* r) {
  using RT = RotationScalar<S>;
  using Q = typename RT::type;
  const V3<S> ua = v3(x), ub = v3(x + 18);
  const V3<S> force = v3(x + 6), moment = v3(x + 9), vel = v3(x + 12), angvel = v3(x + 15);
  V3<Q> tha{RT::input(x, 0, 3), RT::input(x, 1, 4), RT::input(x, 2, 5)};
  V3<Q> thb{RT::input(x, 3, 21), RT::input(x, 4, 22), RT::input(x, 5, 23)};
  const double a0 = in.a0;
  auto rate = [a0](const auto& q, const double* h) {
    using T = typename std::decay_t<decltype(q)>::value_type;
    return V3<T>{a0 * q[0] + h[0], a0 * q[1] + h[1], a0 * q[2] + h[2]};
  };
  const V3<S> ua_dot = rate(ua, in.hist_a.data()), ub_dot = rate(ub, in.hist_b.data());
  const V3<Q> tha_dot = rate(tha, in.hist_a.data() + 3);
  V3<Q> thb_dot = rate(thb, in.hist_b.data() + 3);
  if (in.b_other_chart) {
    // c* = -16 c / (c.c); its rate: -16 / (c.c) (c_dot - 2 c (c . c_dot) / (c.c)).
    const Q cc = dot(thb, thb);
    const Q f = -16.0 / cc;
    const Q g = 2.0 * dot(thb, thb_dot) / cc;
    thb_dot = scale(sub(thb_dot, scale(thb, g)), f);
    thb = scale(thb, f);
  }
  const V3<Q> c = scale(add(tha, thb), 0.5);
  const V3<Q> c_dot = scale(add(tha_dot, thb_dot), 0.5);
  const M3<Q> tq = mul(wm::rotation_matrix(c), in.frame);  // B -> a
  const M3<Q> qmq = wm::tangent_material(c);
  const V3<Q> qdth_q = mul<Q>(qmq, scale(sub(thb, tha), 1.0 / in.length));
  const V3<Q> rel_q = mul_t<Q>(in.frame, mul<Q>(qmq, c_dot));
  M3<S> t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = RT::widen(tq[i][j]);
  V3<S> qdth, rel;
  for (int k = 0; k < 3; ++k) {
    qdth[k] = RT::widen(qdth_q[k]);
    rel[k] = RT::widen(rel_q[k]);
  }

  // Strains from resultants (mixed formulation: the compliance is used, so rigid limits are fine).
  S strain[6];
  const S fm[6] = {force[0], force[1], force[2], moment[0], moment[1], moment[2]};
  const Mat6& cm = *in.compliance;
  for (int i = 0; i < 6; ++i) {
    strain[i] = fm[0] * cm(i, 0);
    for (int j = 1; j < 6; ++j) strain[i] += fm[j] * cm(i, j);
  }
  const V3<S> e1g{1.0 + strain[0], strain[1], strain[2]};
  const V3<S> kappa{strain[3], strain[4], strain[5]};
  const V3<S> tf = mul<S>(t, force), tm = mul<S>(t, moment), tangent = mul<S>(t, e1g);

  const double len = in.length, half = 0.5 * len;
  // Compatibility (rows 6..11).
  const V3<double> ce1{in.frame[0][0], in.frame[1][0], in.frame[2][0]};
  for (int k = 0; k < 3; ++k) r[6 + k] = (ub[k] - ua[k]) / len - (tangent[k] - ce1[k]);
  const V3<S> ckappa = mul<S>(in.frame, kappa);
  for (int k = 0; k < 3; ++k) r[9 + k] = qdth[k] - ckappa[k];

  // Velocity relations (rows 12..17).
  const V3<S> u_mid = scale(add(ua, ub), 0.5), u_dot = scale(add(ua_dot, ub_dot), 0.5);
  const V3<S> pos = add(lift<S>(in.x0_mid), u_mid);
  const V3<S> w = lift<S>(in.omega);
  const V3<S> v_a = add(u_dot, cross(w, pos));
  const V3<S> v_b = mul_t<S>(t, v_a), w_b = mul_t<S>(t, in.omega);
  for (int k = 0; k < 3; ++k) {
    r[12 + k] = vel[k] - v_b[k];
    r[15 + k] = angvel[k] - w_b[k] - rel[k];
  }

  // Momenta and inertial loads.
  const Mat6& mm = *in.mass;
  const S va[6] = {vel[0], vel[1], vel[2], angvel[0], angvel[1], angvel[2]};
  V3<S> pb, hb;
  for (int i = 0; i < 3; ++i) {
    pb[i] = va[0] * mm(i, 0);
    hb[i] = va[0] * mm(3 + i, 0);
    for (int j = 1; j < 6; ++j) {
      pb[i] += va[j] * mm(i, j);
      hb[i] += va[j] * mm(3 + i, j);
    }
  }
  const V3<S> p = mul<S>(t, pb), h = mul<S>(t, hb), vv = mul<S>(t, vel);
  const V3<S> p_dot = rate(p, in.hist_momenta.data()), h_dot = rate(h, in.hist_momenta.data() + 3);
  const V3<S> f_in = add(p_dot, cross(w, p));
  const V3<S> m_in = add(add(h_dot, cross(w, h)), cross(vv, p));

  // Applied loads: dead + follower at the offset, gravity at the centre of gravity.
  const DistributedLoad& ld = in.load;
  const V3<S> f_applied = add(lift<S>(ld.force_dead), mul<S>(t, ld.force_follower));
  const V3<S> weight = lift<S>(scale(in.gravity, in.mass_per_length));
  V3<S> m_ext = add(lift<S>(ld.moment_dead), mul<S>(t, ld.moment_follower));
  m_ext = add(m_ext, cross(mul<S>(t, ld.offset), f_applied));
  m_ext = add(m_ext, cross(mul<S>(t, in.cg), weight));
  const V3<S> f_ext = add(f_applied, weight);

  const V3<S> arm = cross(tangent, tf);
  for (int k = 0; k < 3; ++k) {
    const S fl = half * (f_ext[k] - f_in[k]);
    const S ml = half * (m_ext[k] - m_in[k] + arm[k]);
    r[k] = tf[k] + fl;
    r[3 + k] = tm[k] + ml;
    r[18 + k] = fl - tf[k];
    r[21 + k] = ml - tm[k];
  }
}

template <class S>
void element_momenta(const ElementInputs& in, const S* x, V3<S>& p, V3<S>& h) {
  V3<S> tha = v3(x + 3), thb = v3(x + 21);
  if (in.b_other_chart) thb = wm::other_chart(thb);
  const V3<S> c = scale(add(tha, thb), 0.5);
  const M3<S> t = mul(wm::rotation_matrix(c), in.frame);
  const Mat6& mm = *in.mass;
  V3<S> pb, hb;
  for (int i = 0; i < 3; ++i) {
    pb[i] = 0.0;
    hb[i] = 0.0;
    for (int j = 0; j < 6; ++j) {
      pb[i] += x[12 + j] * mm(i, j);
      hb[i] += x[12 + j] * mm(3 + i, j);
    }
  }
  p = mul<S>(t, pb);
  h = mul<S>(t, hb);
}

}  // namespace rw::beam
