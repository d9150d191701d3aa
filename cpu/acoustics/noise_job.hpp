#pragma once
// `rotorwake noise JOB.yaml --out DIR`: a self-contained noise prediction from a compact-line
// load file or a rigid NACA blade (thickness), for observer groups (points, lines, planes,
// spheres). Writes per group: histories/, spectra.csv, bpf_harmonics.csv, levels.csv,
// observers.json, plots; and summary.json plus noise.resolved.yaml (every key with its default) in
// DIR.
#include <string>
#include <vector>

#include "cpu/acoustics/noise_output.hpp"

namespace rw::acoustics {

// Returns 0 on success; bad input raises rw::InputError naming file:line:col and key.
int run_noise_job(const std::string& yaml_path, const std::string& out_dir);

// The same, returning the headline levels of every observer group (for tests and the CLI).
std::vector<NoiseSummary> run_noise_job_summary(const std::string& yaml_path,
                                                const std::string& out_dir);

}  // namespace rw::acoustics
