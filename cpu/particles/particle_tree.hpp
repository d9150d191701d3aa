#pragma once
// Tree code for the particle sums on the CPU (Barnes & Hut 1986, with the dipole-order cluster
// expansion of common/vortex_multipole.hpp): O(N log N) work where all pairs cost O(N^2).
//
// Sources are sorted along a Morton curve and grouped into an octree of leaves of at most
// leaf_size particles; every node carries its cluster's strength, first moments, radius s (from
// its centre to its farthest particle) and cores. Targets are sorted the same way and taken
// in groups of 32 neighbours. A node is far from a group when, with d the distance from the
// node's centre to the group's nearest possible point,
//   s <= theta d                          (the expansion's error, O(theta^2) of the node's own
//                                          contribution), and
//   sigma_max^2 - sigma_min^2 <= (theta d)^2   for the Winckelmans-Leonard kernel, whose expansion
//                                          takes the node's |alpha|-weighted mean square core for
//                                          every particle: the kernel depends on the core at
//                                          O(sigma^2 (sigma_p^2 - sigma^2) / d^4), so the spread
//                                          of cores costs O(theta^2) too, or
//   sigma_max <= 0.2 theta d               for the Gaussian one, expanded as the singular kernel.
// On the HART II wake (cores 0.04 to 0.9 m, median 0.26 m) halving the spread allowed halves the
// velocity error at theta 0.25 (1.0e-3 to 5.4e-4 RMS) for twice the direct pairs; at 0.35 the
// expansion's own error dominates (2.3e-3 against 1.6e-3).
// Far nodes add their expansion; the particles of near leaves are gathered and summed pair by pair
// with the all-pairs loops of pair_interactions.cpp, so the near field is exactly that of the
// direct sum. theta -> 0 gives the direct sum itself.
#include <cstddef>

#include "cpu/particles/pair_interactions.hpp"

namespace rw::particles::cpu {

struct TreeOptions {
  double theta = 0.4;  // opening angle, in (0, 1)
  int leaf_size = 64;  // particles per leaf at most, >= 1
};

// What one call summed: pairs taken directly and node expansions evaluated (target-weighted).
struct TreeCounts {
  double near_pairs = 0.0;
  double far_evaluations = 0.0;
};

// The contract of pair_interactions (same modes, results ADDED), by the tree. Below
// kTreeMinSources sources the tree saves nothing and the call sums all pairs.
inline constexpr std::size_t kTreeMinSources = 4096;
TreeCounts tree_interactions(Kernel kernel, PairMode mode, const SourceArrays& sources,
                             const TargetArrays& targets, const PairOutputs& out,
                             const TreeOptions& options);

}  // namespace rw::particles::cpu
