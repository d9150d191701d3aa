#include "common/vtk_writer.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <utility>

#include "common/error.hpp"

namespace rw::io {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t chunk_values = 1 << 13;  // values converted per write: a few tens of KiB
constexpr int max_components = 9;

const char* byte_order() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Writes through `body` into "<path>.tmp", then renames it onto `path` (atomic on POSIX file
// systems): a file at `path` is always complete.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot create " + tmp + ": " + std::strerror(errno));
    body(out);
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw Error(path + ": write failed: " + std::strerror(errno));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error(path + ": cannot rename " + tmp + " onto it: " + ec.message());
  }
}

// One DataArray of the appended section; values are produced in chunks by `fill`, so generated
// arrays (vertex connectivity, offsets) and converted ones never exist whole in memory.
struct AppendedArray {
  std::string name;
  int components = 1;
  bool integer = false;    // Int64, else the real type of the options
  std::size_t values = 0;  // scalar count: tuples * components
  std::function<void(std::size_t first, std::size_t n, double* out)> fill_real;
  std::function<void(std::size_t first, std::size_t n, std::int64_t* out)> fill_int;
};

AppendedArray real_array(std::string name, int components, const double* data, std::size_t n) {
  AppendedArray a;
  a.name = std::move(name);
  a.components = components;
  a.values = n;
  a.fill_real = [data](std::size_t first, std::size_t count, double* out) {
    std::memcpy(out, data + first, count * sizeof(double));
  };
  return a;
}

AppendedArray vec3_array(std::string name, std::span<const Vec3> v) {
  AppendedArray a;
  a.name = std::move(name);
  a.components = 3;
  a.values = 3 * v.size();
  a.fill_real = [v](std::size_t first, std::size_t count, double* out) {
    for (std::size_t k = 0; k < count; ++k)
      out[k] = v[(first + k) / 3][static_cast<int>((first + k) % 3)];
  };
  return a;
}

// start, start + step, ... (vertex connectivity and cell offsets).
AppendedArray int_sequence(std::string name, std::size_t n, std::int64_t start, std::int64_t step) {
  AppendedArray a;
  a.name = std::move(name);
  a.integer = true;
  a.values = n;
  a.fill_int = [start, step](std::size_t first, std::size_t count, std::int64_t* out) {
    for (std::size_t k = 0; k < count; ++k) {
      out[k] = start + step * static_cast<std::int64_t>(first + k);
    }
  };
  return a;
}

void check_tuples(const std::string& what, const std::string& name, std::size_t values,
                  int components, std::size_t tuples) {
  if (components < 1 || components > max_components) {
    throw Error(what + " array '" + name + "': " + std::to_string(components) +
                " components (1 to " + std::to_string(max_components) + " allowed)");
  }
  if (values != tuples * static_cast<std::size_t>(components)) {
    throw Error(what + " array '" + name + "': " + std::to_string(values) + " values, expected " +
                std::to_string(tuples) + " tuples x " + std::to_string(components) + " = " +
                std::to_string(tuples * static_cast<std::size_t>(components)));
  }
}

// Adds the generic arrays, checking sizes and that names are unique within the section.
void add_arrays(std::vector<AppendedArray>& section, const std::vector<VtkArray>& arrays,
                std::size_t tuples, const std::string& what) {
  std::set<std::string> names;
  for (const AppendedArray& a : section) names.insert(a.name);
  for (const VtkArray& a : arrays) {
    if (a.name.empty()) throw Error(what + " array without a name");
    if (!names.insert(a.name).second) throw Error(what + " array '" + a.name + "' given twice");
    check_tuples(what, a.name, a.values.size(), a.components, tuples);
    section.push_back(real_array(a.name, a.components, a.values.data(), a.values.size()));
  }
}

struct Piece {
  std::size_t points = 0;
  std::size_t verts = 0;
  std::size_t polys = 0;
  std::vector<AppendedArray> point_data, cell_data, coordinates, vert_cells, poly_cells;
};

std::size_t value_bytes(const AppendedArray& a, const VtkOptions& o) {
  return a.integer ? sizeof(std::int64_t)
                   : (o.real == VtkReal::float32 ? sizeof(float) : sizeof(double));
}

