#include "cpu/beam/bo105_blade.hpp"

#include "common/units.hpp"

namespace rw::beam {

BeamModel bo105_model(int n_elements) {
  SectionProperties s;
  s.mass = 0.948;   // kg/m
  s.I11 = 6.23e-4;  // kg m^2/m
  s.I22 = 8.89e-6;
  s.I33 = 6.10e-4;
  s.EA = 1.64e6;   // N
  s.GJ = 2.50e2;   // N m^2
  s.EI2 = 1.90e2;  // flap
  s.EI3 = 4.71e3;  // lag
  BeamModel m;
  m.name = "BO105 model blade (Table 2)";
  m.r = {0.44, 2.0};
  m.sections = {s, s};
  const double twist_rate = -4.0 * deg;  // per metre, outboard of 0.44 m
  m.twist = {0.0, twist_rate * (2.0 - 0.44)};
  m.n_elements = n_elements;
  m.precone = 2.5 * deg;
  m.pitch = 0.0;
  m.omega = rpm_to_rad_s(kBo105NominalRpm);
  return m;
}

}  // namespace rw::beam
