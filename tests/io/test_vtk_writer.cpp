// Round trip of the .vtp writers through an independent parser of the file layout: counts, array
// names, component counts and values (bit for bit in Float64, the float rounding of the input in
// Float32), cell connectivity, and the atomic-write behaviour.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "common/vtk_writer.hpp"
#include "io_test_support.hpp"
#include "vtp_parser.hpp"

namespace rw {
namespace {

using io::PanelSurface;
using io::ParticleCloud;
using io::VtkArray;
using io::VtkOptions;
using io::VtkReal;
using test::flatten;
using test::random_values;
using test::random_vectors;

void expect_values(const test::ParsedArray& a, const std::vector<double>& expected, VtkReal real) {
  ASSERT_EQ(a.reals.size(), expected.size()) << a.name;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const double want = real == VtkReal::float32 ? double(float(expected[k])) : expected[k];
    ASSERT_EQ(a.reals[k], want) << a.name << "[" << k << "]";
  }
}

class ParticleRoundTrip : public ::testing::TestWithParam<VtkReal> {};

TEST_P(ParticleRoundTrip, CountsNamesAndValues) {
  const VtkReal real = GetParam();
  const std::size_t n = 1000;
  const auto x = random_vectors(n, 1), w = random_vectors(n, 2), u = random_vectors(n, 3);
  const auto sigma = random_values(n, 4), age = random_values(n, 5);
  const auto grad = random_values(9 * n, 6);
  ParticleCloud cloud;
  cloud.positions = x;
  cloud.vorticity = w;
  cloud.core_size = sigma;
  cloud.velocity = u;
  cloud.point_arrays = {{"age_s", 1, age}, {"velocity_gradient_1_per_s", 9, grad}};
  const std::string path = (test::scratch_dir() / "wake.vtp").string();
  io::write_particles_vtp(path, cloud, VtkOptions{real});

  const test::ParsedVtp f = test::parse_vtp(path);
  EXPECT_EQ(f.file_attributes.at("type"), "PolyData");
  EXPECT_EQ(f.piece_attributes.at("NumberOfPoints"), "1000");
  EXPECT_EQ(f.piece_attributes.at("NumberOfVerts"), "1000");
  EXPECT_EQ(f.piece_attributes.at("NumberOfPolys"), "0");
  const auto& pd = f.sections.at("PointData");
  ASSERT_EQ(pd.size(), 5u);
  const char* names[] = {"vorticity", "core_size", "velocity", "age_s",
                         "velocity_gradient_1_per_s"};
  const int components[] = {3, 1, 3, 1, 9};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(pd[k].name, names[k]);
    EXPECT_EQ(pd[k].components, components[k]);
    EXPECT_EQ(pd[k].type, real == VtkReal::float32 ? "Float32" : "Float64");
  }
  expect_values(f.array("PointData", "vorticity"), flatten(w), real);
  expect_values(f.array("PointData", "core_size"), sigma, real);
  expect_values(f.array("PointData", "velocity"), flatten(u), real);
  expect_values(f.array("PointData", "age_s"), age, real);
  expect_values(f.array("PointData", "velocity_gradient_1_per_s"), grad, real);
  expect_values(f.array("Points", "Points"), flatten(x), real);
  EXPECT_EQ(f.array("Points", "Points").components, 3);
  const auto& conn = f.array("Verts", "connectivity").ints;
  const auto& offs = f.array("Verts", "offsets").ints;
  ASSERT_EQ(conn.size(), n);
  ASSERT_EQ(offs.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(conn[i], std::int64_t(i));
    ASSERT_EQ(offs[i], std::int64_t(i + 1));
  }
  EXPECT_EQ(f.sections.count("CellData"), 1u);
  EXPECT_TRUE(f.sections.at("CellData").empty());
  EXPECT_EQ(f.sections.count("Polys"), 0u);
}

INSTANTIATE_TEST_SUITE_P(Precision, ParticleRoundTrip,
                         ::testing::Values(VtkReal::float64, VtkReal::float32));

