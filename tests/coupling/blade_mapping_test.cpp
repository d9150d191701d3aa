// Frames between the beam and the panel mesh, and the load path panel -> beam.
#include "cpu/coupling/blade_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/units.hpp"
#include "cpu/panel/rotor_kinematics.hpp"

namespace rw::coupling {
namespace {

Case small_case(bool clockwise) {
  Case c;
  c.rotor.blades = 2;
  c.rotor.radius = 2.0;
  c.rotor.root_cutout = 0.44;
  c.rotor.hinge_offset = 0.44;
  c.rotor.clockwise = clockwise;
  c.rotor.precone = to_rad(2.5);
  c.rotor.stations.r = {0.44, 2.0};
  c.rotor.stations.chord = {0.121, 0.121};
  c.rotor.stations.twist = {to_rad(4.24), to_rad(-2.0)};
  SectionStructure s;
  s.r = {0.44, 2.0};
  s.mass_per_length = {0.948, 0.948};
  s.i11 = {6.23e-4, 6.23e-4};
  s.i22 = {8.89e-6, 8.89e-6};
  s.i33 = {6.1e-4, 6.1e-4};
  s.ea = {1.64e6, 1.64e6};
  s.gj = {250, 250};
  s.ei_flap = {190, 190};
  s.ei_lag = {4710, 4710};
  c.rotor.structure = s;
  c.operating.omega = 109.12;
  c.discretisation.chordwise_panels = 4;
  c.discretisation.spanwise_panels = 6;
  c.discretisation.azimuth_step = to_rad(20.0);
  c.discretisation.beam_elements = 5;
  return c;
}

// A rigid rotation of the whole beam (the bearing pitch of a non-rotating, unloaded beam) handed
// to the panel as a deflection must place every panel node where the panel's own pitch puts it.
void check_rigid_rotation(bool clockwise) {
  const Case c = small_case(clockwise);
  const BladeFrames f{clockwise ? -1 : 1, c.rotor.precone};
  beam::BeamModel m = beam_model(c);
  m.omega = 0.0;
  beam::BladeStructure beam(m);
  const double theta = to_rad(7.0);
  beam.set_pitch(f.beam_angle(theta));
  beam.steady();
  const panel::BladeGeometry g(c.rotor, c.discretisation);
  std::vector<panel::StationDeflection> d;
  for (double r : g.node_radius()) d.push_back(station_deflection(beam, f, r, 0.0, 0.0));
  std::vector<Vec3> x_def, v_def, x_ref, v_ref;
  g.build(0.0, 0.0, d, x_def, v_def);
  g.build(theta, 0.0, {}, x_ref, v_ref);
  double worst = 0.0;
  for (std::size_t k = 0; k < x_ref.size(); ++k) worst = std::max(worst, norm(x_def[k] - x_ref[k]));
  EXPECT_LT(worst, 1e-9) << (clockwise ? "clockwise" : "counter-clockwise");
  // The pitch itself is taken out of the deflection when the panel pitches too.
  for (double r : g.node_radius())
    EXPECT_LT(norm(station_deflection(beam, f, r, theta, 0.0).rotation), 1e-10);
}

TEST(BladeMapping, RigidBeamRotationGivesThePanelPitchedMesh) {
  check_rigid_rotation(false);
  check_rigid_rotation(true);
}

// Upward lift (panel +z) bends the tip up and a nose-up moment twists it nose up, for both
// senses of rotation: signs survive the frame changes.
TEST(BladeMapping, UpwardLoadFlapsTheTipUpInBothSenses) {
  for (bool cw : {false, true}) {
    const Case c = small_case(cw);
    const BladeFrames f{cw ? -1 : 1, c.rotor.precone};
    beam::BeamModel m = beam_model(c);
    m.omega = 0.0;
    beam::BladeStructure beam(m);
    const panel::RotorKinematics kin(c, 0.0);
    const panel::BladeGeometry g(c.rotor, c.discretisation);
    std::vector<panel::SectionLoad> sec(g.spanwise_panels());
    const double psi = to_rad(30.0);
    for (int j = 0; j < g.spanwise_panels(); ++j) {
      sec[j].r = g.strip_radius(j);
      sec[j].width = g.node_radius()[j + 1] - g.node_radius()[j];
      sec[j].position = kin.to_hub(Vec3{sec[j].r, 0.0, 0.0}, psi);
      sec[j].force = Vec3{0.0, 0.0, 20.0};  // N/m, up
      // Nose up about the span: about +x_B for counter-clockwise, -x_B for clockwise.
      sec[j].moment = kin.to_hub(Vec3{0.5 * f.sense, 0.0, 0.0}, psi);
    }
    const SpanLoads strips = strip_loads(sec, g.node_radius(), kin, psi, beam, f);
    beam.set_element_loads(element_loads(strips, beam, f, 1.0));
    beam.steady();
    const TipDeflection t = tip_deflection(station_deflection(beam, f, 2.0, 0.0, 0.0), f);
    EXPECT_GT(t.flap_m, 1e-3) << cw;
    EXPECT_GT(t.torsion_rad, 1e-4) << cw;
  }
}

// Strip loads of random size -> beam elements: total force (rotor thrust of the blade included)
// and moment about the hub agree to rounding.
TEST(BladeMapping, TransferToTheBeamPreservesThrustAndMoment) {
  const Case c = small_case(false);
  const BladeFrames f{1, c.rotor.precone};
  beam::BladeStructure beam(beam_model(c));
  const panel::RotorKinematics kin(c, 0.0);
  const panel::BladeGeometry g(c.rotor, c.discretisation);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<panel::SectionLoad> sec(g.spanwise_panels());
  const double psi = to_rad(75.0);
  Vec3 f_hub{}, m_hub{};
  for (int j = 0; j < g.spanwise_panels(); ++j) {
    sec[j].r = g.strip_radius(j);
    sec[j].width = g.node_radius()[j + 1] - g.node_radius()[j];
    const Vec3 axis{std::cos(c.rotor.precone), 0.0, std::sin(c.rotor.precone)};
    sec[j].position = kin.to_hub(axis * sec[j].r + Vec3{0.0, 0.01 * u(rng), 0.0}, psi);
    sec[j].force = Vec3{5.0 * u(rng), 5.0 * u(rng), 100.0 + 50.0 * u(rng)};
    sec[j].moment = Vec3{u(rng), u(rng), u(rng)};
    f_hub += sec[j].force * sec[j].width;
    m_hub += (cross(sec[j].position, sec[j].force) + sec[j].moment) * sec[j].width;
  }
  const SpanLoads strips = strip_loads(sec, g.node_radius(), kin, psi, beam, f);
  const auto el = element_loads(strips, beam, f, 1.0);
  const auto& mesh = beam.system().mesh();
  Vec3 f_beam{}, m_beam{};
  for (int i = 0; i < mesh.n_elements(); ++i) {
    const double len = mesh.elements[i].length;
    const auto& x = mesh.elements[i].midpoint;
    const Vec3 fe{el[i].force_dead[0], el[i].force_dead[1], el[i].force_dead[2]};
    const Vec3 me{el[i].moment_dead[0], el[i].moment_dead[1], el[i].moment_dead[2]};
    // Back to the hub frame: a = B here (counter-clockwise), then the azimuth.
    const Vec3 fh = kin.to_hub(fe, psi), mh = kin.to_hub(me, psi);
    const Vec3 xh = kin.to_hub(Vec3{x[0], x[1], x[2]}, psi);
    f_beam += fh * len;
    m_beam += (cross(xh, fh) + mh) * len;
  }
  EXPECT_NEAR(f_beam.z, f_hub.z, 1e-10 * std::abs(f_hub.z));  // the blade's thrust
  EXPECT_LT(norm(f_beam - f_hub), 1e-10 * norm(f_hub));
  EXPECT_LT(norm(m_beam - m_hub), 1e-10 * norm(m_hub));
}

}  // namespace
}  // namespace rw::coupling
