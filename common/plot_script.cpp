#include "plot_script.hpp"

#include <cstdlib>
#include <iostream>

namespace rw {

bool run_plot_script(const std::string& script_name, const std::filesystem::path& dir,
                     const std::string& python) {
  const std::filesystem::path script = std::filesystem::path(RW_SCRIPTS_DIR) / script_name;
  if (!std::filesystem::exists(script)) {
    std::cerr << "plots skipped: " << script.string() << " not found\n";
    return false;
  }
  const std::string cmd = "\"" + python + "\" \"" + script.string() + "\" \"" + dir.string() + "\"";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "plots skipped: '" << cmd << "' returned " << rc << "\n";
    return false;
  }
  return true;
}

}  // namespace rw
