#include "cpu/panel/panel_system.hpp"

#include <Eigen/Dense>

#include "common/error.hpp"

namespace rw::panel {

struct PanelSystem::Lu {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
};

PanelSystem::PanelSystem() = default;
PanelSystem::~PanelSystem() = default;
PanelSystem::PanelSystem(PanelSystem&&) noexcept = default;
PanelSystem& PanelSystem::operator=(PanelSystem&&) noexcept = default;

bool PanelSystem::ready() const { return m_lu != nullptr; }

void PanelSystem::assemble(PanelKernels& kernels, const std::vector<SurfacePanels>& blades,
                           const std::vector<std::vector<Vec3>>& strip_end, double core) {
  std::vector<Vec3> pts, nrm;
  std::vector<double> corners;
  std::vector<int> column;  // unknown that each ring's strength equals
  int offset = 0;
  for (const SurfacePanels& s : blades) {
    for (int p = 0; p < s.panels(); ++p) {
      pts.push_back(s.colloc[p]);
      nrm.push_back(s.normal[p]);
    }
    offset += s.panels();
  }
  m_n = offset;
  offset = 0;
  auto push = [&](const std::array<Vec3, 4>& c, int col) {
    for (const Vec3& v : c) corners.insert(corners.end(), {v.x, v.y, v.z});
    column.push_back(col);
  };
  for (std::size_t b = 0; b < blades.size(); ++b) {
    const SurfacePanels& s = blades[b];
    for (int p = 0; p < s.panels(); ++p) push(s.ring_corners(p), offset + p);
    for (int j = 0; j < s.ns; ++j)
      push(strip_corners(s.te, strip_end[b], j, s.sense), offset + j * s.nc + s.nc - 1);
    offset += s.panels();
  }
  std::vector<double> a;
  kernels.influence_matrix(pts, nrm, corners, core, a);
  const int m = static_cast<int>(column.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m_n, m_n);
  for (int i = 0; i < m_n; ++i)
    for (int r = 0; r < m; ++r) A(i, column[r]) += a[static_cast<std::size_t>(i) * m + r];
  m_lu = std::make_unique<Lu>();
  m_lu->lu.compute(A);
  ++m_factorisations;
}

void PanelSystem::solve(const std::vector<double>& rhs, std::vector<double>& gamma) const {
  if (!m_lu) throw Error("panel system solved before assembly");
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), m_n);
  const Eigen::VectorXd x = m_lu->lu.solve(b);
  gamma.assign(x.data(), x.data() + m_n);
}

}  // namespace rw::panel
