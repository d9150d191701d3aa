#include "vtp_parser.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace rw::test {

namespace {

std::string unescaped(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + 1)) {
      s.replace(p, std::strlen(from), to);
    }
  }
  return s;
}

std::map<std::string, std::string> attributes(const std::string& element) {
  std::map<std::string, std::string> out;
  static const std::regex attr(R"re(([A-Za-z_]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(element.begin(), element.end(), attr);
       it != std::sregex_iterator(); ++it) {
    out[(*it)[1]] = unescaped((*it)[2]);
  }
  return out;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("vtp layout: " + what);
}

}  // namespace

const ParsedArray& ParsedVtp::array(const std::string& section, const std::string& name) const {
  const auto s = sections.find(section);
  if (s != sections.end()) {
    for (const ParsedArray& a : s->second) {
      if (a.name == name) return a;
    }
  }
  throw std::runtime_error("no array '" + name + "' in " + section);
}

std::vector<std::map<std::string, std::string>> xml_elements(const std::string& text,
                                                             const std::string& tag) {
  std::vector<std::map<std::string, std::string>> out;
  const std::regex element("<" + tag + R"re(\b([^>]*)>)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), element);
       it != std::sregex_iterator(); ++it) {
    out.push_back(attributes((*it)[1]));
  }
  return out;
}

ParsedVtp parse_vtp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  require(bool(in), "cannot open " + path);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t m = file.find(marker);
  require(m != std::string::npos, "no raw AppendedData element");
  const std::size_t underscore = file.find('_', m + marker.size());
  require(underscore != std::string::npos, "no '_' opening the appended data");
  for (std::size_t k = m + marker.size(); k < underscore; ++k) {
    require(file[k] == ' ' || file[k] == '\n', "text between AppendedData and '_'");
  }
  const std::string head = file.substr(0, m);
  const std::size_t data = underscore + 1;

  ParsedVtp out;
  const auto vtk_files = xml_elements(head, "VTKFile");
  require(vtk_files.size() == 1, "one VTKFile element");
  out.file_attributes = vtk_files[0];
  require(out.file_attributes["header_type"] == "UInt64", "header_type UInt64");
  const auto pieces = xml_elements(head, "Piece");
  require(pieces.size() == 1, "one Piece");
  out.piece_attributes = pieces[0];

  // Sections in order; each holds DataArray elements.
  static const std::regex section(
      R"re(<(PointData|CellData|Points|Verts|Lines|Strips|Polys)>([\s\S]*?)</\1>)re");
  std::uint64_t expected_offset = 0;
  std::size_t end_of_data = data;
  for (auto it = std::sregex_iterator(head.begin(), head.end(), section);
       it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[1];
    require(out.sections.count(tag) == 0, "section " + tag + " once");
    std::vector<ParsedArray>& arrays = out.sections[tag];
    for (const auto& attr : xml_elements((*it)[2], "DataArray")) {
      ParsedArray a;
      a.type = attr.at("type");
      a.name = attr.at("Name");
      a.components = std::stoi(attr.at("NumberOfComponents"));
      require(attr.at("format") == "appended", a.name + " format appended");
      const std::uint64_t offset = std::stoull(attr.at("offset"));
      require(offset == expected_offset, a.name + " offset " + std::to_string(offset) +
                                             ", expected " + std::to_string(expected_offset));
      std::uint64_t bytes = 0;
      require(data + offset + sizeof bytes <= file.size(), a.name + " block header in file");
      std::memcpy(&bytes, file.data() + data + offset, sizeof bytes);
      const char* p = file.data() + data + offset + sizeof bytes;
      require(data + offset + sizeof bytes + bytes <= file.size(), a.name + " block in file");
      const std::size_t width = a.type == "Float32" ? 4 : 8;
      require(a.type == "Float32" || a.type == "Float64" || a.type == "Int64",
              a.name + " type " + a.type);
      require(bytes % width == 0, a.name + " block size a multiple of the value size");
      const std::size_t n = bytes / width;
      for (std::size_t k = 0; k < n; ++k) {
        if (a.type == "Float32") {
          float v;
          std::memcpy(&v, p + 4 * k, 4);
          a.reals.push_back(v);
        } else if (a.type == "Float64") {
          double v;
          std::memcpy(&v, p + 8 * k, 8);
          a.reals.push_back(v);
        } else {
          std::int64_t v;
          std::memcpy(&v, p + 8 * k, 8);
          a.ints.push_back(v);
        }
      }
      expected_offset = offset + sizeof bytes + bytes;
      end_of_data = data + expected_offset;
      arrays.push_back(std::move(a));
    }
  }
  require(file.substr(end_of_data) == "\n  </AppendedData>\n</VTKFile>\n",
          "closing tags right after the last block");
  return out;
}

}  // namespace rw::test
