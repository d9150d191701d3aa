#pragma once
// What joins the panel solver to the acoustics: a recorder that turns each time step's blade surfaces and pressure jumps into a frame of the
// FW-H surface source history (each mean-surface panel an acoustic source, thickness from virtual
// upper and lower panels of the section's thickness, the paper sec. 4 and Fig. 9).
#include <vector>

#include "common/case_model.hpp"
#include <filesystem>

#include "cpu/acoustics/noise_output.hpp"
#include "cpu/acoustics/observers.hpp"
#include "cpu/acoustics/surface_source.hpp"

namespace rw::panel {
class RotorSolver;
}

namespace rw::coupling {

// Noise of one recorded revolution on every observer group of the case, written into
// out_dir/noise/<group>/ with out_dir/noise/summary.json. free_stream: the tunnel flow in hub axes
// (m/s); in the flight frame the hub flies against it through still air, microphones carried along.
std::vector<acoustics::NoiseSummary> write_case_noise(const Case& c, const Vec3& free_stream,
                                                      const acoustics::SurfaceSourceHistory& sources,
                                                      const std::filesystem::path& out_dir);

class SurfaceSourceRecorder {
 public:
  // Static panel geometry (chord lengths, section half thickness at panel edges) of the solver's
  // blades; the section thickness follows the NACA 4-digit distribution, which the 5-digit family
  // shares, scaled by the airfoil's thickness ratio blended along the span like the mean line.
  // max_frames > 0 keeps only the latest frames (one revolution is all the noise needs).
  explicit SurfaceSourceRecorder(const panel::RotorSolver& solver, std::size_t max_frames = 0);

  // Appends the state after the solver's last advance() (source time = its load time).
  void record(const panel::RotorSolver& solver);
  // Keeps only the last `frames` frames (one revolution) and marks the history periodic.
  acoustics::SurfaceSourceHistory last_period(int frames) const;
  std::size_t frames() const { return m_history.frames.size(); }

 private:
  acoustics::SurfaceSourceHistory m_history;
  std::size_t m_max_frames = 0;
};

}  // namespace rw::coupling
