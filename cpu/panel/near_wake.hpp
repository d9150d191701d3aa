#pragma once
// The near-wake strip behind each trailing edge and its conversion into vortex particles
// (GENUVP, the paper sec. 2.1 and Fig. 1; Katz & Plotkin sec. 13.12 for the wake-row bookkeeping).
//
// At time t^n the strip of blade b runs from the trailing-edge ring nodes T_j along the last
// panel's chord line to the far edge E_j, a fraction eps (WakeModel::near_wake_length) of the
// distance the trailing edge travels relative to the free stream in one step:
// |E_j - T_j| = eps |U_free - V_body(T_j)| dt. Its strength equals the trailing-edge ring's
// (implicit Kutta condition, solved with the blade). Markers M_j are the strip's far edge of the
// previous step, convected with the local flow over that step. Before the solve at t^n, the region
// between E^n and M^n is released as particles with the strip strength of t^{n-1} (the dipole
// sheet that left the strip during the step):
//  - trailing vorticity: the edge E_k M_k of node line k with circulation Gamma_k - Gamma_{k-1}
//    (Gamma = 0 beyond root and tip);
//  - shed vorticity: the edge M_j M_{j+1} of strip j, summing the released region's far edge and
//    the previous region's near edge (which travelled with the markers);
//  a shed edge's vorticity (circulation x edge vector) is split over a few particles along it
//  (WakeModel::max_shed_particles_per_edge at most), so that they are about as far apart along
//  the span as the shed rows are apart streamwise (the shed vortex behind a trailing edge is then
//  resolved at the step's length, not the strip's width: Wagner's lift build-up depends on it);
//  trailing edges give one particle each;
//  - the released region's near edge stays a "pending" line vortex on E^n until the next release,
//    where together with the strip's far edge it forms the newest shed vorticity
//    Gamma^{n-1} - Gamma^n.
// Every placement scales with dt (E at eps V dt behind the trailing edge, particles between E and
// the convected markers), so the wake converges as dt -> 0. Core size: core_size_factor times the
// larger of the particle spacing along the edge and the row spacing across it (the local size of
// the released wake panel), so that the particle sheet overlaps, and at least the core that the
// particle step can integrate for the blade's strongest bound circulation (particle_stability.hpp:
// the cosine-refined tip and root strips are a few mm wide, too narrow for a tip vortex at 1 deg
// steps).
#include <cstdint>
#include <vector>

#include "common/particle_types.hpp"
#include "common/vec3.hpp"
#include "cpu/panel/panel_kernels.hpp"
#include "cpu/panel/surface_panels.hpp"

namespace rw::panel {

// Tags of released particles: blade, kind and spanwise node (strip for shed particles).
enum class WakeKind : std::int32_t { trailing = 0, shed = 1 };
constexpr std::int32_t wake_tag(int blade, WakeKind kind, int j) {
  return blade * (1 << 20) + static_cast<std::int32_t>(kind) * (1 << 16) + j;
}
constexpr int tag_blade(std::int32_t tag) { return tag >> 20; }
constexpr WakeKind tag_kind(std::int32_t tag) { return static_cast<WakeKind>((tag >> 16) & 0xf); }
constexpr int tag_node(std::int32_t tag) { return tag & 0xffff; }

class NearWake {
 public:
  // max_shed_per_edge: at most this many particles per shed edge (see above).
  NearWake(int blades, int ns, double length_factor, double core_factor, int max_shed_per_edge);

  // Far edge of the strip for the surface at the current time, from its trailing edge.
  void place_strip(int blade, const SurfacePanels& s, const Vec3& free_stream, double dt);
  // The far edge place_strip() would set, without setting it.
  std::vector<Vec3> placed_strip(const SurfacePanels& s, const Vec3& free_stream, double dt) const;
  // Steady (frozen) wake: a straight strip of the given length along a fixed direction.
  void place_straight(int blade, const SurfacePanels& s, const Vec3& direction, double length);
  const std::vector<Vec3>& strip_end(int blade) const { return m_end[blade]; }
  const std::vector<std::vector<Vec3>>& strip_ends() const { return m_end; }

  // Releases the region between strip end and markers (see above) into `out`, with the strip
  // strengths of the previous step te_gamma_prev (ns values), no core below min_core (m).
  // No-op before markers exist.
  void release(int blade, const SurfacePanels& s, const double* te_gamma_prev, double time_s,
               double min_core, particles::ParticleArrays& out);
  // Pending near edges of the latest release, as sharp segments (see release()), or with core
  // core_per_strip[j] (m) where given (the particles' field: same core as the strip's far edge
  // that the pending line cancels).
  void add_pending(SegmentSet& segments, const std::vector<double>* core_per_strip = nullptr) const;
  // Markers of the next step: the strip ends now, to be convected by the caller.
  std::vector<std::vector<Vec3>>& markers() { return m_markers; }
  void start_markers_from_strip_ends();
  bool has_markers() const { return m_has_markers; }

 private:
  int m_blades, m_ns, m_max_shed_per_edge;
  double m_length_factor, m_core_factor;
  std::vector<std::vector<Vec3>> m_end, m_markers;
  bool m_has_markers = false;
  struct Pending {
    Vec3 a, b;
    double gamma = 0.0, core = 0.0;
  };
  std::vector<std::vector<Pending>> m_pending;  // per blade, per strip
};

}  // namespace rw::panel
