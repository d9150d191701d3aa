#pragma once
// Fixed wings expressed as one-blade "rotors" that do not turn (omega = 0): blade 0 at azimuth
// 90 deg lies along +y with its leading edge facing -x, so the tunnel stream along +x meets it
// head on; the collective pitch is the angle of attack.
#include <cmath>
#include <functional>

#include "common/case_model.hpp"
#include "common/units.hpp"
#include "cpu/panel/spacing.hpp"

namespace rw::panel::testing {

inline Case wing_case(double span, std::function<double(double)> chord_at, int nc, int ns,
                      double alpha, double speed, Spacing spanwise = Spacing::root_and_tip) {
  Case c;
  c.name = "wing";
  c.rotor.blades = 1;
  c.rotor.radius = span;
  c.rotor.root_cutout = 0.0;
  c.rotor.pitch_axis = 0.25;
  c.rotor.airfoils.push_back(AirfoilSpec{.name = "flat", .table = {}, .camber_line = "0012"});
  // Stations at the mesh nodes, so the planform is exact there.
  const std::vector<double> s = node_distribution(spanwise, ns);
  for (double sk : s) {
    c.rotor.stations.r.push_back(sk * span);
    c.rotor.stations.chord.push_back(chord_at(sk * span));
    c.rotor.stations.twist.push_back(0.0);
    c.rotor.stations.sweep.push_back(0.0);
    c.rotor.stations.airfoil.push_back("flat");
  }
  c.operating.omega = 0.0;
  c.operating.free_stream = speed;
  c.operating.density = 1.225;
  c.operating.pitch.collective = alpha;
  c.discretisation.chordwise_panels = nc;
  c.discretisation.spanwise_panels = ns;
  c.discretisation.chordwise_spacing = Spacing::cosine;
  c.discretisation.spanwise_spacing = spanwise;
  return c;
}

inline Case rectangular_wing(double aspect_ratio, int nc, int ns, double alpha,
                             double speed = 10.0) {
  const double chord = 1.0;
  return wing_case(
      aspect_ratio * chord, [=](double) { return chord; }, nc, ns, alpha, speed);
}

// Elliptic planform with root chord c0 (area pi b c0 / 4, aspect ratio 4 b / (pi c0)).
inline Case elliptic_wing(double aspect_ratio, int nc, int ns, double alpha, double speed = 10.0) {
  const double c0 = 1.0;
  const double span = aspect_ratio * pi * c0 / 4.0;
  return wing_case(
      span,
      [=](double r) {
        const double e = 2.0 * r / span - 1.0;
        return c0 * std::sqrt(std::max(0.0, 1.0 - e * e));
      },
      nc, ns, alpha, speed);
}

}  // namespace rw::panel::testing