TEST(VtkWriter, ParticlesLargerThanOneWriteChunk) {
  // 10000 particles = 30000 coordinates, several conversion chunks.
  const std::size_t n = 10000;
  const auto x = random_vectors(n, 11);
  ParticleCloud cloud;
  cloud.positions = x;
  const std::string path = (test::scratch_dir() / "big.vtp").string();
  io::write_particles_vtp(path, cloud);
  const test::ParsedVtp f = test::parse_vtp(path);
  expect_values(f.array("Points", "Points"), flatten(x), VtkReal::float64);
  EXPECT_TRUE(f.sections.at("PointData").empty());
  EXPECT_EQ(f.array("Verts", "offsets").ints.back(), std::int64_t(n));
}

TEST(VtkWriter, StructuredQuadsByHand) {
  // 2 x 1 panels on a 3 x 2 node grid: nodes 0 1 2 (first spanwise row), 3 4 5 (second).
  const auto q = io::structured_quads(2, 1);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0], (std::array<std::int64_t, 4>{0, 1, 4, 3}));
  EXPECT_EQ(q[1], (std::array<std::int64_t, 4>{1, 2, 5, 4}));
  // 1 x 2 panels with the grid starting at node 10: rows 10 11, 12 13, 14 15.
  const auto r = io::structured_quads(1, 2, 10);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], (std::array<std::int64_t, 4>{10, 11, 13, 12}));
  EXPECT_EQ(r[1], (std::array<std::int64_t, 4>{12, 13, 15, 14}));
  EXPECT_THROW(io::structured_quads(0, 3), Error);
}

TEST(VtkWriter, PanelRoundTrip) {
  // 4 chordwise x 3 spanwise panels on a 5 x 4 node grid.
  const auto nodes = random_vectors(20, 21);
  const std::vector<std::array<std::int64_t, 4>> quads = io::structured_quads(4, 3);
  const auto mu = random_values(12, 22), dp = random_values(12, 23), cp = random_values(12, 24);
  const auto normal = random_values(36, 25), dz = random_values(20, 26);
  PanelSurface s;
  s.nodes = nodes;
  s.quads = quads;
  s.doublet_strength = mu;
  s.pressure_jump = dp;
  s.cell_arrays = {{"cp", 1, cp}, {"normal", 3, normal}};
  s.point_arrays = {{"elastic_deflection_m", 1, dz}};
  const std::string path = (test::scratch_dir() / "blade.vtp").string();
  io::write_panels_vtp(path, s);

  const test::ParsedVtp f = test::parse_vtp(path);
  EXPECT_EQ(f.piece_attributes.at("NumberOfPoints"), "20");
  EXPECT_EQ(f.piece_attributes.at("NumberOfPolys"), "12");
  EXPECT_EQ(f.piece_attributes.at("NumberOfVerts"), "0");
  const auto& cd = f.sections.at("CellData");
  ASSERT_EQ(cd.size(), 4u);
  EXPECT_EQ(cd[0].name, "doublet_strength");
  EXPECT_EQ(cd[1].name, "pressure_jump");
  EXPECT_EQ(cd[2].name, "cp");
  EXPECT_EQ(cd[3].name, "normal");
  EXPECT_EQ(cd[3].components, 3);
  expect_values(cd[0], mu, VtkReal::float64);
  expect_values(cd[1], dp, VtkReal::float64);
  expect_values(cd[2], cp, VtkReal::float64);
  expect_values(cd[3], normal, VtkReal::float64);
  expect_values(f.array("PointData", "elastic_deflection_m"), dz, VtkReal::float64);
  expect_values(f.array("Points", "Points"), flatten(nodes), VtkReal::float64);
  const auto& conn = f.array("Polys", "connectivity").ints;
  const auto& offs = f.array("Polys", "offsets").ints;
  ASSERT_EQ(conn.size(), 48u);
  ASSERT_EQ(offs.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(offs[k], std::int64_t(4 * (k + 1)));
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(conn[4 * k + c], quads[k][c]);
  }
  // Panel (i=1, j=2) of the 5-node-wide grid: nodes 11, 12, 17, 16.
  EXPECT_EQ(conn[4 * 9 + 0], 11);
  EXPECT_EQ(conn[4 * 9 + 2], 17);
  EXPECT_EQ(f.sections.count("Verts"), 0u);
}

