#pragma once
// ParaView output of a rotor run: the blades (doublet strength and pressure jump per panel) and
// the particle wake (strength, core, age), as a time series every few steps and as one snapshot
// of the state a run stopped in, so that a diverged wake can be looked at where it failed.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "common/vtk_writer.hpp"

namespace rw::panel {

class RotorSolver;

void write_blades_vtp(const RotorSolver& s, const std::string& path);
void write_wake_vtp(RotorSolver& s, const std::string& path);

class RotorVtkSeries {
 public:
  // every_steps = 0: no series (the snapshot of a stopped run is still written). resume_before_s:
  // a restarted run continues the index it left, keeping the data sets before that time.
  RotorVtkSeries(std::filesystem::path out_dir, int every_steps,
                 std::optional<double> resume_before_s = std::nullopt);
  // Blades and wake of step `step` into vtk/ and rotor.pvd, when the step is due.
  void maybe_write(int step, RotorSolver& s);
  // vtk/<name>_blades.vtp and vtk/<name>_wake.vtp, outside the series. Written on the way out of
  // a failed run, so it throws nothing: returns what went wrong, empty when both were written.
  std::string write_snapshot(const std::string& name, RotorSolver& s) noexcept;

 private:
  std::filesystem::path m_dir;
  int m_every = 0;
  std::unique_ptr<io::PvdIndex> m_pvd;
};

}  // namespace rw::panel
