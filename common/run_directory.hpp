#pragma once
// The output folder of one run: atomic file writes, a log, and summary.json kept current so a run
// that stops early still leaves what it had computed.
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace rw {

class RunDirectory {
 public:
  // Creates the folder (and parents); InputError if it cannot be created or written.
  explicit RunDirectory(std::filesystem::path dir);

  const std::filesystem::path& path() const { return m_dir; }
  std::filesystem::path file(const std::string& name) const { return m_dir / name; }

  // Writes through a temporary name and renames, so readers never see half a file.
  void write_text(const std::string& name, const std::string& content) const;

  // One line to rotorwake.log (with elapsed wall time) and, if echo, to stderr.
  void log(const std::string& line, bool echo = true);

  nlohmann::json& summary() { return m_summary; }
  // Rewrites summary.json with the wall time so far; status: running, completed or failed.
  void write_summary(const std::string& status);
  double elapsed_seconds() const;

 private:
  std::filesystem::path m_dir;
  std::ofstream m_log;
  nlohmann::json m_summary;
  std::chrono::steady_clock::time_point m_start;
};

// Writes `content` to `path` atomically (temporary file in the same folder, then rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace rw
