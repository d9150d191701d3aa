#include "cpu/coupling/coupled_io.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"

namespace rw::coupling {

std::vector<double> earlier_rows(const std::filesystem::path& csv, std::size_t columns,
                                 double before_s) {
  std::vector<double> out;
  std::ifstream in(csv);
  if (!in) return out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() != columns) throw InputError(csv.string() + ": unexpected column count");
    if (row[0] < before_s) out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

namespace {
constexpr std::size_t kPanelValues = 17;  // centroid, normal, chord_dir, velocity, accel, area, dp
}

void put_sources(Checkpoint& cp, const acoustics::SurfaceSourceHistory& h) {
  std::vector<double> geo, tau, frames;
  for (const auto& g : h.geometry)
    geo.insert(geo.end(), {g.chord_length_m, g.half_thickness_front_m, g.half_thickness_back_m});
  for (const auto& f : h.frames) {
    tau.push_back(f.tau_s);
    for (const auto& p : f.panels) {
      for (const Vec3* v : {&p.centroid_m, &p.normal, &p.chord_dir, &p.velocity_m_s,
                            &p.acceleration_m_s2})
        frames.insert(frames.end(), {v->x, v->y, v->z});
      frames.insert(frames.end(), {p.area_m2, p.pressure_jump_pa});
    }
  }
  cp.put("sources.geometry", std::span<const double>(geo));
  cp.put("sources.tau", std::span<const double>(tau));
  cp.put("sources.frames", std::span<const double>(frames));
}

acoustics::SurfaceSourceHistory get_sources(const Checkpoint& cp) {
  acoustics::SurfaceSourceHistory h;
  if (!cp.has("sources.tau")) return h;
  const auto& geo = cp.f64("sources.geometry");
  const auto& tau = cp.f64("sources.tau");
  const auto& fr = cp.f64("sources.frames");
  for (std::size_t k = 0; k + 2 < geo.size(); k += 3) h.geometry.push_back({geo[k], geo[k + 1], geo[k + 2]});
  const std::size_t np = h.geometry.size();
  if (fr.size() != tau.size() * np * kPanelValues)
    throw InputError("checkpoint: acoustic source frames of unexpected size");
  std::size_t k = 0;
  for (double t : tau) {
    acoustics::SurfaceSourceFrame f;
    f.tau_s = t;
    f.panels.resize(np);
    for (auto& p : f.panels) {
      for (Vec3* v : {&p.centroid_m, &p.normal, &p.chord_dir, &p.velocity_m_s, &p.acceleration_m_s2}) {
        *v = Vec3{fr[k], fr[k + 1], fr[k + 2]};
        k += 3;
      }
      p.area_m2 = fr[k++];
      p.pressure_jump_pa = fr[k++];
    }
    h.frames.push_back(std::move(f));
  }
  h.periodic = !h.frames.empty();
  return h;
}

}  // namespace rw::coupling
