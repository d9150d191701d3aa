#pragma once
// Particles that cross a blade's lifting surface during a step are put back on the side they came
// from (DESIGN.md: particle-panel close encounters). The lifting surface is a sheet of zero
// thickness: a vortex convected through it would in reality pass round the blade, and a particle
// left on the far side sits inside the bound vorticity, whose gradient then stretches it without
// limit (the failure of long HART II and hover runs).
//
// A crossing: the signed distance to a panel's plane, h = n . (x - c), changes sign over the step
// while the point where it vanishes (linear in time for particle and panel alike) lies on the
// panel. The panel moves with its collocation point's body velocity (rotation, pitch and elastic
// motion), so a particle the blade sweeps through is caught as well as one that flows through it.
// The particle is moved along the normal to `clearance` on its original side.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/particle_types.hpp"
#include "cpu/panel/surface_panels.hpp"

namespace rw::panel {

struct CrossingCounts {
  std::size_t moved = 0;     // particles put back
  std::size_t examined = 0;  // particles near enough to a blade to be tested panel by panel
  std::vector<std::uint32_t> moved_index;  // which, ascending (a few per step of 1e5)
};

// `before` holds the positions at the start of the step, `after` the particles at its end, in the
// same order (nothing appended or pruned in between); `surfaces` are the blades at the start of
// the step. Positions in `after` are changed in place. clearance_chords: distance of a moved
// particle from the surface, in local panel chords (dc).
CrossingCounts push_out_crossings(const std::vector<SurfacePanels>& surfaces, double dt,
                                  const std::vector<Vec3>& before, particles::ParticleArrays& after,
                                  double clearance_chords);

}  // namespace rw::panel
