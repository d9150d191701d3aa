#pragma once
// Test-side reader of the .vtp files rotorwake writes (raw appended binary, UInt64 headers): an
// independent check of what the writer claims, down to the byte layout of the appended section.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rw::test {

struct ParsedArray {
  std::string type;  // Float32, Float64, Int64
  std::string name;
  int components = 1;
  std::vector<double> reals;       // Float32 / Float64 values
  std::vector<std::int64_t> ints;  // Int64 values
};

struct ParsedVtp {
  std::map<std::string, std::string> file_attributes;   // of <VTKFile>
  std::map<std::string, std::string> piece_attributes;  // of <Piece>
  // Section tag (PointData, CellData, Points, Verts, Polys) -> arrays in file order.
  std::map<std::string, std::vector<ParsedArray>> sections;
  const ParsedArray& array(const std::string& section, const std::string& name) const;
};

// Parses and checks the layout: well-formed head, consecutive offsets, block sizes matching the
// element counts, and the closing tags right after the last block. Throws std::runtime_error.
ParsedVtp parse_vtp(const std::string& path);

// The attributes of every element `tag` in an XML text, in order (values unescaped).
std::vector<std::map<std::string, std::string>> xml_elements(const std::string& text,
                                                             const std::string& tag);

}  // namespace rw::test
