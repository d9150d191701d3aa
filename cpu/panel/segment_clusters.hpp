#pragma once
// The blade lattice's field on the particles with the tree code's far field (the CPU backend's
// companion of wake.summation: tree): once the particles' own sums are a tree's, the exact sum
// over every segment at every particle is most of a free-wake step.
//
// The segments are sorted along a Morton curve by their midpoints and cut into clusters of 32;
// the particles are sorted the same way and taken in groups of 32. A cluster of radius s (its
// centre to its farthest end point) whose centre is d from the group's nearest possible point is
// far when
//   s <= theta d   and   max(cluster's cores, group's cores) <= theta d,
// and then adds its dipole-order expansion (common/vortex_multipole.hpp, singular kernel): a
// straight segment of circulation Gamma from a to b is, to that order, a particle of strength
// Gamma (b - a) at its midpoint (its own length enters at the next order, O(theta^2) with the
// rest), and the segment's core changes its field at distance d by O(core^2 length^2 / d^4).
// Near clusters' segments are gathered and summed exactly by the per-target loops of the panel
// kernels (cpu/panel/segment_sums.hpp), in double.
#include <vector>

#include "common/particle_types.hpp"
#include "common/vortex_multipole.hpp"
#include "cpu/panel/panel_kernels.hpp"

namespace rw::panel {

class SegmentClusters {
 public:
  explicit SegmentClusters(const SegmentSet& segments);

  // Adds the segments' velocity (and, with want_gradient, its gradient into the non-null
  // out.grad[k]) at the particles p, pair cores max(segment core, particle core), opening angle
  // theta in (0, 1).
  void add_field(const particles::ParticleArraysView& p, const particles::MutableVelocityView& out,
                 bool want_gradient, double theta) const;

 private:
  struct Cluster {
    Vec3 centre;
    double radius = 0.0, core_max = 0.0;
    int begin = 0, end = 0;  // range of sorted segments
  };
  SegmentSet m_sorted;
  std::vector<Cluster> m_clusters;
  std::vector<particles::ClusterMoments<float>> m_moments;
};

}  // namespace rw::panel
