#include "run_directory.hpp"

#include <cstdio>
#include <iostream>

#include "error.hpp"

namespace rw {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.string() + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(tmp.string() + ": cannot open for writing");
    out << content;
    out.flush();
    if (!out) throw Error(tmp.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(path.string() + ": cannot rename the finished file into place: " + ec.message());
}

RunDirectory::RunDirectory(std::filesystem::path dir)
    : m_dir(std::move(dir)), m_start(std::chrono::steady_clock::now()) {
  std::error_code ec;
  std::filesystem::create_directories(m_dir, ec);
  if (ec || !std::filesystem::is_directory(m_dir))
    throw InputError("--out " + m_dir.string() + ": cannot create the output folder" +
                     (ec ? ": " + ec.message() : ""));
  m_log.open(m_dir / "rotorwake.log", std::ios::app);
  if (!m_log) throw InputError("--out " + m_dir.string() + ": the folder is not writable");
}

double RunDirectory::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

void RunDirectory::write_text(const std::string& name, const std::string& content) const {
  write_file_atomically(m_dir / name, content);
}

void RunDirectory::log(const std::string& line, bool echo) {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.2f s] ", elapsed_seconds());
  m_log << stamp << line << '\n';
  m_log.flush();
  if (echo) std::cerr << line << '\n';
}

void RunDirectory::write_summary(const std::string& status) {
  m_summary["status"] = status;
  m_summary["wall_time_s"] = elapsed_seconds();
  write_text("summary.json", m_summary.dump(2) + "\n");
}

}  // namespace rw
