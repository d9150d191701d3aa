// Malformed C81 tables: each kind of defect gives an rw::InputError naming file, line and column,
// what was expected and what was found. Every case mutates one line of a valid table, so a message
// can only come from the defect put there.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/c81_reader.hpp"
#include "common/error.hpp"

namespace rw {
namespace {

std::string header(std::string title, const std::string& counts) {
  title.resize(30, ' ');
  return title + counts;
}

// Line numbers in the comments are 1-based, as in the messages.
std::vector<std::string> valid_table() {
  return {
      header("ERRORS", " 2 3 2 3 2 3"),  // 1
      "       0.0    0.5",               // 2  CL Mach numbers
      "-10.   -0.8   -0.9",              // 3
      "0.     0.0    0.0",               // 4
      "10.    0.8    0.9",               // 5
      "       0.0    0.5",               // 6  CD Mach numbers
      "-10.   0.02   0.03",              // 7
      "0.     0.01   0.02",              // 8
      "10.    0.02   0.03",              // 9
      "       0.0    0.5",               // 10 CM Mach numbers
      "-10.   0.01   0.02",              // 11
      "0.     0.0    0.0",               // 12
      "10.    -0.01  -0.02",             // 13
  };
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// The message of the InputError that parsing raises ("" when it parses).
std::string error_of(const std::vector<std::string>& lines) {
  std::istringstream in(join(lines));
  try {
    parse_c81(in, "errors.c81");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(C81Errors, BaseTableIsValid) { EXPECT_EQ(error_of(valid_table()), ""); }

TEST(C81Errors, BadNumber) {
  auto t = valid_table();
  t[3] = "0.     0.0    0.0x0";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:4:15: ");
  EXPECT_HAS(e, "CL row 2 of 3");
  EXPECT_HAS(e, "expected a number in columns 15-19, found '0.0x0'");
}

TEST(C81Errors, TwoDecimalPointsInAField) {
  auto t = valid_table();
  t[7] = "0.     0.01   0.0.2";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:8:15: ");
  EXPECT_HAS(e, "CD row 2 of 3: expected a number");
  EXPECT_HAS(e, "found '0.0.2'");
}

TEST(C81Errors, AlphaNotIncreasing) {
  auto t = valid_table();
  t[4] = "-5.    0.8    0.9";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:5:1: ");
  EXPECT_HAS(e, "CL angles of attack must increase: found -5 deg after 0 deg (line 4)");
}

TEST(C81Errors, MachNotIncreasing) {
  auto t = valid_table();
  t[5] = "       0.5    0.5";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:6:15: ");
  EXPECT_HAS(e, "CD Mach numbers must increase: found 0.5 after 0.5");
}

TEST(C81Errors, NegativeMach) {
  auto t = valid_table();
  t[9] = "       -0.1   0.5";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:10:8: ");
  EXPECT_HAS(e, "CM Mach numbers: expected a value >= 0, found -0.1");
}

TEST(C81Errors, TruncatedBlock) {
  auto t = valid_table();
  t.resize(11);
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:11:1: the file ends after this line");
  EXPECT_HAS(e, "CM block: 1 of the 3 alpha rows that the header (line 1, columns 41-42)");
}

TEST(C81Errors, RowWithTooFewValues) {
  auto t = valid_table();
  t[7] = "0.     0.01";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:8:12: ");
  EXPECT_HAS(e,
             "CD row for alpha 0 deg: found 1 coefficients, the header (line 1, columns 35-36) "
             "announces 2 Mach numbers");
}

TEST(C81Errors, RowWithTooManyValues) {
  auto t = valid_table();
  t[7] = "0.     0.01   0.02   0.03";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:8:22: ");
  EXPECT_HAS(e, "CD row for alpha 0 deg: more coefficients than the header");
  EXPECT_HAS(e, "(2 Mach numbers): found 3");
}

TEST(C81Errors, HeaderAnnouncesMoreRowsThanTheBlockHas) {
  auto t = valid_table();
  t[0] = header("ERRORS", " 2 4 2 3 2 3");
  const std::string e = error_of(t);
  // Row 4 would be the CD block's Mach line, whose alpha columns are blank.
  EXPECT_HAS(e,
             "errors.c81:6:1: expected CL row 4 of 4 (alpha in columns 1-7), found a line "
             "with columns 1-7 blank");
}

TEST(C81Errors, MachLineShorterThanTheHeaderCount) {
  auto t = valid_table();
  t[1] = "       0.0";
  const std::string e = error_of(t);
  EXPECT_HAS(e,
             "errors.c81:2:1: CL Mach numbers: found 1, the header (line 1, columns 31-32) "
             "announces 2");
}

TEST(C81Errors, MachLineLabelRunningIntoTheFields) {
  auto t = valid_table();
  t[1] = "     0.00   0.5";
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:2:6: CL Mach-number line: columns 1-7 are the alpha column");
  EXPECT_HAS(e, "found a number running on to column 9: '0.00'");
}

TEST(C81Errors, MissingHeader) {
  auto t = valid_table();
  t[0] = header("ERRORS", "2 3 2 3 2 3");
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:1:31: expected the C81 header");
  EXPECT_HAS(e, "six 2-digit counts");
  EXPECT_HAS(e, "found '2 3 2 3 2 3' from column 31");
}

TEST(C81Errors, ZeroCountInHeader) {
  auto t = valid_table();
  t[0] = header("ERRORS", " 2 3 0 3 2 3");
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:1:35: CD block: Mach count 0 in columns 35-36");
}

TEST(C81Errors, EmptyFile) {
  const std::string e = error_of({});
  EXPECT_HAS(e, "errors.c81:1:1: expected the C81 header");
}

TEST(C81Errors, BlankLineInsideABlock) {
  auto t = valid_table();
  t.insert(t.begin() + 4, "");
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:5:1: expected CL row 3 of 3, found a blank line");
}

TEST(C81Errors, TextAfterTheLastBlock) {
  auto t = valid_table();
  t.push_back("");
  t.push_back("  EXTRA 1 2");
  const std::string e = error_of(t);
  EXPECT_HAS(e, "errors.c81:15:3: unexpected text after the CM block");
  EXPECT_HAS(e, "'EXTRA 1 2'");
}

TEST(C81Errors, AnglesSpanMoreThanOnePeriod) {
  auto t = valid_table();
  t[2] = "-190.  -0.8   -0.9";
  t[4] = "180.   0.8    0.9";
  const std::string e = error_of(t);
  EXPECT_HAS(e,
             "errors.c81:5:1: CL angles of attack span 370 deg (-190 to 180), more than one "
             "period of 360 deg");
}

TEST(C81Errors, FileIsNamedInMessages) {
  const std::filesystem::path dir =
      std::filesystem::path(RW_BINARY_DIR) / "tests" / "tables" / "c81_errors";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad_number.C81").string();
  auto t = valid_table();
  t[3] = "0.     0.0    O.5";  // letter O for zero
  {
    std::ofstream out(path);
    out << join(t);
  }
  try {
    read_c81_file(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":4:15: ", 0), 0u) << e.what();
  }
}

TEST(C81Errors, MissingFile) {
  const std::string path = std::string(RW_BINARY_DIR) + "/no/such/table.C81";
  try {
    read_c81_file(path);
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the C81 airfoil table");
  }
}

}  // namespace
}  // namespace rw
