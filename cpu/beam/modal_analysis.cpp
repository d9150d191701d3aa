#include "cpu/beam/modal_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace rw::beam {

std::vector<BeamMode> modal_analysis(const BeamSystem& system, int count) {
  const Eigen::VectorXd& x = system.state();
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> j0, j1;
  system.jacobian(x, system.steady_rates(), r, j0);
  system.jacobian(x, system.linearisation_rates(x), r, j1);
  const Eigen::MatrixXd k = Eigen::MatrixXd(j0);
  const Eigen::MatrixXd d = Eigen::MatrixXd(j1) - k;
  const int n = static_cast<int>(k.rows());

  // Unknowns whose rates enter: columns of D that are not zero.
  std::vector<int> cols;
  for (int c = 0; c < n; ++c)
    if (d.col(c).cwiseAbs().maxCoeff() > 0.0) cols.push_back(c);
  const int m = static_cast<int>(cols.size());
  Eigen::MatrixXd dsel(n, m);
  for (int c = 0; c < m; ++c) dsel.col(c) = d.col(cols[c]);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(k);
  const Eigen::MatrixXd xmat = -lu.solve(dsel);  // n x m; -K^-1 D = X E^T
  Eigen::MatrixXd b(m, m);                       // E^T X has the non-zero eigenvalues of X E^T
  for (int rr = 0; rr < m; ++rr) b.row(rr) = xmat.row(cols[rr]);
  Eigen::EigenSolver<Eigen::MatrixXd> es(b, true);
  if (es.info() != Eigen::Success)
    throw rw::DivergenceError("beam modal analysis: eigen solver failed");

  const Eigen::VectorXcd mu = es.eigenvalues();
  const double mu_max = mu.cwiseAbs().maxCoeff();
  std::vector<BeamMode> modes;
  for (int i = 0; i < m; ++i) {
    if (std::abs(mu[i]) <= 1e-12 * mu_max) continue;  // infinite s: algebraic unknowns
    const std::complex<double> s = 1.0 / mu[i];
    if (s.imag() <= 0.0) continue;
    BeamMode mode;
    mode.frequency = s.imag();
    mode.growth = s.real();
    mode.shape = xmat.cast<std::complex<double>>() * es.eigenvectors().col(i);
    modes.push_back(std::move(mode));
  }
  std::sort(modes.begin(), modes.end(),
            [](const BeamMode& a, const BeamMode& b2) { return a.frequency < b2.frequency; });
  if (static_cast<int>(modes.size()) > count) modes.resize(count);

  // Classify by where the modal motion lives, in the undeformed section frames.
  const BeamMesh& mesh = system.mesh();
  for (BeamMode& mode : modes) {
    double flap = 0, lag = 0, tors = 0, ax = 0;
    const double len = mesh.node_arc.back();
    for (int jn = 0; jn < mesh.n_nodes(); ++jn) {
      const M3<double>& c = mesh.node_frame[jn];
      for (int kk = 0; kk < 3; ++kk) {
        std::complex<double> u_b = 0, th_b = 0;
        for (int q = 0; q < 3; ++q) {
          const bool fixed_u = system.is_fixed(jn, q), fixed_t = system.is_fixed(jn, 3 + q);
          const std::complex<double> u = fixed_u ? 0.0 : mode.shape[18 * jn + q];
          const std::complex<double> t = fixed_t ? 0.0 : mode.shape[18 * jn + 3 + q];
          u_b += c[q][kk] * u;
          th_b += c[q][kk] * t;
        }
        if (kk == 0) {
          ax += std::norm(u_b);
          tors += std::norm(th_b) * len * len * 0.01;  // a 0.1 L lever arm weighs the twist
        }
        if (kk == 1) lag += std::norm(u_b);
        if (kk == 2) flap += std::norm(u_b);
      }
    }
    const double tot = flap + lag + tors + ax;
    if (tot > 0) {
      mode.flap_share = flap / tot;
      mode.lag_share = lag / tot;
      mode.torsion_share = tors / tot;
      mode.axial_share = ax / tot;
    }
  }
  return modes;
}

}  // namespace rw::beam
