#pragma once
// Glauert's uniform induced velocity of a rotor disc (Johnson, Rotorcraft Aeromechanics, sec.
// 4.1): T = 2 rho A v_i |V - v_i n|, with V the free stream met by the rotor (hub frame) and n the
// unit thrust direction. It reduces to momentum theory's sqrt(T / (2 rho A)) in hover and to
// T / (2 rho A V) at speed. It is what moves the prescribed early wake down through the disc.
#include "common/particle_fields.hpp"
#include "common/vec3.hpp"

namespace rw::panel {

// Induced velocity vector, -v_i n; zero for thrust <= 0 (a windmilling disc has no such
// solution of the momentum balance).
Vec3 glauert_inflow(double thrust_n, double density_kg_m3, double disc_area_m2,
                    const Vec3& free_stream_m_s, const Vec3& thrust_direction);

// Drees' linear inflow over the disc (Johnson, Rotorcraft Aeromechanics, sec. 4.1.4; Leishman,
// Principles of Helicopter Aerodynamics, sec. 10.3): v_i = v0 (1 + kx (r/R) cos psi + ky (r/R)
// sin psi), psi from the downstream direction in the direction of rotation, v0 Glauert's,
// kx = 4/3 (1 - cos chi - 1.8 mu^2) / sin chi, ky = -2 mu, with the wake skew angle
// chi = atan(mu / lambda) of the advance ratio mu and the inflow ratio lambda through the disc
// (free stream and v0). The fit is for chi up to 90 deg (edgewise flow); a wake blown up through
// the disc (lambda < 0, slow descent) takes the 90-deg value. In hover chi = 0 and kx = 0.
struct LinearInflow {
  double v0_m_s = 0.0;  // along -n
  double kx = 0.0, ky = 0.0;
};
LinearInflow drees_inflow(double thrust_n, double density_kg_m3, double disc_area_m2,
                          const Vec3& free_stream_m_s, const Vec3& thrust_direction,
                          double tip_speed_m_s);

// That inflow as a velocity field in the hub frame (rotor_kinematics.hpp: z along the shaft, x
// downstream, y = sense r sin psi): w = -v0 (1 + kx x / R + ky sense y / R). x and y are clamped
// to [-R, R], so past a square of side 2R round the hub the wake keeps the square's edge value;
// between the disc's edge and the square's corners the fit is extrapolated (at mu = 0.15 up to
// 2.45 v0 at the back of the retreating side, against 2.2 v0 on the disc).
particles::LinearFlow hub_frame_inflow(const LinearInflow& inflow, double radius_m, int sense);

}  // namespace rw::panel
