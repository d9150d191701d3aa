#pragma once
// Section aerodynamic coefficients of one airfoil as functions of angle of attack and Mach number,
// as a rotor code uses them: every blade section looks them up at every time step, at any angle
// (reverse flow on the retreating side reaches +-180 deg) and at any Mach number.
//
// Each coefficient has its own (alpha, Mach) grid because C81 tables give CL, CD and CM on
// different grids. Interpolation is bilinear in (alpha, Mach). Alpha is periodic with period
// 2 pi: the query is wrapped into [alpha_first, alpha_first + 2 pi) and the interval between the
// last tabulated angle and the first one plus 2 pi is interpolated linearly, so a table that
// stops short of +-180 deg still gives a continuous periodic function. Mach is clamped to the
// table's ends (no extrapolation of compressibility effects). Lookups do not allocate.
#include <cstddef>
#include <string>
#include <vector>

namespace rw {

enum class Coefficient { lift = 0, drag = 1, moment = 2 };

// Name used in messages and files: "CL", "CD", "CM".
const char* coefficient_label(Coefficient c);

struct SectionCoefficients {
  double cl = 0.0;  // lift coefficient
  double cd = 0.0;  // drag coefficient
  double cm = 0.0;  // pitching-moment coefficient (about the quarter chord in C81 tables)
};

// One coefficient on a rectangular (alpha, Mach) grid.
class CoefficientGrid {
 public:
  // alpha_rad strictly increasing, spanning at most 2 pi; mach strictly increasing (one value
  // means no Mach dependence); values row-major by alpha: values[i_alpha * mach.size() + i_mach].
  // Throws rw::Error when these conditions do not hold (readers check them with file positions
  // before they get here).
  CoefficientGrid(std::vector<double> alpha_rad, std::vector<double> mach,
                  std::vector<double> values);

  // Bilinear interpolation; periodic in alpha, clamped in Mach. NaN in gives NaN out.
  double operator()(double alpha_rad, double mach) const noexcept;

  const std::vector<double>& alpha_rad() const { return m_alpha; }
  const std::vector<double>& mach() const { return m_mach; }
  double value(std::size_t i_alpha, std::size_t i_mach) const {
    return m_values[i_alpha * m_mach.size() + i_mach];
  }

 private:
  std::vector<double> m_alpha;   // rad, strictly increasing
  std::vector<double> m_mach;    // strictly increasing
  std::vector<double> m_values;  // row-major by alpha
};

class AirfoilTable {
 public:
  AirfoilTable(std::string name, CoefficientGrid cl, CoefficientGrid cd, CoefficientGrid cm);

  // Reads a C81 table (see c81_reader.hpp for the accepted layout); rw::InputError on bad input.
  static AirfoilTable read_c81(const std::string& path);

  double cl(double alpha_rad, double mach) const noexcept { return m_grids[0](alpha_rad, mach); }
  double cd(double alpha_rad, double mach) const noexcept { return m_grids[1](alpha_rad, mach); }
  double cm(double alpha_rad, double mach) const noexcept { return m_grids[2](alpha_rad, mach); }
  SectionCoefficients coefficients(double alpha_rad, double mach) const noexcept {
    return {cl(alpha_rad, mach), cd(alpha_rad, mach), cm(alpha_rad, mach)};
  }

  const std::string& name() const { return m_name; }
  const CoefficientGrid& grid(Coefficient c) const { return m_grids[static_cast<int>(c)]; }
  // The grid axes of one coefficient: angles in radians, Mach numbers.
  const std::vector<double>& alpha_rad(Coefficient c) const { return grid(c).alpha_rad(); }
  const std::vector<double>& mach(Coefficient c) const { return grid(c).mach(); }

 private:
  std::string m_name;
  CoefficientGrid m_grids[3];  // indexed by Coefficient
};

}  // namespace rw
