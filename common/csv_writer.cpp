#include "common/csv_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <set>
#include <utility>

#include "common/error.hpp"

namespace rw::io {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : m_path(path), m_columns(std::move(columns)) {
  if (m_columns.empty()) throw Error(m_path + ": a CSV file needs at least one column");
  std::set<std::string> seen;
  for (const std::string& c : m_columns) {
    if (c.empty()) throw Error(m_path + ": empty CSV column name");
    if (c.find_first_of(",\"\r\n") != std::string::npos) {
      throw Error(m_path + ": CSV column name '" + c + "' holds a comma, quote or line break");
    }
    if (!seen.insert(c).second) throw Error(m_path + ": CSV column '" + c + "' given twice");
  }
  m_file = std::fopen(m_path.c_str(), "w");
  if (!m_file) throw Error(m_path + ": cannot create: " + std::strerror(errno));
  std::string header;
  for (std::size_t k = 0; k < m_columns.size(); ++k) {
    if (k > 0) header += ',';
    header += m_columns[k];
  }
  header += '\n';
  if (std::fputs(header.c_str(), m_file) < 0) {
    const int err = errno;
    std::fclose(m_file);
    m_file = nullptr;
    throw Error(m_path + ": write failed: " + std::strerror(err));
  }
  flush();
}

CsvWriter::~CsvWriter() {
  if (m_file) std::fclose(m_file);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : m_path(std::move(other.m_path)),
      m_columns(std::move(other.m_columns)),
      m_file(std::exchange(other.m_file, nullptr)),
      m_rows(other.m_rows) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (m_file) std::fclose(m_file);
    m_path = std::move(other.m_path);
    m_columns = std::move(other.m_columns);
    m_file = std::exchange(other.m_file, nullptr);
    m_rows = other.m_rows;
  }
  return *this;
}

void CsvWriter::append_row(std::span<const double> values) {
  if (values.size() != m_columns.size()) {
    throw Error(m_path + ": row of " + std::to_string(values.size()) + " values for " +
                std::to_string(m_columns.size()) + " columns");
  }
  write_row(values.data());
  flush();
}

void CsvWriter::append_rows(std::span<const double> values) {
  const std::size_t n = m_columns.size();
  if (values.size() % n != 0) {
    throw Error(m_path + ": " + std::to_string(values.size()) + " values are not whole rows of " +
                std::to_string(n) + " columns");
  }
  for (std::size_t first = 0; first < values.size(); first += n) write_row(values.data() + first);
  flush();
}

void CsvWriter::write_row(const double* values) {
  if (!m_file) throw Error(m_path + ": CSV writer was moved from");
  m_line.clear();
  char buf[32];
  for (std::size_t k = 0; k < m_columns.size(); ++k) {
    if (k > 0) m_line += ',';
    // Shortest representation that parses back to the same double.
    const auto res = std::to_chars(buf, buf + sizeof buf, values[k]);
    m_line.append(buf, res.ptr);
  }
  m_line += '\n';
  if (std::fwrite(m_line.data(), 1, m_line.size(), m_file) != m_line.size()) {
    throw Error(m_path + ": write failed: " + std::strerror(errno));
  }
  ++m_rows;
}

void CsvWriter::flush() {
  if (std::fflush(m_file) != 0) throw Error(m_path + ": write failed: " + std::strerror(errno));
}

}  // namespace rw::io