TEST(VtkWriter, ArrayNamesAreEscaped) {
  const auto x = random_vectors(2, 31);
  const std::vector<double> v = {1.0, 2.0};
  ParticleCloud cloud;
  cloud.positions = x;
  cloud.point_arrays = {{"a<b & \"c\"", 1, v}};
  const std::string path = (test::scratch_dir() / "names.vtp").string();
  io::write_particles_vtp(path, cloud);
  const test::ParsedVtp f = test::parse_vtp(path);
  EXPECT_EQ(f.sections.at("PointData").at(0).name, "a<b & \"c\"");
}

TEST(VtkWriter, InconsistentInputIsRejected) {
  const auto x = random_vectors(3, 41);
  const auto w = random_vectors(2, 42);
  const std::vector<double> v3 = {1, 2, 3}, v4 = {1, 2, 3, 4};
  const std::string path = (test::scratch_dir() / "bad.vtp").string();
  {
    ParticleCloud c;
    c.positions = x;
    c.vorticity = w;  // 2 for 3 particles
    EXPECT_THROW(io::write_particles_vtp(path, c), Error);
  }
  {
    ParticleCloud c;
    c.positions = x;
    c.point_arrays = {{"q", 3, v4}};  // 4 values are not 3 tuples of 3
    EXPECT_THROW(io::write_particles_vtp(path, c), Error);
    c.point_arrays = {{"q", 0, v3}};
    EXPECT_THROW(io::write_particles_vtp(path, c), Error);
    c.point_arrays = {{"", 1, v3}};
    EXPECT_THROW(io::write_particles_vtp(path, c), Error);
    c.point_arrays = {{"q", 1, v3}, {"q", 1, v3}};
    EXPECT_THROW(io::write_particles_vtp(path, c), Error);
    c.core_size = v3;
    c.point_arrays = {{"core_size", 1, v3}};  // clashes with the built-in array
    EXPECT_THROW(io::write_particles_vtp(path, c), Error);
  }
  {
    const auto nodes = random_vectors(4, 43);
    const std::vector<std::array<std::int64_t, 4>> quads = {{0, 1, 2, 4}};
    PanelSurface s;
    s.nodes = nodes;
    s.quads = quads;  // node 4 of 4 nodes
    EXPECT_THROW(io::write_panels_vtp(path, s), Error);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(VtkWriter, WritesAtomically) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "wake.vtp").string();
  const auto x1 = random_vectors(5, 51), x2 = random_vectors(7, 52);
  ParticleCloud c;
  c.positions = x1;
  io::write_particles_vtp(path, c);
  c.positions = x2;
  io::write_particles_vtp(path, c);  // replaces the first file
  EXPECT_EQ(test::parse_vtp(path).piece_attributes.at("NumberOfPoints"), "7");
  // Nothing but the file itself is left in the directory.
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "wake.vtp");
  }
  EXPECT_EQ(entries, 1u);
  // A directory that does not exist: rw::Error naming the file, nothing written.
  const std::string missing = (dir / "no_such_dir" / "wake.vtp").string();
  try {
    io::write_particles_vtp(missing, c);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
  }
}

TEST(VtkWriter, EmptyCloud) {
  ParticleCloud c;
  const std::string path = (test::scratch_dir() / "empty.vtp").string();
  io::write_particles_vtp(path, c);
  const test::ParsedVtp f = test::parse_vtp(path);
  EXPECT_EQ(f.piece_attributes.at("NumberOfPoints"), "0");
  EXPECT_TRUE(f.array("Points", "Points").reals.empty());
}

}  // namespace
}  // namespace rw
