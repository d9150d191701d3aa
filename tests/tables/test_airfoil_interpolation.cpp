// Interpolation of the HART II table against values computed by hand from its entries, the
// periodic wrap in alpha, Mach clamping, and a check that lookups never allocate.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "common/airfoil_table.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

// Counts every allocation of this test program, so a lookup loop can be shown to make none.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace rw {
namespace {

// Hand-computed values carry the table's 4-5 digits exactly; what remains is the rounding of the
// degree-to-radian conversion and of the interpolation weights, far below this.
constexpr double tol = 1e-12;

const AirfoilTable& hart2() {
  static const AirfoilTable t =
      AirfoilTable::read_c81(std::string(RW_SOURCE_DIR) + "/cases/airfoils/NACA23012_HART2.C81");
  return t;
}

TEST(AirfoilInterpolation, GridNodesAreReproduced) {
  // CL line 55: alpha 5 deg, Mach 0.4 -> .70000; CD line 161: 10 deg, Mach 0.8 -> .26080.
  EXPECT_NEAR(hart2().cl(to_rad(5.0), 0.4), 0.70000, tol);
  EXPECT_NEAR(hart2().cd(to_rad(10.0), 0.8), 0.26080, tol);
  // CM line 261: 10 deg, Mach 0.5 -> .01240.
  EXPECT_NEAR(hart2().cm(to_rad(10.0), 0.5), 0.01240, tol);
}

TEST(AirfoilInterpolation, BilinearInsideACell) {
  // CL entries (lines 55, 57): (5 deg, M 0.4) .70000, (5, 0.5) .74600, (6, 0.4) .81140,
  // (6, 0.5) .86840. At (5.25 deg, M 0.43): weights t = 0.25 in alpha, u = 0.3 in Mach:
  // 0.75*0.7*.70000 + 0.75*0.3*.74600 + 0.25*0.7*.81140 + 0.25*0.3*.86840
  // = .3675 + .16785 + .141995 + .06513 = .742475.
  EXPECT_NEAR(hart2().cl(to_rad(5.25), 0.43), 0.742475, tol);
  // Cell centre: the mean of the four, 3.1258 / 4 = .78145.
  EXPECT_NEAR(hart2().cl(to_rad(5.5), 0.45), 0.78145, tol);
  // CD entries (lines 151, 153) at Mach 0.6 and 0.7: (5) .01810 .06760, (6) .02920 .09580.
  // At (5.5 deg, M 0.65): (.01810 + .06760 + .02920 + .09580) / 4 = .052675.
  EXPECT_NEAR(hart2().cd(to_rad(5.5), 0.65), 0.052675, tol);
}

TEST(AirfoilInterpolation, AlphaIsPeriodic) {
  // CL lines 9, 11: -180 deg .04000, -174 deg .65000 at every Mach. -177 deg is half-way:
  // .345; so are 183 deg and -537 deg, one period either side.
  for (double mach : {0.0, 0.35, 1.0}) {
    EXPECT_NEAR(hart2().cl(to_rad(-177.0), mach), 0.345, tol);
    EXPECT_NEAR(hart2().cl(to_rad(183.0), mach), 0.345, tol);
    EXPECT_NEAR(hart2().cl(to_rad(-537.0), mach), 0.345, tol);
  }
  // Either side of the +-180 deg seam: CL line 99 (170 deg) -.8200, line 101 (180 deg) .04000:
  // 179 deg -> -.82 + 0.9 * .86 = -.046; 181 deg = -179 deg -> .04 + .61 / 6.
  EXPECT_NEAR(hart2().cl(to_rad(179.0), 0.3), -0.046, tol);
  EXPECT_NEAR(hart2().cl(to_rad(181.0), 0.3), 0.04 + 0.61 / 6.0, tol);
  // Exactly +-180 deg and 540 deg: the tabulated .04000 (CL) and .01500 (CD, lines 105, 203).
  EXPECT_NEAR(hart2().cl(pi, 0.5), 0.04, tol);
  EXPECT_NEAR(hart2().cl(-pi, 0.5), 0.04, tol);
  EXPECT_NEAR(hart2().cd(3.0 * pi, 0.5), 0.015, tol);
}

TEST(AirfoilInterpolation, MachIsClampedAtTheTableEnds) {
  // CL line 65 (10 deg): Mach 0 -> 1.1476, Mach 1.0 (continuation line 66) -> .95990.
  EXPECT_NEAR(hart2().cl(to_rad(10.0), -0.2), 1.1476, tol);
  EXPECT_NEAR(hart2().cl(to_rad(10.0), 1.0), 0.95990, tol);
  EXPECT_NEAR(hart2().cl(to_rad(10.0), 1.7), 0.95990, tol);
}

TEST(AirfoilInterpolation, CombinedLookupMatchesSingleOnes) {
  std::mt19937 gen(12);
  std::uniform_real_distribution<double> alpha(-4.0 * pi, 4.0 * pi), mach(-0.1, 1.2);
  for (int k = 0; k < 200; ++k) {
    const double a = alpha(gen), m = mach(gen);
    const SectionCoefficients c = hart2().coefficients(a, m);
    EXPECT_EQ(c.cl, hart2().cl(a, m));
    EXPECT_EQ(c.cd, hart2().cd(a, m));
    EXPECT_EQ(c.cm, hart2().cm(a, m));
  }
}

TEST(AirfoilInterpolation, NanInNanOut) {
  EXPECT_TRUE(std::isnan(hart2().cl(std::nan(""), 0.3)));
  EXPECT_TRUE(std::isnan(hart2().cd(0.1, std::nan(""))));
  EXPECT_TRUE(std::isnan(hart2().cm(INFINITY, 0.3)));
}

TEST(AirfoilInterpolation, TableShortOfAFullCircleWrapsAcrossTheGap) {
  // -10 .. 10 deg, CL -1 .. 1: beyond 10 deg the value runs linearly to CL(-10 deg) = -1 at
  // 350 deg. 20 deg: 1 - 2 * 10/340; 180 deg: half-way, 0; -20 deg = 340 deg: -1 + 2 * 10/340.
  const CoefficientGrid g({to_rad(-10.0), to_rad(10.0)}, {0.3}, {-1.0, 1.0});
  EXPECT_NEAR(g(to_rad(20.0), 0.3), 1.0 - 20.0 / 340.0, tol);
  EXPECT_NEAR(g(to_rad(180.0), 0.9), 0.0, tol);
  EXPECT_NEAR(g(to_rad(-20.0), 0.0), -1.0 + 20.0 / 340.0, tol);
  EXPECT_NEAR(g(to_rad(5.0), 0.3), 0.5, tol);
}

TEST(AirfoilInterpolation, GridRejectsInconsistentShapes) {
  EXPECT_THROW(CoefficientGrid({0.0}, {0.0}, {1.0}), Error);
  EXPECT_THROW(CoefficientGrid({0.0, 1.0}, {0.0}, {1.0}), Error);
  EXPECT_THROW(CoefficientGrid({1.0, 0.0}, {0.0}, {1.0, 2.0}), Error);
  EXPECT_THROW(CoefficientGrid({0.0, 1.0}, {0.5, 0.5}, {1.0, 2.0, 3.0, 4.0}), Error);
  EXPECT_THROW(CoefficientGrid({-pi, pi + 0.1}, {0.0}, {1.0, 2.0}), Error);
}

TEST(AirfoilInterpolation, LookupsDoNotAllocate) {
  const AirfoilTable& t = hart2();
  {
    // The counter does see allocations.
    const long start = g_allocations.load();
    auto* p = new std::vector<double>(8);
    EXPECT_GE(g_allocations.load() - start, 2);
    delete p;
  }
  double sum = 0.0;
  const long before = g_allocations.load();
  for (int k = 0; k < 100000; ++k) {
    const SectionCoefficients c = t.coefficients(0.001 * k - 50.0, 1e-5 * k);
    sum += c.cl + c.cd + c.cm;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rw
