// Reading the shipped C81 tables: axes and entries checked against the files by hand (line numbers
// below are those of the files in cases/airfoils/), plus layouts the reader must accept.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "common/airfoil_table.hpp"
#include "common/c81_reader.hpp"
#include "common/units.hpp"

namespace rw {
namespace {

const std::string airfoils = std::string(RW_SOURCE_DIR) + "/cases/airfoils/";

// Table entries are decimal numbers read into doubles: exact up to the last bit of the parse.
constexpr double exact = 1e-14;

double deg_of(double rad) { return rad / pi * 180.0; }

TEST(C81Reader, Hart2HeaderAndAxes) {
  const AirfoilTable t = AirfoilTable::read_c81(airfoils + "NACA23012_HART2.C81");
  EXPECT_EQ(t.name(), "NACA 23012 DLR  HART2");
  const std::vector<double> mach = {0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const Coefficient all[] = {Coefficient::lift, Coefficient::drag, Coefficient::moment};
  const std::size_t n_alpha[] = {47, 50, 48};  // header line 6: "104710501048"
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(coefficient_label(all[k]));
    ASSERT_EQ(t.mach(all[k]).size(), mach.size());
    for (std::size_t j = 0; j < mach.size(); ++j) EXPECT_NEAR(t.mach(all[k])[j], mach[j], exact);
    ASSERT_EQ(t.alpha_rad(all[k]).size(), n_alpha[k]);
    EXPECT_NEAR(t.alpha_rad(all[k]).front(), -pi, exact);
    EXPECT_NEAR(t.alpha_rad(all[k]).back(), pi, exact);
  }
  // CL alpha rows 2 and 3 (lines 11, 13): -174 and -170 deg.
  EXPECT_NEAR(deg_of(t.alpha_rad(Coefficient::lift)[1]), -174.0, 1e-12);
  EXPECT_NEAR(deg_of(t.alpha_rad(Coefficient::lift)[2]), -170.0, 1e-12);
}

TEST(C81Reader, Hart2Entries) {
  const AirfoilTable t = AirfoilTable::read_c81(airfoils + "NACA23012_HART2.C81");
  const CoefficientGrid& cl = t.grid(Coefficient::lift);
  const CoefficientGrid& cd = t.grid(Coefficient::drag);
  const CoefficientGrid& cm = t.grid(Coefficient::moment);
  // Line 55, CL at 5 deg (row 24): Mach 0.4 is the 5th value.
  EXPECT_NEAR(deg_of(cl.alpha_rad()[23]), 5.0, 1e-12);
  EXPECT_NEAR(cl.value(23, 3), 0.70000, exact);
  // Lines 25-26, CL at -20 deg (row 9): Mach 0.9 ends the first line, Mach 1.0 is continued.
  EXPECT_NEAR(deg_of(cl.alpha_rad()[8]), -20.0, 1e-12);
  EXPECT_NEAR(cl.value(8, 8), -1.010, exact);
  EXPECT_NEAR(cl.value(8, 9), -1.340, exact);
  // Lines 141-142, CD at 0 deg: .01130 (Mach 0.7), .07500 (Mach 1.0, continuation line).
  const std::size_t cd0 = 18;
  EXPECT_NEAR(deg_of(cd.alpha_rad()[cd0]), 0.0, 1e-12);
  EXPECT_NEAR(cd.value(cd0, 6), 0.01130, exact);
  EXPECT_NEAR(cd.value(cd0, 9), 0.07500, exact);
  // Line 265, CM at 12 deg: -.1181 at Mach 0.7.
  const std::size_t cm12 = 29;
  EXPECT_NEAR(deg_of(cm.alpha_rad()[cm12]), 12.0, 1e-12);
  EXPECT_NEAR(cm.value(cm12, 6), -0.1181, exact);
  // Last CM row (line 301): -.0400 at every Mach.
  EXPECT_NEAR(cm.value(47, 0), -0.0400, exact);
  EXPECT_NEAR(cm.value(47, 9), -0.0400, exact);
}

TEST(C81Reader, ParaglidynTableFromTheWild) {
  const AirfoilTable t = AirfoilTable::read_c81(airfoils + "NACA0012_paraglidyn.C81");
  EXPECT_EQ(t.name(), "PROFILO NACA 0012");
  // Header "11391165 947": 11 x 39, 11 x 65, 9 x 47.
  EXPECT_EQ(t.mach(Coefficient::lift).size(), 11u);
  EXPECT_EQ(t.alpha_rad(Coefficient::lift).size(), 39u);
  EXPECT_EQ(t.mach(Coefficient::drag).size(), 11u);
  EXPECT_EQ(t.alpha_rad(Coefficient::drag).size(), 65u);
  EXPECT_EQ(t.mach(Coefficient::moment).size(), 9u);
  EXPECT_EQ(t.alpha_rad(Coefficient::moment).size(), 47u);
  // Line 2: "0." in the alpha column is a label; the Mach numbers follow, the 10th after a gap.
  const std::vector<double> mach = {0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.9, 1.0};
  for (std::size_t j = 0; j < mach.size(); ++j) {
    EXPECT_NEAR(t.mach(Coefficient::lift)[j], mach[j], exact);
  }
  // Line 118: the CM block's Mach numbers are 0.20 ... 0.90 after the "0." label.
  EXPECT_NEAR(t.mach(Coefficient::moment).front(), 0.2, exact);
  EXPECT_NEAR(t.mach(Coefficient::moment).back(), 0.9, exact);

  const CoefficientGrid& cl = t.grid(Coefficient::lift);
  // Line 16, alpha -11 deg (row 14): "-1.161-1.161" is two fields without a blank between them,
  // and the last two values sit 11 columns right of their fields.
  EXPECT_NEAR(deg_of(cl.alpha_rad()[13]), -11.0, 1e-12);
  const double row16[] = {-1.161, -1.161, -1.19, -1.12, -.994, -.93, -.923, -.85, -.81, -.74, -.74};
  for (std::size_t j = 0; j < 11; ++j) EXPECT_NEAR(cl.value(13, j), row16[j], exact) << j;
  // Line 13, alpha -14 deg: .805 at Mach 0.8, -.73 at Mach 0.9 after the gap.
  EXPECT_NEAR(cl.value(10, 8), -.805, exact);
  EXPECT_NEAR(cl.value(10, 9), -.73, exact);
  // Line 53, CD at -80 deg: 1.962 at Mach 0.9, 17 columns right of its field.
  const CoefficientGrid& cd = t.grid(Coefficient::drag);
  EXPECT_NEAR(deg_of(cd.alpha_rad()[10]), -80.0, 1e-12);
  EXPECT_NEAR(cd.value(10, 9), 1.962, exact);
  // Line 64, CD at -11 deg: .232 (Mach 0.9) and .275 (Mach 1.0).
  EXPECT_NEAR(cd.value(21, 9), .232, exact);
  EXPECT_NEAR(cd.value(21, 10), .275, exact);
  // Line 119, CM at -14 deg: 0. at Mach 0.2, .027 at Mach 0.3, .189 at Mach 0.9.
  const CoefficientGrid& cm = t.grid(Coefficient::moment);
  EXPECT_NEAR(deg_of(cm.alpha_rad()[10]), -14.0, 1e-12);
  EXPECT_NEAR(cm.value(10, 0), 0.0, exact);
  EXPECT_NEAR(cm.value(10, 1), .027, exact);
  EXPECT_NEAR(cm.value(10, 8), .189, exact);
}

// A C81 header line: title padded to 30 columns, then the six 2-digit counts.
std::string header(std::string title, const std::string& counts, const char* eol = "\n") {
  title.resize(30, ' ');
  return title + counts + eol;
}

// A 2-Mach, 2-alpha table per block, written in strict fields; `cl_block` is the CL block.
std::string small_table(const std::string& cl_block) {
  return header("GLUED FIELDS", "020202020202") + cl_block +
         "       0.0    0.5\n"
         "-180.  0.02   0.03\n"
         "180.   0.02   0.03\n"
         "       0.0    0.5\n"
         "-180.  0.0    0.0\n"
         "180.   0.0    0.0\n";
}

TEST(C81Reader, StrictFieldsWithoutBlanksBetweenThem) {
  // Seven-character numbers filling their fields: "-0.12340.1234" cannot be split at a sign,
  // so the line is read in strict 7-column fields.
  std::istringstream in(
      small_table("       0.0000 0.5000\n"
                  "-180.00-0.12340.1234\n"
                  "180.000-0.1234+.1234\n"));
  const AirfoilTable t = parse_c81(in, "glued.c81");
  const CoefficientGrid& cl = t.grid(Coefficient::lift);
  EXPECT_NEAR(cl.value(0, 0), -0.1234, exact);
  EXPECT_NEAR(cl.value(0, 1), 0.1234, exact);
  EXPECT_NEAR(cl.value(1, 0), -0.1234, exact);
  EXPECT_NEAR(cl.value(1, 1), 0.1234, exact);
  EXPECT_NEAR(cl.alpha_rad()[1], pi, exact);
}

TEST(C81Reader, FortranExponentsAndDosLineEnds) {
  std::istringstream in(header("EXPONENTS", "020202020202", "\r\n") +
                        "       0.0    5.0D-1\r\n"
                        "-1.8E2 1.0D-02 -2.5E-3\r\n"
                        "1.8e+2 1.5d0  2.\r\n"
                        "       0.0    0.5\r\n"
                        "-180.  0.02   0.03\r\n"
                        "180.   0.02   0.03\r\n"
                        "       0.0    0.5\r\n"
                        "-180.  0.0    0.0\r\n"
                        "180.   0.0    0.0\r\n"
                        "\r\n");
  const AirfoilTable t = parse_c81(in, "exponents.c81");
  EXPECT_EQ(t.name(), "EXPONENTS");
  const CoefficientGrid& cl = t.grid(Coefficient::lift);
  EXPECT_NEAR(cl.mach()[1], 0.5, exact);
  EXPECT_NEAR(cl.value(0, 0), 0.01, exact);
  EXPECT_NEAR(cl.value(0, 1), -0.0025, exact);
  EXPECT_NEAR(cl.value(1, 0), 1.5, exact);
  EXPECT_NEAR(cl.value(1, 1), 2.0, exact);
}

}  // namespace
}  // namespace rw
