// The .pvd index after every add(): a complete collection listing exactly the data sets added so
// far, times that read back to the same double, paths relative to the index.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/error.hpp"
#include "common/vtk_writer.hpp"
#include "io_test_support.hpp"
#include "vtp_parser.hpp"

namespace rw {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(PvdIndex, EmptyIndexIsWrittenAtOnce) {
  const auto dir = test::scratch_dir();
  const io::PvdIndex index((dir / "run.pvd").string());
  EXPECT_EQ(index.size(), 0u);
  const std::string text = read_text(dir / "run.pvd");
  const std::string order =
      std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  EXPECT_EQ(text,
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"" +
                order +
                "\">\n"
                "  <Collection>\n"
                "  </Collection>\n"
                "</VTKFile>\n");
}

TEST(PvdIndex, EveryAddLeavesACompleteIndex) {
  const auto dir = test::scratch_dir();
  io::PvdIndex index((dir / "run.pvd").string());
  const double times[] = {0.0, 1.0 / 3.0, 2.0e-5 / 7.0, 12.5};
  for (int k = 0; k < 4; ++k) {
    index.add(times[k], (dir / "wake" / ("w" + std::to_string(k) + ".vtp")).string(), k % 2);
    // The file on disk now, as a crash would leave it.
    const std::string text = read_text(dir / "run.pvd");
    EXPECT_TRUE(text.ends_with("  </Collection>\n</VTKFile>\n")) << text;
    const auto sets = test::xml_elements(text, "DataSet");
    ASSERT_EQ(sets.size(), std::size_t(k + 1));
    for (int j = 0; j <= k; ++j) {
      EXPECT_EQ(std::stod(sets[j].at("timestep")), times[j]);
      EXPECT_EQ(sets[j].at("part"), std::to_string(j % 2));
      EXPECT_EQ(sets[j].at("file"), "wake/w" + std::to_string(j) + ".vtp");
    }
  }
  EXPECT_EQ(index.size(), 4u);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename(), "run.pvd");  // no temporary left behind
  }
}

TEST(PvdIndex, PathsAreRelativeToTheIndex) {
  const auto dir = test::scratch_dir();
  std::filesystem::create_directories(dir / "out");
  io::PvdIndex index((dir / "out" / "run.pvd").string());
  index.add(0.5, (dir / "out" / "blade.vtp").string());
  index.add(0.5, (dir / "elsewhere" / "wake.vtp").string(), 1);
  const auto sets = test::xml_elements(read_text(dir / "out" / "run.pvd"), "DataSet");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].at("file"), "blade.vtp");
  EXPECT_EQ(sets[1].at("file"), "../elsewhere/wake.vtp");
}

// A restart continues the index: data sets before the restart time stay (paths and times as
// written), those after it, which the restarted run writes again, go; no index yet is an empty one;
// a file this writer did not write is an error naming it.
TEST(PvdIndex, ResumeKeepsTheDataSetsBeforeTheRestart) {
  const auto dir = test::scratch_dir();
  {
    io::PvdIndex index((dir / "run.pvd").string());
    for (int k = 0; k < 4; ++k)
      index.add(0.1 * k, (dir / "vtk" / ("w&" + std::to_string(k) + ".vtp")).string(), k % 2);
  }
  io::PvdIndex resumed = io::PvdIndex::resume((dir / "run.pvd").string(), 0.15);
  EXPECT_EQ(resumed.size(), 2u);
  resumed.add(0.2, (dir / "vtk" / "again.vtp").string());
  const auto sets = test::xml_elements(read_text(dir / "run.pvd"), "DataSet");
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[0].at("file"), "vtk/w&0.vtp");  // the parser unescapes, as VTK's does
  EXPECT_EQ(std::stod(sets[1].at("timestep")), 0.1);
  EXPECT_EQ(sets[1].at("part"), "1");
  EXPECT_EQ(sets[2].at("file"), "vtk/again.vtp");
  EXPECT_EQ(io::PvdIndex::resume((dir / "none.pvd").string(), 1.0).size(), 0u);
  { std::ofstream((dir / "other.pvd")) << "<DataSet file=\"x.vtp\" timestep=\"0\"/>\n"; }
  EXPECT_THROW(io::PvdIndex::resume((dir / "other.pvd").string(), 1.0), Error);
}

TEST(PvdIndex, Errors) {
  const auto dir = test::scratch_dir();
  EXPECT_THROW(io::PvdIndex((dir / "missing" / "run.pvd").string()), Error);
  io::PvdIndex index((dir / "run.pvd").string());
  EXPECT_THROW(index.add(std::nan(""), "a.vtp"), Error);
  EXPECT_EQ(index.size(), 0u);
}

}  // namespace
}  // namespace rw