void write_appended(std::ostream& out, const AppendedArray& a, const VtkOptions& o) {
  const std::uint64_t bytes = a.values * value_bytes(a, o);
  out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  std::vector<double> reals(a.integer ? 0 : chunk_values);
  std::vector<float> floats(!a.integer && o.real == VtkReal::float32 ? chunk_values : 0);
  std::vector<std::int64_t> ints(a.integer ? chunk_values : 0);
  for (std::size_t first = 0; first < a.values; first += chunk_values) {
    const std::size_t n = std::min(chunk_values, a.values - first);
    if (a.integer) {
      a.fill_int(first, n, ints.data());
      out.write(reinterpret_cast<const char*>(ints.data()), n * sizeof(std::int64_t));
    } else if (o.real == VtkReal::float32) {
      a.fill_real(first, n, reals.data());
      for (std::size_t k = 0; k < n; ++k) floats[k] = static_cast<float>(reals[k]);
      out.write(reinterpret_cast<const char*>(floats.data()), n * sizeof(float));
    } else {
      a.fill_real(first, n, reals.data());
      out.write(reinterpret_cast<const char*>(reals.data()), n * sizeof(double));
    }
  }
}

void write_piece(const std::string& path, const Piece& p, const VtkOptions& o) {
  const char* real_type = o.real == VtkReal::float32 ? "Float32" : "Float64";
  std::ostringstream xml;
  std::uint64_t offset = 0;
  auto section = [&](const char* tag, const std::vector<AppendedArray>& arrays) {
    xml << "      <" << tag << ">\n";
    for (const AppendedArray& a : arrays) {
      xml << "        <DataArray type=\"" << (a.integer ? "Int64" : real_type) << "\" Name=\""
          << xml_escaped(a.name) << "\" NumberOfComponents=\"" << a.components
          << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
      offset += sizeof(std::uint64_t) + a.values * value_bytes(a, o);
    }
    xml << "      </" << tag << ">\n";
  };
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"" << byte_order()
      << "\" header_type=\"UInt64\">\n"
      << "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << p.points << "\" NumberOfVerts=\"" << p.verts
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << p.polys << "\">\n";
  // The attribute and point sections always appear; cell sections only for cells present. The
  // appended blocks follow in the same order as their DataArray elements.
  const std::pair<const char*, const std::vector<AppendedArray>*> sections[] = {
      {"PointData", &p.point_data},
      {"CellData", &p.cell_data},
      {"Points", &p.coordinates},
      {"Verts", p.verts > 0 ? &p.vert_cells : nullptr},
      {"Polys", p.polys > 0 ? &p.poly_cells : nullptr}};
  for (const auto& [tag, arrays] : sections) {
    if (arrays) section(tag, *arrays);
  }
  xml << "    </Piece>\n"
      << "  </PolyData>\n"
      << "  <AppendedData encoding=\"raw\">\n"
      << "   _";
  const std::string head = xml.str();
  write_atomically(path, [&](std::ostream& out) {
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    for (const auto& [tag, arrays] : sections) {
      if (!arrays) continue;
      for (const AppendedArray& a : *arrays) write_appended(out, a, o);
    }
    out << "\n  </AppendedData>\n</VTKFile>\n";
  });
}

void check_per_item(const char* what, const char* name, std::size_t got, std::size_t expected) {
  if (got != 0 && got != expected) {
    throw Error(std::string(what) + " array '" + name + "': " + std::to_string(got) +
                " entries, expected " + std::to_string(expected) + " (or none)");
  }
}

}  // namespace

std::vector<std::array<std::int64_t, 4>> structured_quads(std::int64_t n_chord, std::int64_t n_span,
                                                          std::int64_t first_node) {
  if (n_chord < 1 || n_span < 1) throw Error("structured_quads: at least one panel each way");
  std::vector<std::array<std::int64_t, 4>> quads;
  quads.reserve(static_cast<std::size_t>(n_chord * n_span));
  const std::int64_t row = n_chord + 1;
  for (std::int64_t j = 0; j < n_span; ++j) {
    for (std::int64_t i = 0; i < n_chord; ++i) {
      const std::int64_t a = first_node + j * row + i;
      quads.push_back({a, a + 1, a + 1 + row, a + row});
    }
  }
  return quads;
}

void write_particles_vtp(const std::string& path, const ParticleCloud& cloud,
                         const VtkOptions& options) {
  const std::size_t n = cloud.positions.size();
  check_per_item("particle", "vorticity", cloud.vorticity.size(), n);
  check_per_item("particle", "core_size", cloud.core_size.size(), n);
  check_per_item("particle", "velocity", cloud.velocity.size(), n);
  Piece p;
  p.points = n;
  p.verts = n;
  if (!cloud.vorticity.empty()) p.point_data.push_back(vec3_array("vorticity", cloud.vorticity));
  if (!cloud.core_size.empty()) {
    p.point_data.push_back(real_array("core_size", 1, cloud.core_size.data(), n));
  }
  if (!cloud.velocity.empty()) p.point_data.push_back(vec3_array("velocity", cloud.velocity));
  add_arrays(p.point_data, cloud.point_arrays, n, "particle");
  p.coordinates.push_back(vec3_array("Points", cloud.positions));
  // One vertex cell per particle: connectivity 0 .. n-1, offsets 1 .. n.
  p.vert_cells.push_back(int_sequence("connectivity", n, 0, 1));
  p.vert_cells.push_back(int_sequence("offsets", n, 1, 1));
  write_piece(path, p, options);
}

