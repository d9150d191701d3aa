#include "cpu/panel/rotor_vtk.hpp"

#include <cstdio>
#include <vector>

#include "cpu/panel/rotor_solver.hpp"

namespace rw::panel {

void write_blades_vtp(const RotorSolver& s, const std::string& path) {
  std::vector<Vec3> nodes;
  std::vector<std::array<std::int64_t, 4>> quads;
  std::vector<double> gamma, dp;
  for (int b = 0; b < s.blades(); ++b) {
    const SurfacePanels& p = s.surface(b);
    const auto q = io::structured_quads(p.nc, p.ns, static_cast<std::int64_t>(nodes.size()));
    quads.insert(quads.end(), q.begin(), q.end());
    nodes.insert(nodes.end(), p.node.begin(), p.node.end());
    const auto g = s.gamma(b);
    gamma.insert(gamma.end(), g.begin(), g.end());
    dp.insert(dp.end(), s.pressure_jump(b).begin(), s.pressure_jump(b).end());
  }
  io::PanelSurface surf;
  surf.nodes = nodes;
  surf.quads = quads;
  surf.doublet_strength = gamma;
  surf.pressure_jump = dp;
  io::write_panels_vtp(path, surf);
}

void write_wake_vtp(RotorSolver& s, const std::string& path) {
  particles::ParticleArrays a;
  s.wake()->download(a);
  std::vector<Vec3> x(a.size()), w(a.size());
  std::vector<double> core(a.size()), age(a.size()), tag(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    x[k] = a.position(k);
    w[k] = a.alpha(k);
    core[k] = a.sigma[k];
    age[k] = s.time() - a.birth_time[k];
    tag[k] = a.tag[k];
  }
  io::ParticleCloud cloud;
  cloud.positions = x;
  cloud.vorticity = w;
  cloud.core_size = core;
  cloud.point_arrays.push_back(io::VtkArray{"age_s", 1, age});
  // blade * 2^20 + kind (0 trailing, 1 shed) * 2^16 + spanwise node (near_wake.hpp)
  cloud.point_arrays.push_back(io::VtkArray{"source_tag", 1, tag});
  io::write_particles_vtp(path, cloud);
}

RotorVtkSeries::RotorVtkSeries(std::filesystem::path out_dir, int every_steps,
                               std::optional<double> resume_before_s)
    : m_dir(std::move(out_dir)), m_every(every_steps) {
  if (m_every <= 0) return;
  std::filesystem::create_directories(m_dir / "vtk");
  const std::string index = (m_dir / "rotor.pvd").string();
  m_pvd = std::make_unique<io::PvdIndex>(
      resume_before_s ? io::PvdIndex::resume(index, *resume_before_s) : io::PvdIndex(index));
}

void RotorVtkSeries::maybe_write(int step, RotorSolver& s) {
  if (!m_pvd || step % m_every != 0) return;
  char name[64];
  std::snprintf(name, sizeof name, "vtk/blades_%06d.vtp", step);
  write_blades_vtp(s, (m_dir / name).string());
  m_pvd->add(s.load_time(), (m_dir / name).string(), 0);
  std::snprintf(name, sizeof name, "vtk/wake_%06d.vtp", step);
  write_wake_vtp(s, (m_dir / name).string());
  m_pvd->add(s.load_time(), (m_dir / name).string(), 1);
}

std::string RotorVtkSeries::write_snapshot(const std::string& name, RotorSolver& s) noexcept {
  try {
    std::filesystem::create_directories(m_dir / "vtk");
    write_blades_vtp(s, (m_dir / "vtk" / (name + "_blades.vtp")).string());
    write_wake_vtp(s, (m_dir / "vtk" / (name + "_wake.vtp")).string());
  } catch (const std::exception& e) {
    return std::string(" The snapshot of the stopped state was not written: ") + e.what();
  }
  return {};
}

}  // namespace rw::panel
