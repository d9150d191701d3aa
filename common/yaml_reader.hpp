#pragma once
// Schema-checked reading of YAML input. Every key a reader asks for is recorded with its resolved
// value and unit, so the resolved case (all defaults filled in) is written from the same calls that
// read it: the schema exists once. Unknown keys, missing keys, wrong types and non-physical values
// raise InputError naming file, line, column and key path.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rw::input {

// Unit of a quantity as written in files; value_si = value_in_file * to_si.
struct Unit {
  const char* label;
  double to_si;
};
namespace unit {
inline constexpr Unit none{"", 1.0};
inline constexpr Unit m{"m", 1.0};
inline constexpr Unit deg{"deg", 3.14159265358979323846 / 180.0};
inline constexpr Unit deg_per_m{"deg/m", 3.14159265358979323846 / 180.0};
inline constexpr Unit m_s{"m/s", 1.0};
inline constexpr Unit rpm{"rpm", 2.0 * 3.14159265358979323846 / 60.0};
inline constexpr Unit kg_m3{"kg/m^3", 1.0};
inline constexpr Unit kg_m{"kg/m", 1.0};
inline constexpr Unit kg_m2_m{"kg m^2/m", 1.0};
inline constexpr Unit kg_m_m{"kg m/m", 1.0};
inline constexpr Unit N{"N", 1.0};
inline constexpr Unit N_m{"N m", 1.0};
inline constexpr Unit N_m2{"N m^2", 1.0};
inline constexpr Unit m2_s{"m^2/s", 1.0};
inline constexpr Unit s{"s", 1.0};
inline constexpr Unit Hz{"Hz", 1.0};
inline constexpr Unit rev{"rev", 1.0};
inline constexpr Unit chord{"chord fraction", 1.0};
}  // namespace unit

// Admissible interval of a number, with the words used in error messages.
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool admits(double v) const;
  std::string describe() const;
};
inline Bound any() { return {}; }
inline Bound positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Bound non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Bound in_range(double lo, double hi) { return {lo, hi, false, false}; }
inline Bound in_open_range(double lo, double hi) { return {lo, hi, true, true}; }

// The resolved tree written to case.resolved.yaml.
struct ResolvedNode {
  struct Entry {
    std::string key;
    std::string scalar;                                // formatted value when this is a leaf
    std::string comment;                               // unit or note
    std::shared_ptr<ResolvedNode> map;                 // child map
    std::vector<std::shared_ptr<ResolvedNode>> items;  // sequence of maps
    bool is_sequence = false;
  };
  std::vector<Entry> entries;
  void write(std::ostream& out, int indent = 0) const;
};

// Shared by all readers of one document.
struct Document {
  std::string file;                              // shown in messages
  std::map<std::string, std::string> overrides;  // key path -> "--set ..." text
  std::shared_ptr<ResolvedNode> resolved = std::make_shared<ResolvedNode>();
};

// Parses a YAML file (InputError with line and column on syntax errors).
YAML::Node load_file(const std::string& path);
YAML::Node load_string(const std::string& text, const std::string& name);

// Applies "a.b.c=value" overrides to the tree; value is parsed as YAML (numbers, lists, strings).
void apply_override(YAML::Node& root, const std::string& assignment, Document& doc);

class MapReader {
 public:
  MapReader(YAML::Node node, std::string path, std::shared_ptr<Document> doc,
            std::shared_ptr<ResolvedNode> out);
  static MapReader root(YAML::Node node, std::shared_ptr<Document> doc);

  bool has(const std::string& key) const;

  // Numbers are returned in SI (value in file times unit.to_si); bounds apply to file values.
  double number(const std::string& key, Unit u, Bound b, std::optional<double> fallback = {});
  int integer(const std::string& key, int lo, int hi, std::optional<int> fallback = {});
  bool flag(const std::string& key, std::optional<bool> fallback = {});
  std::string text(const std::string& key, std::optional<std::string> fallback = {});
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = {});
  std::vector<double> numbers(const std::string& key, Unit u, Bound b,
                              std::optional<std::vector<double>> fallback = {});
  std::vector<std::string> texts(const std::string& key,
                                 std::optional<std::vector<std::string>> fallback = {});

  MapReader map(const std::string& key);
  // A map that may be absent: then an empty one, so all its defaults still get recorded.
  MapReader map_or_empty(const std::string& key);
  std::vector<MapReader> maps(const std::string& key, bool required = true);

  // Reject keys nobody asked for (with a did-you-mean); call after reading everything.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const std::string& found) const;
  // Position of a key (or of this map when key is empty) as "file:line:col" or "--set ...".
  std::string where(const std::string& key = "") const;
  const std::string& path() const { return m_path; }
  std::string key_path(const std::string& key) const;
  const Document& document() const { return *m_doc; }

 private:
  YAML::Node lookup(const std::string& key) const;
  YAML::Node scalar_node(const std::string& key, const std::string& expected) const;
  void record(const std::string& key, std::string value, std::string comment);
  void note_read(const std::string& key);

  YAML::Node m_node;
  std::string m_path;
  std::shared_ptr<Document> m_doc;
  std::shared_ptr<ResolvedNode> m_out;
  std::shared_ptr<std::vector<std::string>> m_read = std::make_shared<std::vector<std::string>>();
};

// Closest candidate by edit distance, empty when nothing is close enough to suggest.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

std::string format_number(double v);

}  // namespace rw::input
