#include "common/c81_reader.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw {

namespace {

constexpr std::size_t field_width = 7;    // F7.0 fields
constexpr std::size_t alpha_columns = 7;  // columns 1-7: alpha, blank on continuation lines
constexpr std::size_t title_columns = 30;
constexpr std::size_t count_width = 2;
constexpr std::size_t count_fields = 6;
constexpr double period_deg = 360.0;

// A number found on a line with its columns (1-based, inclusive) for messages.
struct Number {
  double value = 0.0;
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t line = 0;  // 0-based line index, filled in by the parser
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view rtrim(std::string_view s) {
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string format_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string columns_text(std::size_t first, std::size_t last) {
  return first == last ? "column " + std::to_string(first)
                       : "columns " + std::to_string(first) + "-" + std::to_string(last);
}

// A number as Fortran writes it: optional sign, digits with a decimal point, optional exponent
// with E or D. Anything else (inf, nan, stray characters, two decimal points) is rejected.
std::optional<double> to_number(std::string_view s) {
  std::string t;
  t.reserve(s.size());
  for (char c : s) {
    if (c == 'd' || c == 'D') {
      t.push_back('e');
    } else if ((c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-' || c == 'e' || c == 'E') {
      t.push_back(c);
    } else {
      return std::nullopt;
    }
  }
  const std::size_t start = (!t.empty() && t[0] == '+') ? 1 : 0;  // from_chars rejects '+'
  double v = 0.0;
  const char* end = t.data() + t.size();
  const auto res = std::from_chars(t.data() + start, end, v);
  if (res.ec != std::errc() || res.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

struct Scan {
  std::vector<Number> numbers;
  bool ok = true;
  std::size_t bad_first = 0;
  std::size_t bad_last = 0;
  std::string bad_text;
};

// Numbers separated by blanks; a word is further split before a sign that does not follow an
// exponent letter, which separates fields written without a blank between them.
Scan scan_words(std::string_view line) {
  Scan s;
  std::size_t i = 0;
  while (i < line.size()) {
    if (is_blank(line[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < line.size() && !is_blank(line[end])) ++end;
    std::size_t piece = i;
    for (std::size_t k = i + 1; k <= end; ++k) {
      const bool cut =
          k == end || ((line[k] == '-' || line[k] == '+') &&
                       std::string_view("eEdD+-").find(line[k - 1]) == std::string_view::npos);
      if (!cut) continue;
      const auto v = to_number(line.substr(piece, k - piece));
      if (!v) {
        s.ok = false;
        s.bad_first = i + 1;
        s.bad_last = end;
        s.bad_text = std::string(line.substr(i, end - i));
        return s;
      }
      s.numbers.push_back({*v, piece + 1, k, 0});
      piece = k;
    }
    i = end;
  }
  return s;
}

// Strict 7-column fields. The first field (the alpha column) may be blank; any later field up to
// the last non-blank character must hold exactly one number.
Scan scan_fields(std::string_view line) {
  Scan s;
  line = rtrim(line);
  for (std::size_t f = 0; f * field_width < line.size(); ++f) {
    const std::size_t begin = f * field_width;
    const std::string_view field = line.substr(begin, field_width);
    std::size_t a = 0, b = field.size();
    while (a < b && is_blank(field[a])) ++a;
    while (b > a && is_blank(field[b - 1])) --b;
    if (a == b && f == 0) continue;
    const auto v = to_number(field.substr(a, b - a));
    if (!v) {
      s.ok = false;
      s.bad_first = begin + 1;
      s.bad_last = begin + field.size();
      s.bad_text = std::string(field);
      return s;
    }
    s.numbers.push_back({*v, begin + a + 1, begin + b, 0});
  }
  return s;
}

std::optional<std::array<int, count_fields>> header_counts(std::string_view line) {
  line = rtrim(line);
  if (line.size() != title_columns + count_width * count_fields) return std::nullopt;
  std::array<int, count_fields> counts{};
  for (std::size_t f = 0; f < count_fields; ++f) {
    const char hi = line[title_columns + count_width * f];
    const char lo = line[title_columns + count_width * f + 1];
    if (!(lo >= '0' && lo <= '9')) return std::nullopt;
    if (!(hi == ' ' || (hi >= '0' && hi <= '9'))) return std::nullopt;
    counts[f] = (hi == ' ' ? 0 : hi - '0') * 10 + (lo - '0');
  }
  return counts;
}

class C81Parser {
 public:
  C81Parser(std::istream& in, std::string source) : m_source(std::move(source)) {
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();  // files from DOS editors
      m_lines.push_back(std::move(line));
    }
    if (in.bad()) throw InputError(m_source + ": read error");
  }

  AirfoilTable parse() {
    const std::array<int, count_fields> counts = find_header();
    std::string title(m_lines[m_header].substr(0, title_columns));
    const std::size_t b = title.find_first_not_of(" \t");
    title = b == std::string::npos ? std::string() : title.substr(b);
    title = std::string(rtrim(title));
    for (std::size_t k = 0; k < 3; ++k) {
      const char* label = coefficient_label(static_cast<Coefficient>(k));
      const std::size_t col = title_columns + count_width * 2 * k + 1;
      if (counts[2 * k] < 1) {
        fail(m_header, col,
             std::string(label) + " block: Mach count " + std::to_string(counts[2 * k]) + " in " +
                 columns_text(col, col + 1) + "; at least one Mach number is needed");
      }
      if (counts[2 * k + 1] < 2) {
        fail(m_header, col + 2,
             std::string(label) + " block: alpha count " + std::to_string(counts[2 * k + 1]) +
                 " in " + columns_text(col + 2, col + 3) + "; at least two angles are needed");
      }
    }
    m_next = m_header + 1;
    CoefficientGrid cl = parse_block(Coefficient::lift, counts[0], counts[1]);
    CoefficientGrid cd = parse_block(Coefficient::drag, counts[2], counts[3]);
    CoefficientGrid cm = parse_block(Coefficient::moment, counts[4], counts[5]);
    for (std::size_t i = m_next; i < m_lines.size(); ++i) {
      const std::string_view line = rtrim(m_lines[i]);
      if (line.empty()) continue;
      const std::size_t col = std::string_view(m_lines[i]).find_first_not_of(" \t") + 1;
      fail(i, col,
           "unexpected text after the CM block (its " + std::to_string(counts[5]) +
               " rows, as the header announces, end on line " + std::to_string(m_next) + "): '" +
               std::string(line.substr(col - 1)) + "'");
    }
    return AirfoilTable(std::move(title), std::move(cl), std::move(cd), std::move(cm));
  }

 private:
  [[noreturn]] void fail(std::size_t line_index, std::size_t column,
                         const std::string& what) const {
    throw InputError(m_source + ":" + std::to_string(line_index + 1) + ":" +
                     std::to_string(column) + ": " + what);
  }

  [[noreturn]] void fail_end(const std::string& what) const {
    const std::size_t last = m_lines.empty() ? 0 : m_lines.size() - 1;
    fail(last, 1, "the file ends after this line: " + what);
  }

  bool blank_line(std::size_t i) const { return rtrim(m_lines[i]).empty(); }

  // A non-blank line whose alpha columns are blank continues the previous record (7X).
  bool continuation_line(std::size_t i) const {
    const std::string_view line = m_lines[i];
    const std::size_t first = line.find_first_not_of(" \t");
    return first != std::string_view::npos && first >= alpha_columns;
  }

  std::array<int, count_fields> find_header() {
    for (std::size_t i = 0; i < m_lines.size(); ++i) {
      if (auto counts = header_counts(m_lines[i])) {
        m_header = i;
        return *counts;
      }
    }
    const std::string expected =
        "expected the C81 header: a title in columns 1-30, then six 2-digit counts (Mach and "
        "alpha counts of the CL, CD and CM blocks) in columns 31-42 and nothing after them";
    for (std::size_t i = 0; i < m_lines.size(); ++i) {
      const std::string_view line = rtrim(m_lines[i]);
      if (line.size() > title_columns) {
        fail(i, title_columns + 1,
             expected + "; found '" + std::string(line.substr(title_columns)) + "' from column " +
                 std::to_string(title_columns + 1) + " (no line of the file is such a header)");
      }
    }
    fail(0, 1, expected + "; no line of the file is longer than 30 columns");
  }

  std::vector<Number> numbers_on(std::size_t i, const std::string& context) const {
    Scan s = scan_words(m_lines[i]);
    if (!s.ok) {
      Scan fields = scan_fields(m_lines[i]);
      if (!fields.ok) {
        fail(i, s.bad_first,
             context + ": expected a number in " + columns_text(s.bad_first, s.bad_last) +
                 ", found '" + s.bad_text + "'");
      }
      s = std::move(fields);
    }
    for (Number& n : s.numbers) n.line = i;
    return s.numbers;
  }

  std::string header_count_text(Coefficient c, bool alpha) const {
    const std::size_t col =
        title_columns + count_width * (2 * static_cast<std::size_t>(c) + (alpha ? 1 : 0)) + 1;
    return "the header (line " + std::to_string(m_header + 1) + ", " + columns_text(col, col + 1) +
           ")";
  }

  // Appends the numbers of the continuation lines that follow until `out` holds `wanted` values.
  void read_continuations(std::vector<Number>& out, std::size_t wanted,
                          const std::string& context) {
    while (out.size() < wanted && m_next < m_lines.size() && continuation_line(m_next)) {
      const std::vector<Number> more = numbers_on(m_next, context);
      out.insert(out.end(), more.begin(), more.end());
      ++m_next;
    }
  }

  std::vector<double> parse_mach_numbers(Coefficient c, std::size_t n_mach) {
    const std::string label = coefficient_label(c);
    const std::string context = label + " Mach-number line";
    if (m_next >= m_lines.size()) fail_end("expected the " + context);
    const std::size_t li = m_next++;
    if (blank_line(li)) fail(li, 1, "expected the " + context + ", found a blank line");
    std::vector<Number> numbers = numbers_on(li, context);
    // Columns 1-7 are the alpha column (format 7X): blank, or a label some tables put there.
    if (!numbers.empty() && numbers.front().first <= alpha_columns) {
      if (numbers.front().last > alpha_columns) {
        fail(li, numbers.front().first,
             context +
                 ": columns 1-7 are the alpha column (blank or a label), found a number "
                 "running on to column " +
                 std::to_string(numbers.front().last) + ": '" +
                 m_lines[li].substr(numbers.front().first - 1,
                                    numbers.front().last - numbers.front().first + 1) +
                 "'");
      }
      numbers.erase(numbers.begin());
    }
    read_continuations(numbers, n_mach, context);
    const std::size_t last_line = m_next - 1;
    if (numbers.size() != n_mach) {
      fail(numbers.size() > n_mach ? numbers[n_mach].line : last_line,
           numbers.size() > n_mach ? numbers[n_mach].first : 1,
           label + " Mach numbers: found " + std::to_string(numbers.size()) + ", " +
               header_count_text(c, false) + " announces " + std::to_string(n_mach) +
               " (continuation lines leave columns 1-7 blank)");
    }
    std::vector<double> mach;
    for (std::size_t j = 0; j < numbers.size(); ++j) {
      const Number& n = numbers[j];
      if (n.value < 0.0) {
        fail(n.line, n.first,
             label + " Mach numbers: expected a value >= 0, found " + format_number(n.value));
      }
      if (j > 0 && !(n.value > numbers[j - 1].value)) {
        fail(n.line, n.first,
             label + " Mach numbers must increase: found " + format_number(n.value) + " after " +
                 format_number(numbers[j - 1].value));
      }
      mach.push_back(n.value);
    }
    return mach;
  }

  CoefficientGrid parse_block(Coefficient c, int mach_count, int alpha_count) {
    const std::string label = coefficient_label(c);
    const std::size_t n_mach = static_cast<std::size_t>(mach_count);
    const std::size_t n_alpha = static_cast<std::size_t>(alpha_count);
    std::vector<double> mach = parse_mach_numbers(c, n_mach);

    std::vector<Number> alphas;
    std::vector<double> values;
    values.reserve(n_alpha * n_mach);
    for (std::size_t r = 0; r < n_alpha; ++r) {
      const std::string row_text =
          label + " row " + std::to_string(r + 1) + " of " + std::to_string(n_alpha);
      if (m_next >= m_lines.size()) {
        fail_end(label + " block: " + std::to_string(r) + " of the " + std::to_string(n_alpha) +
                 " alpha rows that " + header_count_text(c, true) + " announces");
      }
      const std::size_t li = m_next++;
      if (blank_line(li)) fail(li, 1, "expected " + row_text + ", found a blank line");
      if (continuation_line(li)) {
        fail(li, 1,
             "expected " + row_text +
                 " (alpha in columns 1-7), found a line with columns 1-7 "
                 "blank: more values than " +
                 header_count_text(c, false) + " announces (" + std::to_string(n_mach) +
                 " Mach numbers)?");
      }
      std::vector<Number> numbers = numbers_on(li, row_text);
      const Number alpha = numbers.front();  // columns 1-7 are not blank: alpha is there
      const std::string row_name = label + " row for alpha " + format_number(alpha.value) + " deg";
      numbers.erase(numbers.begin());
      read_continuations(numbers, n_mach, row_name);
      if (numbers.size() > n_mach) {
        fail(numbers[n_mach].line, numbers[n_mach].first,
             row_name + ": more coefficients than " + header_count_text(c, false) + " announces (" +
                 std::to_string(n_mach) + " Mach numbers): found " +
                 std::to_string(numbers.size()));
      }
      if (numbers.size() < n_mach) {
        const std::size_t last_line = m_next - 1;
        fail(last_line, rtrim(m_lines[last_line]).size() + 1,
             row_name + ": found " + std::to_string(numbers.size()) + " coefficients, " +
                 header_count_text(c, false) + " announces " + std::to_string(n_mach) +
                 " Mach numbers (continuation lines leave columns 1-7 blank)");
      }
      if (!alphas.empty() && !(alpha.value > alphas.back().value)) {
        fail(li, alpha.first,
             label + " angles of attack must increase: found " + format_number(alpha.value) +
                 " deg after " + format_number(alphas.back().value) + " deg (line " +
                 std::to_string(alphas.back().line + 1) + ")");
      }
      alphas.push_back(alpha);
      for (const Number& n : numbers) values.push_back(n.value);
    }
    const double span = alphas.back().value - alphas.front().value;
    if (span > period_deg) {
      fail(alphas.back().line, alphas.back().first,
           label + " angles of attack span " + format_number(span) + " deg (" +
               format_number(alphas.front().value) + " to " + format_number(alphas.back().value) +
               "), more than one period of 360 deg");
    }
    std::vector<double> alpha_rad;
    alpha_rad.reserve(alphas.size());
    // (a / 180) pi maps +-180 deg to +-pi exactly.
    for (const Number& a : alphas) alpha_rad.push_back(a.value / 180.0 * pi);
    return CoefficientGrid(std::move(alpha_rad), std::move(mach), std::move(values));
  }

  std::string m_source;
  std::vector<std::string> m_lines;
  std::size_t m_header = 0;  // index of the header line
  std::size_t m_next = 0;    // index of the next line to read
};

}  // namespace

AirfoilTable parse_c81(std::istream& in, const std::string& source) {
  return C81Parser(in, source).parse();
}

AirfoilTable read_c81_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the C81 airfoil table");
  return parse_c81(in, path);
}

AirfoilTable AirfoilTable::read_c81(const std::string& path) { return read_c81_file(path); }

}  // namespace rw
