#pragma once
// The Caradonna-Tung model rotor (NASA TM-81232) as a Case: two blades, R = 1.143 m, chord
// 0.1905 m, NACA 0012, untwisted, 0.5 deg precone, at 1250 rpm. The report's blades start at the
// hub grip; the lifting surface is taken from r/R = 0.2 (a typical root cutout for this rotor in
// free-wake studies: the inner fifth carries under 2 % of the thrust).
#include <string>

#include "common/case_model.hpp"
#include "common/units.hpp"

namespace rw::panel::testing {

inline Case caradonna_tung(double collective_deg, int nc, int ns, double dpsi_deg,
                           double revolutions) {
  Case c;
  c.name = "caradonna_tung";
  c.rotor.blades = 2;
  c.rotor.radius = 1.143;
  c.rotor.root_cutout = 0.2 * 1.143;
  c.rotor.precone = 0.5 * deg;
  c.rotor.pitch_axis = 0.25;
  c.rotor.airfoils.push_back(
      AirfoilSpec{.name = "naca0012",
                  .table = std::string(RW_SOURCE_DIR) + "/cases/airfoils/NACA0012_paraglidyn.C81",
                  .camber_line = "0012"});
  c.rotor.stations.r = {0.0, 1.143};
  c.rotor.stations.chord = {0.1905, 0.1905};
  c.rotor.stations.twist = {0.0, 0.0};
  c.rotor.stations.sweep = {0.0, 0.0};
  c.rotor.stations.airfoil = {"naca0012", "naca0012"};
  c.operating.omega = rpm_to_rad_s(1250.0);
  c.operating.free_stream = 0.0;
  c.operating.density = 1.225;
  c.operating.speed_of_sound = 340.3;
  c.operating.pitch.collective = collective_deg * deg;
  c.discretisation.chordwise_panels = nc;
  c.discretisation.spanwise_panels = ns;
  c.discretisation.chordwise_spacing = Spacing::cosine;
  c.discretisation.spanwise_spacing = Spacing::root_and_tip;
  c.discretisation.azimuth_step = dpsi_deg * deg;
  c.schedule.revolutions = revolutions;
  return c;
}

}  // namespace rw::panel::testing
