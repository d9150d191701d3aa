#pragma once
// A scratch folder of this test process's own, removed when the process ends. Fixed names under
// the temporary folder let two test runs at once (two checkouts on one machine, or CTest running
// cases in parallel) delete and rewrite each other's files mid-test.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace rw::test {

inline const std::filesystem::path& scratch_root() {
  struct Root {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("rotorwake_tests_" + std::to_string(::getpid()));
    Root() { std::filesystem::create_directories(dir); }
    ~Root() {
      std::error_code ignored;  // cleanup at exit must not throw
      std::filesystem::remove_all(dir, ignored);
    }
  };
  static const Root root;
  return root.dir;
}

}  // namespace rw::test
