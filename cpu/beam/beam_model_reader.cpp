#include "cpu/beam/beam_model_reader.hpp"

#include <string>

namespace rw::beam {

BeamModel read_beam_model(input::MapReader& s) {
  using input::Bound;
  namespace u = input::unit;
  BeamModel m;
  m.name = s.where();
  m.r = s.numbers("stations", u::m, input::non_negative());
  const std::size_t n = m.r.size();
  for (std::size_t k = 1; k < n; ++k)
    if (!(m.r[k] > m.r[k - 1]))
      s.fail("stations", "strictly increasing radii",
             input::format_number(m.r[k]) + " after " + input::format_number(m.r[k - 1]));
  if (n < 2) s.fail("stations", "at least 2 stations", std::to_string(n));
  m.n_elements = s.integer("elements", 1, 10000, 20);
  m.precone = s.number("precone", u::deg, input::in_open_range(-90, 90), 0.0);
  m.pitch = s.number("pitch", u::deg, input::in_range(-180, 180), 0.0);
  m.omega = s.number("rotor_speed", u::rpm, input::non_negative());

  // Per-station lists, each the length of `stations`.
  auto list = [&](const char* key, input::Unit unit, Bound b, std::optional<double> fallback) {
    std::optional<std::vector<double>> fb;
    if (fallback) fb = std::vector<double>(n, *fallback);
    std::vector<double> v = s.numbers(key, unit, b, fb);
    if (v.size() != n)
      s.fail(key, "one value per station (" + std::to_string(n) + ")", std::to_string(v.size()));
    return v;
  };
  const auto twist = list("twist", u::deg, input::any(), 0.0);
  const auto mass = list("mass", u::kg_m, input::non_negative(), std::nullopt);
  const auto i11 = list("I11", u::kg_m2_m, input::non_negative(), std::nullopt);
  const auto i22 = list("I22", u::kg_m2_m, input::non_negative(), std::nullopt);
  const auto i33 = list("I33", u::kg_m2_m, input::non_negative(), std::nullopt);
  const auto ea = list("EA", u::N, input::positive(), std::nullopt);
  const auto ga2 = list("GA_chord", u::N, input::positive(), 1e12);
  const auto ga3 = list("GA_flap", u::N, input::positive(), 1e12);
  const auto gj = list("GJ", u::N_m2, input::positive(), std::nullopt);
  const auto ei2 = list("EI_flap", u::N_m2, input::positive(), std::nullopt);
  const auto ei3 = list("EI_lag", u::N_m2, input::positive(), std::nullopt);
  const auto cgy = list("cg_chordwise", u::m, input::any(), 0.0);
  const auto cgz = list("cg_flapwise", u::m, input::any(), 0.0);
  const auto tay = list("tension_chordwise", u::m, input::any(), 0.0);
  const auto taz = list("tension_flapwise", u::m, input::any(), 0.0);
  s.finish();

  m.twist = twist;
  for (std::size_t k = 0; k < n; ++k) {
    SectionProperties p;
    p.mass = mass[k];
    p.I11 = i11[k];
    p.I22 = i22[k];
    p.I33 = i33[k];
    p.EA = ea[k];
    p.GA2 = ga2[k];
    p.GA3 = ga3[k];
    p.GJ = gj[k];
    p.EI2 = ei2[k];
    p.EI3 = ei3[k];
    p.cg_y = cgy[k];
    p.cg_z = cgz[k];
    p.tension_y = tay[k];
    p.tension_z = taz[k];
    m.sections.push_back(p);
  }
  validate(m);
  return m;
}

}  // namespace rw::beam
