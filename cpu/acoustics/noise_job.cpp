#include "cpu/acoustics/noise_job.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "common/case_reader.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "common/yaml_reader.hpp"
#include "cpu/acoustics/compact_line_source.hpp"
#include "cpu/acoustics/rigid_blade_surface.hpp"

namespace rw::acoustics {
namespace {

using input::MapReader;
namespace unit = input::unit;

Vec3 vec3(MapReader& r, const std::string& key, input::Unit u, std::optional<Vec3> fallback = {}) {
  std::optional<std::vector<double>> fb;
  if (fallback) fb = std::vector<double>{fallback->x, fallback->y, fallback->z};
  const std::vector<double> v = r.numbers(key, u, input::any(), fb);
  if (v.size() != 3)
    r.fail(key, "a list of 3 numbers (x, y, z)", std::to_string(v.size()) + " numbers");
  return Vec3{v[0], v[1], v[2]};
}

struct Group {
  std::string name;
  ObserverSet set;
};

// The case's microphone schema (common/case_reader.hpp); a noise job states its source in hub
// axes, so its microphones are in hub axes too (no shaft tilt applied).
Group read_group(MapReader& g) {
  const ObserverGroup group = read_observer_group(g);
  return Group{group.name, observer_set(group)};
}

}  // namespace

std::vector<NoiseSummary> run_noise_job_summary(const std::string& yaml_path,
                                                const std::string& out_dir) {
  auto doc = std::make_shared<input::Document>();
  doc->file = yaml_path;
  MapReader root = MapReader::root(input::load_file(yaml_path), doc);
  const std::filesystem::path job_dir = std::filesystem::path(yaml_path).parent_path();

  MapReader med = root.map_or_empty("medium");
  const Medium medium{med.number("density_kg_m3", unit::kg_m3, input::positive(), 1.225),
                      med.number("sound_speed_m_s", unit::m_s, input::positive(), 340.0)};
  med.finish();

  MapReader rot = root.map("rotor");
  const int blades = rot.integer("blades", 1, 64);
  const double speed = rot.number("speed_rpm", unit::rpm, input::positive());
  const std::string sense =
      rot.choice("rotation", {"counterclockwise", "clockwise"}, std::string("counterclockwise"));
  const double omega = sense == "counterclockwise" ? speed : -speed;
  const double psi0 = rot.number("psi0_deg", unit::deg, input::any(), 0.0);
  rot.finish();

  MapReader fr = root.map("frame");
  const std::string frame_type = fr.choice("type", {"flight", "wind_tunnel"});
  HubMotion motion;
  if (frame_type == "flight") {
    motion = flight_frame(vec3(fr, "hub_velocity_m_s", unit::m_s, Vec3{}),
                          fr.flag("observers_move_with_hub", true));
    if (!motion.observers_move_with_hub && norm(motion.hub_velocity_m_s) > 0.0)
      fr.fail("observers_move_with_hub",
              "true for a moving hub (a one-revolution job is periodic only for observers "
              "carried with the hub)",
              "false");
  } else {
    motion = wind_tunnel_frame(vec3(fr, "free_stream_m_s", unit::m_s));
  }
  if (norm(motion.hub_velocity_m_s) >= 0.95 * medium.sound_speed_m_s)
    fr.fail(frame_type == "flight" ? "hub_velocity_m_s" : "free_stream_m_s",
            "a speed below 0.95 of the sound speed", "a faster one");
  fr.finish();

  MapReader src = root.map("source");
  const std::string type = src.choice("type", {"compact_line", "rigid_blade"});
  const int steps = src.integer("steps_per_revolution", 8, 1000000, 360);
  EmissionSet es;
  double radius = 0.0;
  if (type == "compact_line") {
    std::string file = src.text("file");
    const std::filesystem::path p =
        std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : job_dir / file;
    if (!std::filesystem::exists(p))
      src.fail("file", "an existing compact-line CSV file", "'" + file + "'");
    CompactLineRotor line = read_compact_line_file(p.string());
    line.blade_count = blades;
    line.omega_rad_s = omega;
    line.psi0_rad = psi0;
    for (const auto& s : line.stations) radius = std::max(radius, s.radius_m + 0.5 * s.span_m);
    src.finish();
    es = compact_line_emission(line, motion, SourceTimeAxis::one_revolution(omega, steps));
  } else {
    RigidBladeRotor b;
    b.blade_count = blades;
    b.omega_rad_s = omega;
    b.psi0_rad = psi0;
    b.radius_m = src.number("radius_m", unit::m, input::positive());
    b.root_cutout_m = src.number("root_cutout_m", unit::m, input::in_range(0.0, b.radius_m), 0.0);
    if (b.root_cutout_m >= b.radius_m)
      src.fail("root_cutout_m", "less than radius_m", input::format_number(b.root_cutout_m));
    b.chord_m = src.number("chord_m", unit::m, input::positive());
    b.thickness_ratio = src.number("thickness_ratio", unit::none, input::in_open_range(0.0, 0.5));
    b.pitch_rad = src.number("pitch_deg", unit::deg, input::in_range(-45.0, 45.0), 0.0);
    b.pitch_axis_chord =
        src.number("pitch_axis_chord", unit::chord, input::in_range(0.0, 1.0), 0.25);
    b.chordwise_panels = src.integer("chordwise_panels", 1, 10000, 10);
    b.spanwise_panels = src.integer("spanwise_panels", 1, 10000, 30);
    src.finish();
    radius = b.radius_m;
    // Thickness only: loading needs the panel method's pressure jumps.
    es = surface_emission(rigid_blade_history(b, steps), medium, motion, true, false);
  }

  MapReader outr = root.map_or_empty("output");
  ObserverTimeGrid grid;
  grid.mode = ObserverTimeGrid::Mode::periodic;
  grid.n_samples = outr.integer("observer_samples", 16, 1 << 22, 1024);
  grid.interpolation =
      outr.choice("interpolation", {"cubic", "linear"}, std::string("cubic")) == "cubic"
          ? Interpolation::cubic
          : Interpolation::linear;
  const bool plots = outr.flag("plots", true);
  const std::string python = outr.text("python", std::string("/usr/bin/python3"));
  outr.finish();

  std::vector<Group> groups;
  for (MapReader& g : root.maps("observers")) groups.push_back(read_group(g));
  root.finish();

  std::filesystem::create_directories(out_dir);
  {
    std::ofstream resolved(out_dir + "/noise.resolved.yaml");
    resolved << "# resolved noise job (all defaults filled in)\n";
    doc->resolved->write(resolved);
  }
  std::vector<NoiseSummary> summaries;
  for (const Group& g : groups) {
    const NoiseResult res = evaluate_noise(es, g.set, medium, motion, grid);
    summaries.push_back(write_noise_group(out_dir + "/" + g.name, g.name, g.set, res, blades,
                                          radius, plots, python));
  }
  write_summary(out_dir, summaries);
  return summaries;
}

int run_noise_job(const std::string& yaml_path, const std::string& out_dir) {
  run_noise_job_summary(yaml_path, out_dir);
  return 0;
}

}  // namespace rw::acoustics
