#pragma once
// Readers of the Caradonna-Tung reference files in cases/reference/caradonna_tung (copied
// unchanged from the project's validation data).
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace rw::panel::testing {

inline std::string reference_dir() {
  return std::string(RW_SOURCE_DIR) + "/cases/reference/caradonna_tung/";
}

// Measured CT by collective (deg), 1250 rpm.
inline std::map<int, double> measured_ct() {
  std::ifstream f(reference_dir() + "thrust_coefficients.csv");
  std::string line;
  std::getline(f, line);  // header
  std::map<int, double> out;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string a, b, c, d;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    std::getline(ss, c, ',');
    std::getline(ss, d, ',');
    if (!a.empty()) out[std::stoi(a)] = std::stod(d);
  }
  return out;
}

// Section CL printed in Table 17 (8 deg, 1250 rpm), from the comment line of the table's CSV:
// "... Section CL printed in the table: r/R 0.50: .2345, 0.68: .2815, ...".
inline std::map<double, double> measured_section_cl() {
  std::ifstream f(reference_dir() + "caradonna_tung_table17_theta8_1250rpm_M0439.csv");
  std::string line, text;
  while (std::getline(f, line))
    if (line.find("Section CL printed") != std::string::npos) text = line.substr(line.find("r/R"));
  std::map<double, double> out;
  const std::regex pair(R"(([0-9]*\.[0-9]+):\s*([0-9]*\.[0-9]+))");
  for (std::sregex_iterator it(text.begin(), text.end(), pair), end; it != end; ++it)
    out[std::stod((*it)[1])] = std::stod((*it)[2]);
  return out;
}

}  // namespace rw::panel::testing
