#include <iostream>

#include "commands.hpp"
#include "common/case_reader.hpp"

namespace rw::app {

int check_command(const std::string& case_file, const std::vector<std::string>& overrides) {
  const LoadedCase lc = read_case(case_file, overrides);
  std::cout << lc.resolved_yaml();
  std::cerr << case_file << ": valid case '" << lc.data.name << "'\n";
  return 0;
}

}  // namespace rw::app
