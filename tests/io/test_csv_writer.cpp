// CSV writer: header line, values that parse back to the same doubles, a flush after every append
// (checked by reading the file while the writer is open, and after the writing process aborts),
// and errors for malformed use.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/csv_writer.hpp"
#include "common/error.hpp"
#include "io_test_support.hpp"

namespace rw {
namespace {

std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<double> parse_row(const std::string& line) {
  std::vector<double> out;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');)
    out.push_back(std::strtod(field.c_str(), nullptr));
  return out;
}

const std::vector<std::string> columns = {"azimuth_deg", "blade", "r_over_R", "dL_dr_N_per_m"};

TEST(CsvWriter, HeaderAndExactValues) {
  const auto dir = test::scratch_dir();
  const auto path = dir / "loads.csv";
  std::vector<double> values = test::random_values(400, 91);
  values.insert(values.end(),
                {1.0 / 3.0, 3.141592653589793, 1e-300, -2.5e300, 0.0, 4.0,
                 std::numeric_limits<double>::denorm_min(), std::nextafter(1.0, 2.0)});
  {
    io::CsvWriter csv(path.string(), columns);
    csv.append_rows(values);
    EXPECT_EQ(csv.rows(), values.size() / 4);
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 1 + values.size() / 4);
  EXPECT_EQ(lines[0], "azimuth_deg,blade,r_over_R,dL_dr_N_per_m");
  for (std::size_t r = 0; r + 1 < lines.size(); ++r) {
    const auto row = parse_row(lines[r + 1]);
    ASSERT_EQ(row.size(), 4u) << lines[r + 1];
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(row[c], values[4 * r + c]) << lines[r + 1];
  }
  // Integers stay integers: the last rows hold 0 and 4 as written.
  EXPECT_EQ(
      lines.back(), "0,4," + [] {
        char b[32];
        auto r = std::to_chars(b, b + 32, std::numeric_limits<double>::denorm_min());
        return std::string(b, r.ptr);
      }() + ",1.0000000000000002");
}

TEST(CsvWriter, EveryRowIsOnDiskOnceAppended) {
  const auto path = test::scratch_dir() / "hub.csv";
  io::CsvWriter csv(path.string(), {"time_s", "thrust_N"});
  EXPECT_EQ(read_lines(path).size(), 1u);  // the header is flushed at once
  for (int k = 1; k <= 5; ++k) {
    csv.append_row({0.001 * k, 100.0 + k});
    const auto lines = read_lines(path);  // read by another stream while the writer is open
    ASSERT_EQ(lines.size(), std::size_t(1 + k));
    EXPECT_EQ(parse_row(lines.back())[1], 100.0 + k);
  }
  csv.append_row({std::nan(""), -std::numeric_limits<double>::infinity()});
  const auto row = parse_row(read_lines(path).back());
  EXPECT_TRUE(std::isnan(row[0]));
  EXPECT_EQ(row[1], -std::numeric_limits<double>::infinity());
}

TEST(CsvWriterDeathTest, RowsSurviveAnAbortedProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto path = test::scratch_dir() / "crash.csv";
  // The child writes three rows and aborts: no destructor, no stdio clean-up runs.
  EXPECT_DEATH(
      {
        io::CsvWriter csv(path.string(), {"step", "value"});
        for (int k = 0; k < 3; ++k) csv.append_row({double(k), 0.5 * k});
        std::abort();
      },
      "");
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "step,value");
  EXPECT_EQ(lines[3], "2,1");
}

TEST(CsvWriter, Errors) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "bad.csv").string();
  EXPECT_THROW(io::CsvWriter(path, {}), Error);
  EXPECT_THROW(io::CsvWriter(path, {"a", ""}), Error);
  EXPECT_THROW(io::CsvWriter(path, {"a,b"}), Error);
  EXPECT_THROW(io::CsvWriter(path, {"a\""}), Error);
  EXPECT_THROW(io::CsvWriter(path, {"a", "a"}), Error);
  try {
    io::CsvWriter((dir / "missing" / "x.csv").string(), {"a"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "missing" / "x.csv").string() + ": ", 0), 0u);
  }
  io::CsvWriter csv(path, {"a", "b"});
  EXPECT_THROW(csv.append_row({1.0}), Error);
  EXPECT_THROW(csv.append_rows(std::vector<double>{1.0, 2.0, 3.0}), Error);
  EXPECT_EQ(csv.rows(), 0u);
  io::CsvWriter moved = std::move(csv);
  moved.append_row({1.0, 2.0});
  EXPECT_EQ(read_lines(path).size(), 2u);
}

}  // namespace
}  // namespace rw
