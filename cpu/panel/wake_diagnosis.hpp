#pragma once
// What a user needs to find the particle that stopped a run: where it came from (blade, trailing
// or shed, spanwise node), how old it is, where it is and how close to a blade surface. Without it
// a stretching failure names only a number; with it the cause (a blade cutting a vortex, a root
// vortex crowding the hub) can be read off the message or found in the wake snapshot.
#include <string>
#include <vector>

#include "common/particle_types.hpp"
#include "cpu/panel/surface_panels.hpp"

namespace rw::panel {

// One sentence on the strongest particle of `cloud` at time `time_s`; omega (rad/s) turns its age
// into revolutions. The blade distance is to the nearest collocation point of `surfaces`.
std::string describe_strongest(const particles::ParticleArrays& cloud,
                               const std::vector<SurfacePanels>& surfaces, double time_s,
                               double omega);

}  // namespace rw::panel
