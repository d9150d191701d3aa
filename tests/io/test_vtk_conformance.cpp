// The .vtp and .pvd files are accepted by VTK's own XML reader, which finds in them the counts,
// array names, component counts, values and cells the writers were given (exactly: Float64 bits,
// or the float rounding of the input in Float32).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/vtk_writer.hpp"
#include "io_test_support.hpp"
#include "vtk_check.hpp"

namespace rw {
namespace {

using nlohmann::json;

json array_json(const std::string& name, int components, const std::vector<double>& values) {
  return {{"name", name}, {"components", components}, {"values", values}};
}

json sequence(std::size_t n, std::int64_t start, std::int64_t step) {
  json a = json::array();
  for (std::size_t k = 0; k < n; ++k) a.push_back(start + step * std::int64_t(k));
  return a;
}

json particles(const std::string& path, std::size_t n, io::VtkReal real, unsigned seed) {
  const auto x = test::random_vectors(n, seed), w = test::random_vectors(n, seed + 1);
  const auto u = test::random_vectors(n, seed + 2);
  const auto sigma = test::random_values(n, seed + 3), age = test::random_values(n, seed + 4);
  io::ParticleCloud c;
  c.positions = x;
  c.vorticity = w;
  c.core_size = sigma;
  c.velocity = u;
  c.point_arrays = {{"age_s", 1, age}};
  io::write_particles_vtp(path, c, {real});
  return {{"file", path},
          {"float32", real == io::VtkReal::float32},
          {"points", n},
          {"verts", n},
          {"polys", 0},
          {"coordinates", test::flatten(x)},
          {"point_arrays",
           {array_json("vorticity", 3, test::flatten(w)), array_json("core_size", 1, sigma),
            array_json("velocity", 3, test::flatten(u)), array_json("age_s", 1, age)}},
          {"cell_arrays", json::array()},
          {"vert_cells", {{"connectivity", sequence(n, 0, 1)}, {"offsets", sequence(n, 1, 1)}}}};
}

json panels(const std::string& path, io::VtkReal real) {
  const auto nodes = test::random_vectors(6 * 4, 71);
  const auto quads = io::structured_quads(5, 3);
  const auto mu = test::random_values(15, 72), dp = test::random_values(15, 73);
  const auto normal = test::random_values(45, 74), dz = test::random_values(24, 75);
  io::PanelSurface s;
  s.nodes = nodes;
  s.quads = quads;
  s.doublet_strength = mu;
  s.pressure_jump = dp;
  s.cell_arrays = {{"normal", 3, normal}};
  s.point_arrays = {{"elastic_deflection_m", 1, dz}};
  io::write_panels_vtp(path, s, {real});
  json conn = json::array();
  for (const auto& q : quads) {
    for (std::int64_t v : q) conn.push_back(v);
  }
  return {{"file", path},
          {"float32", real == io::VtkReal::float32},
          {"points", nodes.size()},
          {"verts", 0},
          {"polys", quads.size()},
          {"coordinates", test::flatten(nodes)},
          {"point_arrays", {array_json("elastic_deflection_m", 1, dz)}},
          {"cell_arrays",
           {array_json("doublet_strength", 1, mu), array_json("pressure_jump", 1, dp),
            array_json("normal", 3, normal)}},
          {"poly_cells", {{"connectivity", conn}, {"offsets", sequence(quads.size(), 4, 4)}}}};
}

TEST(VtkConformance, ParticlesAndPanelsReadByVtk) {
  const auto dir = test::scratch_dir();
  json expected;
  expected["vtp"] = {
      particles((dir / "wake64.vtp").string(), 500, io::VtkReal::float64, 61),
      particles((dir / "wake32.vtp").string(), 500, io::VtkReal::float32, 81),
      panels((dir / "blade64.vtp").string(), io::VtkReal::float64),
      panels((dir / "blade32.vtp").string(), io::VtkReal::float32),
  };
  // An empty cloud (first step, before any particle is shed) must be readable too.
  io::write_particles_vtp((dir / "empty.vtp").string(), io::ParticleCloud{});
  expected["vtp"].push_back({{"file", (dir / "empty.vtp").string()},
                             {"float32", false},
                             {"points", 0},
                             {"verts", 0},
                             {"polys", 0},
                             {"coordinates", json::array()},
                             {"point_arrays", json::array()},
                             {"cell_arrays", json::array()}});
  test::check_with_vtk(expected, dir);
}

TEST(VtkConformance, TimeSeriesIndexReadByXmlParserAndVtk) {
  const auto dir = test::scratch_dir();
  std::filesystem::create_directories(dir / "frames");
  io::PvdIndex index((dir / "run.pvd").string());
  json entries = json::array();
  for (int step = 0; step < 3; ++step) {
    const double t = 0.0125 * step / 3.0;  // not a short decimal: the time must round-trip
    const std::string wake = (dir / "frames" / ("wake_" + std::to_string(step) + ".vtp")).string();
    const std::string blade =
        (dir / "frames" / ("blade_" + std::to_string(step) + ".vtp")).string();
    particles(wake, 20 + step, io::VtkReal::float32, 100 + step);
    panels(blade, io::VtkReal::float32);
    index.add(t, wake, 0);
    index.add(t, blade, 1);
    entries.push_back(
        {{"timestep", t}, {"part", 0}, {"file", "frames/wake_" + std::to_string(step) + ".vtp"}});
    entries.push_back(
        {{"timestep", t}, {"part", 1}, {"file", "frames/blade_" + std::to_string(step) + ".vtp"}});
  }
  json expected;
  expected["pvd"] = {{{"file", index.path()}, {"entries", entries}}};
  test::check_with_vtk(expected, dir);
}

}  // namespace
}  // namespace rw
