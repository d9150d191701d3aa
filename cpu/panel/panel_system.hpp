#pragma once
// The linear system of the non-penetration condition (Katz & Plotkin eq. 13.36): for every
// collocation point i, sum_k a_ik Gamma_k = -(U_free + u_wake - V_body)_i . n_i. The near-wake
// strip behind each trailing edge has the strength of its trailing-edge ring (implicit Kutta
// condition), so its influence is added to that ring's column. The LU factorisation is kept and
// reused as long as the geometry in the rotating frame does not change (rigid rotor in hover or
// axial flight: one factorisation per run); a rigid rotation of the whole rotor about the shaft
// leaves every a_ik unchanged.
#include <memory>
#include <vector>

#include "cpu/panel/panel_kernels.hpp"
#include "cpu/panel/surface_panels.hpp"

namespace rw::panel {

class PanelSystem {
 public:
  PanelSystem();
  ~PanelSystem();
  PanelSystem(PanelSystem&&) noexcept;
  PanelSystem& operator=(PanelSystem&&) noexcept;

  // Assembles and factors. strip_end[b]: far-edge nodes of blade b's strip (ns + 1).
  void assemble(PanelKernels& kernels, const std::vector<SurfacePanels>& blades,
                const std::vector<std::vector<Vec3>>& strip_end, double core);
  bool ready() const;
  int unknowns() const { return m_n; }
  int factorisations() const { return m_factorisations; }
  void solve(const std::vector<double>& rhs, std::vector<double>& gamma) const;

 private:
  struct Lu;
  std::unique_ptr<Lu> m_lu;
  int m_n = 0;
  int m_factorisations = 0;
};

}  // namespace rw::panel
