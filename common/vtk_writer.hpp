#pragma once
// ParaView output: VTK XML PolyData (.vtp) files of the particle wake and of the blade panels, and
// a .pvd index that strings them into a time series, so one file opened in ParaView plays the run.
//
// Encoding: raw appended binary (format="appended", AppendedData encoding="raw"),
// header_type="UInt64", the machine's byte order declared in byte_order. It is the fastest
// encoding VTK reads (no base64 pass, no compression, one sequential write) and exact for Float64.
// Cell connectivity and offsets are Int64 (VTK file-format version 1.0 layout: "offsets" holds the
// end of each cell's connectivity, without a leading zero).
//
// Every file is written to "<path>.tmp" and renamed onto <path> once complete, so a reader (or a
// crashed run) never sees a partial file. Write failures throw rw::Error naming the file; arrays of
// the wrong size are programming errors and throw rw::Error naming the array.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/vec3.hpp"

namespace rw::io {

enum class VtkReal { float32, float64 };  // type written for point coordinates and real arrays

struct VtkOptions {
  VtkReal real = VtkReal::float64;
};

// A named per-point or per-cell array: `components` values per tuple (1 for scalars, 3 for
// vectors; up to 9 for tensors), tuple after tuple.
struct VtkArray {
  std::string name;
  int components = 1;
  std::span<const double> values;
};

// Vortex particles, each written as a point and a vertex cell (so ParaView draws them as points
// without a filter). Empty spans are left out of the file; others hold one entry per particle.
struct ParticleCloud {
  std::span<const Vec3> positions;  // m
  std::span<const Vec3>
      vorticity;  // particle strength: vorticity integrated over its volume, m^3/s
  std::span<const double> core_size;   // m
  std::span<const Vec3> velocity;      // m/s
  std::vector<VtkArray> point_arrays;  // further per-particle arrays
};

// Quadrilateral panels of lifting surfaces. Empty spans are left out of the file.
struct PanelSurface {
  std::span<const Vec3> nodes;  // m
  // Node indices of each panel, in order around it (the panel normal follows the right-hand rule).
  std::span<const std::array<std::int64_t, 4>> quads;
  std::span<const double> doublet_strength;  // per panel, m^2/s
  std::span<const double> pressure_jump;     // per panel, Pa
  std::vector<VtkArray> cell_arrays;         // further per-panel arrays
  std::vector<VtkArray> point_arrays;        // per-node arrays
};

// Panels of a structured (n_chord + 1) x (n_span + 1) node grid stored chordwise-fastest
// (node (i, j) at index first_node + j * (n_chord + 1) + i): panel (i, j) at index j * n_chord + i.
std::vector<std::array<std::int64_t, 4>> structured_quads(std::int64_t n_chord, std::int64_t n_span,
                                                          std::int64_t first_node = 0);

void write_particles_vtp(const std::string& path, const ParticleCloud& cloud,
                         const VtkOptions& options = {});
void write_panels_vtp(const std::string& path, const PanelSurface& surface,
                      const VtkOptions& options = {});

// Time-series index (.pvd, VTK "Collection"). Each add() rewrites the index atomically, so after a
// crash it lists every data set written so far and nothing else. Data set paths are stored
// relative to the directory of the .pvd, so an output folder can be moved as a whole.
class PvdIndex {
 public:
  // Writes an empty, valid collection at `path` (parent directory must exist).
  explicit PvdIndex(std::string path);

  // An index that continues the one a stopped run left at `path` (a restart): its data sets
  // before `before_s` are kept, later ones (written after the checkpoint the run restarts from)
  // dropped; a missing file gives an empty index. Throws rw::Error naming the file when it is not
  // an index this writer wrote.
  static PvdIndex resume(std::string path, double before_s);

  // Adds a data set shown at time `time_s`; `part` distinguishes data sets of the same time
  // (e.g. blades and wake), which ParaView then shows together.
  void add(double time_s, const std::string& dataset_path, int part = 0);

  const std::string& path() const { return m_path; }
  std::size_t size() const { return m_entries.size(); }

 private:
  struct Entry {
    double time_s;
    std::string file;  // relative to the .pvd's directory
    int part;
  };
  void rewrite() const;

  std::string m_path;
  std::vector<Entry> m_entries;
};

}  // namespace rw::io
