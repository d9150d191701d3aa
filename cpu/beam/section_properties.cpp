#include "cpu/beam/section_properties.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"

namespace rw::beam {

Mat6 stiffness_matrix(const SectionProperties& s) {
  Mat6 d = Mat6::Zero();
  d.diagonal() << s.EA, s.GA2, s.GA3, s.GJ, s.EI2, s.EI3;
  Mat6 a = Mat6::Identity();  // tension-axis strains from reference-axis strains
  a(0, 4) = s.tension_z;
  a(0, 5) = -s.tension_y;
  return a.transpose() * d * a;
}

Mat6 compliance_matrix(const SectionProperties& s) {
  // Inverse of A^T D A is A^-1 D^-1 A^-T; A is unit upper triangular, its inverse flips the signs.
  Mat6 dinv = Mat6::Zero();
  dinv.diagonal() << 1.0 / s.EA, 1.0 / s.GA2, 1.0 / s.GA3, 1.0 / s.GJ, 1.0 / s.EI2, 1.0 / s.EI3;
  Mat6 ainv = Mat6::Identity();
  ainv(0, 4) = -s.tension_z;
  ainv(0, 5) = s.tension_y;
  return ainv * dinv * ainv.transpose();
}

Mat6 mass_matrix(const SectionProperties& s) {
  const double m = s.mass, y = s.cg_y, z = s.cg_z;
  Eigen::Matrix3d xi_tilde;
  xi_tilde << 0, -z, y, z, 0, 0, -y, 0, 0;
  const Eigen::Vector3d xi(0, y, z);
  Eigen::Matrix3d inertia = Eigen::Vector3d(s.I11, s.I22, s.I33).asDiagonal();
  inertia += m * (xi.squaredNorm() * Eigen::Matrix3d::Identity() - xi * xi.transpose());
  Mat6 mm;
  mm.block<3, 3>(0, 0) = m * Eigen::Matrix3d::Identity();
  mm.block<3, 3>(0, 3) = -m * xi_tilde;  // m Omega x xi = -m xi~ Omega
  mm.block<3, 3>(3, 0) = m * xi_tilde;
  mm.block<3, 3>(3, 3) = inertia;
  return mm;
}

void validate(const SectionProperties& s, const std::string& where) {
  auto check = [&](double v, const char* key, bool strictly) {
    if (!std::isfinite(v) || (strictly ? !(v > 0.0) : !(v >= 0.0))) {
      std::ostringstream os;
      os << where << ": key '" << key << "': expected a "
         << (strictly ? "positive" : "non-negative") << " finite number, got " << v;
      throw rw::InputError(os.str());
    }
  };
  check(s.EA, "EA", true);
  check(s.GA2, "GA2", true);
  check(s.GA3, "GA3", true);
  check(s.GJ, "GJ", true);
  check(s.EI2, "EI_flap", true);
  check(s.EI3, "EI_lag", true);
  check(s.mass, "mass", false);
  check(s.I11, "I11", false);
  check(s.I22, "I22", false);
  check(s.I33, "I33", false);
  for (double v : {s.tension_y, s.tension_z, s.cg_y, s.cg_z}) {
    if (!std::isfinite(v)) throw rw::InputError(where + ": an offset is not a finite number");
  }
}

}  // namespace rw::beam
