#pragma once
// Runs the physics of a validated case into its output folder; returns the summary status.
#include <filesystem>
#include <string>

#include "common/backend.hpp"
#include "common/case_reader.hpp"
#include "common/run_directory.hpp"

namespace rw::app {
// restart_from: a checkpoint of an earlier run of the same case (elastic runs), or empty.
std::string solve(const LoadedCase& lc, Backend backend, RunDirectory& dir,
                  const std::filesystem::path& restart_from = {});
}