void write_panels_vtp(const std::string& path, const PanelSurface& surface,
                      const VtkOptions& options) {
  const std::size_t n_nodes = surface.nodes.size();
  const std::size_t n_panels = surface.quads.size();
  check_per_item("panel", "doublet_strength", surface.doublet_strength.size(), n_panels);
  check_per_item("panel", "pressure_jump", surface.pressure_jump.size(), n_panels);
  for (std::size_t k = 0; k < n_panels; ++k) {
    for (std::int64_t node : surface.quads[k]) {
      if (node < 0 || static_cast<std::size_t>(node) >= n_nodes) {
        throw Error("panel " + std::to_string(k) + ": node index " + std::to_string(node) +
                    " outside 0 .. " + std::to_string(n_nodes) + " - 1");
      }
    }
  }
  Piece p;
  p.points = n_nodes;
  p.polys = n_panels;
  if (!surface.doublet_strength.empty()) {
    p.cell_data.push_back(
        real_array("doublet_strength", 1, surface.doublet_strength.data(), n_panels));
  }
  if (!surface.pressure_jump.empty()) {
    p.cell_data.push_back(real_array("pressure_jump", 1, surface.pressure_jump.data(), n_panels));
  }
  add_arrays(p.cell_data, surface.cell_arrays, n_panels, "panel");
  add_arrays(p.point_data, surface.point_arrays, n_nodes, "node");
  p.coordinates.push_back(vec3_array("Points", surface.nodes));
  AppendedArray connectivity;
  connectivity.name = "connectivity";
  connectivity.integer = true;
  connectivity.values = 4 * n_panels;
  connectivity.fill_int = [quads = surface.quads](std::size_t first, std::size_t count,
                                                  std::int64_t* out) {
    for (std::size_t k = 0; k < count; ++k) out[k] = quads[(first + k) / 4][(first + k) % 4];
  };
  p.poly_cells.push_back(std::move(connectivity));
  p.poly_cells.push_back(int_sequence("offsets", n_panels, 4, 4));
  write_piece(path, p, options);
}

PvdIndex::PvdIndex(std::string path) : m_path(std::move(path)) { rewrite(); }

PvdIndex PvdIndex::resume(std::string path, double before_s) {
  std::vector<Entry> kept;
  if (std::ifstream in{path}) {
    // Only this writer's own lines: <DataSet timestep="t" group="" part="p" file="f"/>.
    static const std::regex line(
        R"re(<DataSet timestep="([^"]*)" group="" part="(-?[0-9]+)" file="([^"]*)"/>)re");
    const auto unescaped = [](std::string s) {
      for (const auto& [from, to] : {std::pair{"&lt;", "<"},
                                     {"&gt;", ">"},
                                     {"&quot;", "\""},
                                     {"&apos;", "'"},
                                     {"&amp;", "&"}})
        for (std::size_t k; (k = s.find(from)) != std::string::npos;)
          s.replace(k, std::strlen(from), to);
      return s;
    };
    for (std::string l; std::getline(in, l);) {
      std::smatch m;
      if (l.find("<DataSet") == std::string::npos) continue;
      if (!std::regex_search(l, m, line))
        throw Error(path + ": not an index this program wrote: " + l);
      const double t = std::stod(m[1].str());
      if (t < before_s) kept.push_back({t, unescaped(m[3].str()), std::stoi(m[2].str())});
    }
  }
  PvdIndex index(std::move(path));
  index.m_entries = std::move(kept);
  index.rewrite();
  return index;
}

void PvdIndex::add(double time_s, const std::string& dataset_path, int part) {
  if (!std::isfinite(time_s)) throw Error(m_path + ": time of '" + dataset_path + "' not finite");
  const fs::path dir = fs::absolute(fs::path(m_path)).parent_path();
  const std::string relative = fs::proximate(fs::path(dataset_path), dir).generic_string();
  m_entries.push_back({time_s, relative, part});
  rewrite();
}

void PvdIndex::rewrite() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"" << byte_order() << "\">\n"
      << "  <Collection>\n";
  for (const Entry& e : m_entries) {
    xml << "    <DataSet timestep=\"" << shortest(e.time_s) << "\" group=\"\" part=\"" << e.part
        << "\" file=\"" << xml_escaped(e.file) << "\"/>\n";
  }
  xml << "  </Collection>\n"
      << "</VTKFile>\n";
  const std::string text = xml.str();
  write_atomically(m_path, [&](std::ostream& out) { out << text; });
}

}  // namespace rw::io
