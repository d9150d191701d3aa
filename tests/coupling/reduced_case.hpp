#pragma once
// The BO105 descent cases of the coupled tests cut down to 2 blades, 4 x 6 panels, 20 deg steps
// and 5 beam elements: load ramp over the first revolution, the case's prescribed early wake until
// the third, free wake from then on, trim and checkpoints every revolution, small microphone
// groups.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/case_reader.hpp"
#include "common/units.hpp"
#include "cpu/coupling/coupled_io.hpp"
#include "tests/scratch_dir.hpp"

namespace rw::coupling::test {

// `file` under cases/; every microphone group keeps its kind and extent with 3 x 2 (grid) or 3
// (line) points.
inline Case reduced_bo105(const std::string& file, double revolutions) {
  Case c = read_case(std::string(RW_SOURCE_DIR) + "/cases/" + file).data;
  c.rotor.blades = 2;
  c.discretisation.chordwise_panels = 4;
  c.discretisation.spanwise_panels = 6;
  c.discretisation.azimuth_step = to_rad(20.0);
  c.discretisation.beam_elements = 5;
  c.schedule.revolutions = revolutions;
  c.schedule.load_ramp_revolutions = 1.0;
  c.schedule.wake_start_revolution = 2.0;
  c.schedule.periodicity_tolerance = 0.0;  // run every revolution: the tests read the changes
  c.schedule.checkpoint_every_revolutions = 1.0;
  c.operating.trim->thrust *= 0.5;  // half the rotor: half the thrust
  c.acoustics.samples_per_revolution = 64;
  for (ObserverGroup& g : c.acoustics.observers) {
    if (g.kind == ObserverKind::line) g.count_u = 3;
    if (g.kind == ObserverKind::grid) {
      g.count_u = 3;
      g.count_v = 2;
    }
  }
  c.outputs.plots = false;
  // Like cases/hart2_reduced.yaml: the GPU-sized wake options of the full cases stay off on the
  // CPU.
  c.wake.relaxation = 0.0;
  c.wake.merge_theta = 0.0;
  c.wake.prune_age = 0.0;
  return c;
}

// The reduced HART II blade pair in hover: no free stream, shaft tilt or cyclic, no noise.
inline Case reduced_hart2_hover(double revolutions) {
  Case c = reduced_bo105("hart2_baseline.yaml", revolutions);
  c.acoustics.enabled = false;
  c.operating.free_stream = 0.0;
  c.operating.shaft_angle = 0.0;
  c.operating.flight_path_angle = 0.0;
  c.operating.pitch.cyclic_cos = 0.0;
  c.operating.pitch.cyclic_sin = 0.0;
  return c;
}

// The HART II baseline reduced, with the microphone plane alone.
inline Case reduced_hart2(double revolutions) {
  Case c = reduced_bo105("hart2_baseline.yaml", revolutions);
  c.acoustics.observers.resize(1);
  return c;
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = rw::test::scratch_root() / ("coupled_" + name);
  std::filesystem::remove_all(d);
  return d;
}

inline std::size_t columns_of(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  return static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
}

inline std::vector<double> all_rows(const std::filesystem::path& csv) {
  return earlier_rows(csv, columns_of(csv), 1e300);
}

}  // namespace rw::coupling::test
