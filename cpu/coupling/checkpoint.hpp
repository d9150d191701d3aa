#pragma once
// Checkpoint files of a running case: named arrays (wake particles, blade states, trim, acoustic
// source history), written atomically with a checksum so a restart never reads a torn or corrupted
// file. Layout: magic, version, sections {name, element type, count, raw little-endian data},
// FNV-1a 64-bit hash of everything before it.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace rw::coupling {

class Checkpoint {
 public:
  using Array = std::variant<std::vector<double>, std::vector<float>, std::vector<std::int32_t>>;

  void put(const std::string& name, std::span<const double> v) { m_sections[name] = std::vector(v.begin(), v.end()); }
  void put(const std::string& name, std::span<const float> v) { m_sections[name] = std::vector(v.begin(), v.end()); }
  void put(const std::string& name, std::span<const std::int32_t> v) { m_sections[name] = std::vector(v.begin(), v.end()); }
  void put(const std::string& name, double scalar) { m_sections[name] = std::vector<double>{scalar}; }

  bool has(const std::string& name) const { return m_sections.count(name) > 0; }
  // Throw InputError naming the file and section when absent or of another type.
  const std::vector<double>& f64(const std::string& name) const;
  const std::vector<float>& f32(const std::string& name) const;
  const std::vector<std::int32_t>& i32(const std::string& name) const;
  double scalar(const std::string& name) const;

  void write(const std::string& path) const;
  static Checkpoint read(const std::string& path);

 private:
  template <class T>
  const std::vector<T>& get(const std::string& name, const char* type) const;
  std::map<std::string, Array> m_sections;
  std::string m_file = "checkpoint";
};

}  // namespace rw::coupling
