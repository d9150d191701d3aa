#pragma once
// Runs one of the project's matplotlib helpers (scripts/<name>) on an output folder. Plots are a
// convenience beside the CSV files: a missing script or interpreter is reported and skipped, never
// fatal. Debian's interpreter is the default because the project installs matplotlib for it.
#include <filesystem>
#include <string>

namespace rw {

// Returns true when the script ran and succeeded; prints why not otherwise.
bool run_plot_script(const std::string& script_name, const std::filesystem::path& dir,
                     const std::string& python = "/usr/bin/python3");

}  // namespace rw
