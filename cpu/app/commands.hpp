#pragma once
// Subcommands of the rotorwake program. Each returns the process exit status.
#include <string>
#include <vector>

namespace rw::app {

struct RunOptions {
  std::string case_file;
  std::string out_dir;  // empty: out/<case name>
  std::string backend = "auto";
  std::vector<std::string> overrides;
  std::string restart;  // checkpoint file to continue from
};

int run_command(const RunOptions& options);
int noise_command(const std::string& job_file, const std::string& out_dir);
int check_command(const std::string& case_file, const std::vector<std::string>& overrides);
std::string version_text();

}  // namespace rw::app
