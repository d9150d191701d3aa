#include <iostream>

#include "commands.hpp"
#include "cpu/acoustics/noise_job.hpp"

namespace rw::app {

int noise_command(const std::string& job_file, const std::string& out_dir) {
  const int status = acoustics::run_noise_job(job_file, out_dir);
  if (status == 0) std::cerr << "noise results written to " << out_dir << "\n";
  return status;
}

}  // namespace rw::app
