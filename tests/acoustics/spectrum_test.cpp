// Spectra and levels: A-weighting against the IEC 61672-1 table, tone levels, band sums.
#include "cpu/acoustics/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"

namespace rw::acoustics {
namespace {

// IEC 61672-1:2013 Table 3, A-weighting (dB) at the exact base-10 frequencies
// 1000 x 10^(k/10) Hz behind the nominal ones (31.5 Hz is 10^1.5 Hz). The table values are
// rounded to 0.1 dB: tolerance 0.05 dB.
TEST(Spectrum, AWeightingMatchesIecTable) {
  const double table[][2] = {{-15, -39.4}, {-12, -26.2}, {-9, -16.1}, {-6, -8.6}, {-3, -3.2},
                             {0, 0.0},     {3, 1.2},     {6, 1.0},    {9, -1.1},  {12, -6.6}};
  for (const auto& row : table) {
    const double f = 1000.0 * std::pow(10.0, row[0] / 10.0);
    EXPECT_NEAR(a_weighting_db(f), row[1], 0.05) << f << " Hz";
  }
  EXPECT_NEAR(a_weighting_db(1000.0), 0.0, 0.005);  // normalisation at 1 kHz
}

// A tone of amplitude A at BPF harmonic n of a 4-bladed rotor: SPL 20 log10(A / sqrt2 / 20 uPa)
// exactly in the harmonic's bin (the FFT of one whole period has no leakage); bands sum the
// energy of their harmonics; OASPL of several tones is the energy sum (Parseval). Round-off only:
// 1e-9 dB.
TEST(Spectrum, ToneLevelsBandsAndOaspl) {
  const int n = 1024, blades = 4;
  const double rev = 0.05;  // s
  const double amps[] = {2.0, 0.5, 0.1};
  const int harmonics[] = {1, 7, 30};
  std::vector<double> p(n, 0.3);  // a mean pressure that no level may count
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 3; ++i)
      p[j] += amps[i] * std::cos(2.0 * pi * harmonics[i] * blades * j / n + 0.7 * i);
  const NoiseLevels lv = noise_levels(p, rev, blades);
  auto spl = [](double a) { return 20.0 * std::log10(a / std::sqrt(2.0) / kReferencePressurePa); };
  EXPECT_NEAR(lv.bpf_harmonic_spl_db[0], spl(2.0), 1e-9);
  EXPECT_NEAR(lv.bpf_harmonic_spl_db[6], spl(0.5), 1e-9);
  EXPECT_NEAR(lv.bpf_harmonic_spl_db[29], spl(0.1), 1e-9);
  EXPECT_NEAR(lv.lowspl_db, spl(2.0), 1e-9);
  EXPECT_NEAR(lv.lfsl_db, sum_levels_db({spl(2.0), spl(0.5)}), 1e-9);
  EXPECT_NEAR(lv.bvispl_db, sum_levels_db({spl(0.5), spl(0.1)}), 1e-9);
  EXPECT_NEAR(lv.oaspl_db, sum_levels_db({spl(2.0), spl(0.5), spl(0.1)}), 1e-9);
  // A-weighted OASPL: each tone weighted at its frequency n B / rev.
  double e = 0.0;
  for (int i = 0; i < 3; ++i)
    e += std::pow(10.0, (spl(amps[i]) + a_weighting_db(harmonics[i] * blades / rev)) / 10.0);
  EXPECT_NEAR(lv.oaspl_dba, 10.0 * std::log10(e), 1e-9);
}

}  // namespace
}  // namespace rw::acoustics
