#pragma once
// Runs the physics of a validated case into its output folder; returns the summary status.
#include <string>

#include "common/backend.hpp"
#include "common/case_reader.hpp"
#include "common/run_directory.hpp"

namespace rw::app {
std::string solve(const LoadedCase& lc, Backend backend, RunDirectory& dir);
}
