#pragma once
// Far-wake coarsening: neighbouring particles of one vortex filament are merged into one where the
// rotor only feels their smooth far field, so that N, and the O(N^2) Biot-Savart sum, stay bounded
// while total vorticity is conserved exactly and linear impulse to second order.
#include <cstddef>

#include "common/particle_types.hpp"
#include "common/vec3.hpp"

namespace rw::particles {

// Where merging is allowed. Inside the sphere (centre, radius) nothing is merged: it holds the
// rotor and its near wake. Outside, a merged particle at distance D = |x - centre| - radius from
// the sphere must satisfy sigma <= theta * D (an opening criterion, as in a treecode): the velocity
// it induces anywhere on the sphere then differs from that of the pair it replaces by at most ~4
// theta^2 of the pair's |alpha| / (4 pi r^2) (derivation in wake_merging.cpp).
struct MergeCriteria {
  Vec3 centre;          // m, rotor hub
  double radius = 0.0;  // m, radius of the sphere that holds the rotor (blade radius)
  double theta = 0.15;  // accuracy parameter, > 0 (infinity leaves only the neighbour test)
};

struct MergeCounts {
  std::size_t before = 0, after = 0;  // particles
};

// One pass. Particles with the same tag form a filament ordered by birth_time (ties in input
// order: spanwise neighbours of a shed strip). Each filament is walked in that order and disjoint
// consecutive pairs (i, j) are merged when
//   - neither strength is zero,
//   - they are neighbours: |x_i - x_j| <= 2 max(sigma_i, sigma_j) (a filament stretched apart is
//     not resolved there; merging would cut it),
//   - their strengths are nearly parallel: |alpha_i/|alpha_i| - alpha_j/|alpha_j|| <= theta,
//   - the merged particle lies outside the sphere (D > 0) with sigma <= theta * D.
// A particle takes part in at most one merge per pass, so a pass at most halves a filament;
// repeated passes coarsen geometrically until the neighbour test stops them.
// Merged particle: alpha = alpha_i + alpha_j, position and birth time the |alpha|-weighted means,
// sigma^2 = w_i sigma_i^2 + w_j sigma_j^2 + w_i w_j |x_i - x_j|^2 with w = |alpha| / (|alpha_i| +
// |alpha_j|), tag unchanged.
// Output order: the survivors keep their input order; a merged particle takes the input slot of
// the pair's earlier-born member, its partner's slot is removed.
// O(N log N) (one sort of N indices); throws InputError for radius < 0 or theta <= 0 (or NaN).
MergeCounts merge_far_wake(ParticleArrays& cloud, const MergeCriteria& criteria);

}  // namespace rw::particles
