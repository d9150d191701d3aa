#include "common/run_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "tests/scratch_dir.hpp"

namespace rw {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RunDirectory, SummaryIsRewrittenWithStatusAndNoPartialFilesRemain) {
  const auto dir = test::scratch_root() / "run_dir";
  std::filesystem::remove_all(dir);
  RunDirectory run(dir);
  run.summary()["case"] = "x";
  run.write_summary("running");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "summary.json"))["status"], "running");
  run.summary()["CT"] = 0.0046;
  run.write_summary("completed");
  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_DOUBLE_EQ(j["CT"].get<double>(), 0.0046);
  EXPECT_GE(j["wall_time_s"].get<double>(), 0.0);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  run.log("hello", false);
  EXPECT_NE(slurp(dir / "rotorwake.log").find("hello"), std::string::npos);
}

TEST(RunDirectory, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(RunDirectory("/proc/rotorwake_cannot_be_here"), InputError);
}

}  // namespace
}  // namespace rw
