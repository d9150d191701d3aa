#pragma once
// Runs tests/io/check_with_vtk.py (VTK's own reader through Debian's python3-vtk9) on files the
// writers produced, with the expectations in a JSON file. Skips the calling test without VTK.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace rw::test {

// Debian's interpreter: the python3 first on PATH may lack Debian's packages.
inline constexpr const char* debian_python = "/usr/bin/python3";
inline constexpr int skip_status = 77;

// Runs the check; returns normally on success, records a failure or skips otherwise.
inline void check_with_vtk(const nlohmann::json& expected, const std::filesystem::path& dir) {
  if (!std::filesystem::exists(debian_python)) GTEST_SKIP() << debian_python << " not found";
  const std::filesystem::path json = dir / "expected.json";
  const std::filesystem::path log = dir / "vtk_check.log";
  std::ofstream(json) << expected.dump();
  const std::string script = std::string(RW_SOURCE_DIR) + "/tests/io/check_with_vtk.py";
  const std::string command = std::string(debian_python) + " '" + script + "' '" + json.string() +
                              "' > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  if (WEXITSTATUS(status) == skip_status) GTEST_SKIP() << output;
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
}

}  // namespace rw::test
