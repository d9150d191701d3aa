#pragma once
// CSV output of per-step results (section loads, hub loads, observer signals) for plotting and
// post-processing. The header line names each quantity with its SI unit, e.g.
// "azimuth_deg,blade,r_over_R,dL_dr_N_per_m". Values are written in the shortest form that reads
// back to the same double (at least as precise as %.17g), so no digits are lost.
//
// Flush policy: every append_row / append_rows call ends with a flush to the operating system, so
// a crash or a kill loses no row already appended. Rows are per time step, so the cost is one
// write per step at most.
#include <cstdio>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace rw::io {

class CsvWriter {
 public:
  // Creates (truncates) `path` and writes the header line. Column names must be non-empty, unique
  // and free of commas, quotes and line breaks (so no quoting is ever needed). rw::Error otherwise
  // or when the file cannot be created.
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;

  // One row: exactly one value per column.
  void append_row(std::span<const double> values);
  void append_row(std::initializer_list<double> values) {
    append_row(std::span<const double>(values.begin(), values.size()));
  }
  // Several rows, row after row (values.size() a multiple of the column count), one flush.
  void append_rows(std::span<const double> values);

  const std::string& path() const { return m_path; }
  const std::vector<std::string>& columns() const { return m_columns; }
  std::size_t rows() const { return m_rows; }

 private:
  void write_row(const double* values);
  void flush();

  std::string m_path;
  std::vector<std::string> m_columns;
  std::FILE* m_file = nullptr;
  std::size_t m_rows = 0;
  std::string m_line;  // reused line buffer
};

}  // namespace rw::io
