// Fan plot of a blade: rotating natural frequencies from 0 to 110 % of the nominal rotor speed,
// each about the steady state at that speed, written as CSV for scripts/plot_fan.py.
//   rw_beam_fan --out bo105_fan.csv [--elements 20] [--modes 8] [--max-fraction 1.1]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/beam/bo105_blade.hpp"

namespace {
const char* kind(const rw::beam::BeamMode& m) {
  if (m.flap_share >= m.lag_share && m.flap_share >= m.torsion_share &&
      m.flap_share >= m.axial_share)
    return "flap";
  if (m.lag_share >= m.torsion_share && m.lag_share >= m.axial_share) return "lag";
  return m.torsion_share >= m.axial_share ? "torsion" : "axial";
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fan plot of the BO105 model blade (rotating frequencies versus rotor speed)"};
  std::string out = "bo105_fan.csv";
  int elements = 20, modes = 8, points = 23;
  double max_fraction = 1.1;
  app.add_option("--out", out, "CSV file to write");
  app.add_option("--elements", elements, "beam elements")->check(CLI::PositiveNumber);
  app.add_option("--modes", modes, "modes per speed")->check(CLI::PositiveNumber);
  app.add_option("--points", points, "rotor speeds from 0 to max-fraction")
      ->check(CLI::Range(2, 1000));
  app.add_option("--max-fraction", max_fraction, "highest speed / nominal")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    rw::beam::BladeStructure blade(rw::beam::bo105_model(elements));
    const double nominal = rw::rpm_to_rad_s(rw::beam::kBo105NominalRpm);
    std::ofstream csv(out);
    if (!csv) throw rw::Error("cannot write " + out);
    csv << "rpm_fraction,omega_rad_s,mode,kind,frequency_hz,per_rev_nominal,flap_share,lag_share,"
           "torsion_share\n";
    for (int p = 0; p < points; ++p) {
      const double frac = max_fraction * p / (points - 1);
      blade.set_rotation_speed(frac * nominal);
      blade.steady(1);  // continuation from the previous speed
      const auto ms = blade.modes(modes);
      for (std::size_t k = 0; k < ms.size(); ++k) {
        const auto& m = ms[k];
        csv << frac << ',' << frac * nominal << ',' << k + 1 << ',' << kind(m) << ','
            << m.frequency / (2 * rw::pi) << ',' << m.frequency / nominal << ',' << m.flap_share
            << ',' << m.lag_share << ',' << m.torsion_share << '\n';
        if (std::abs(frac - 1.0) < 1e-9)
          std::printf("100%% rpm: mode %zu %-7s %8.3f Hz %6.3f /rev\n", k + 1, kind(m),
                      m.frequency / (2 * rw::pi), m.frequency / nominal);
      }
    }
    std::cout << "wrote " << out << "\n";
  } catch (const rw::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
