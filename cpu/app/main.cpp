// rotorwake: time-domain aeroelastic and aeroacoustic simulation of helicopter rotors.
// Exit status: 0 success, 1 a run failed (message printed), 2 bad command line or input.
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.hpp"
#include "common/error.hpp"

int main(int argc, char** argv) {
  using namespace rw::app;
  CLI::App app{"rotorwake: aeroelastic response and noise of helicopter rotors in the time domain"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print the revision, build type, backends and CUDA device");

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a case and write its results into a folder");
  run_cmd->add_option("case", run.case_file, "Case file (YAML)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "Output folder (default: out/<case name>)");
  run_cmd->add_option("--backend", run.backend, "Compute backend for the aerodynamic kernels")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  run_cmd->add_option("--set", run.overrides, "Override a case value: key.path=value (repeatable)");
  run_cmd->add_option("--restart", run.restart,
                      "Continue an elastic run from its checkpoint (copy checkpoint.rwcp first)")
      ->check(CLI::ExistingFile);

  std::string check_file;
  std::vector<std::string> check_overrides;
  CLI::App* check_cmd = app.add_subcommand("check", "Validate a case and print it with all defaults");
  check_cmd->add_option("case", check_file, "Case file (YAML)")->required()->check(CLI::ExistingFile);
  check_cmd->add_option("--set", check_overrides, "Override a case value: key.path=value");

  std::string noise_file, noise_out = "out/noise";
  CLI::App* noise_cmd = app.add_subcommand(
      "noise", "Ffowcs Williams-Hawkings noise of a recorded or compact-line source (noise job YAML)");
  noise_cmd->add_option("job", noise_file, "Noise job file (YAML)")->required()->check(CLI::ExistingFile);
  noise_cmd->add_option("--out", noise_out, "Output folder (default: out/noise)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (show_version) {
      std::cout << version_text();
      return 0;
    }
    if (*run_cmd) return run_command(run);
    if (*check_cmd) return check_command(check_file, check_overrides);
    if (*noise_cmd) return noise_command(noise_file, noise_out);
    std::cout << app.help();
    return 0;
  } catch (const rw::InputError& e) {
    std::cerr << "rotorwake: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rotorwake: " << e.what() << "\n";
    return 1;
  }
}
