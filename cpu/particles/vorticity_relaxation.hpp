#pragma once
// Pedrizzetti's relaxation as a pass of its own over an engine's particles (the method and why:
// common/particle_relaxation.hpp). The coupled solver relaxes inside the engine's step instead
// (ParticleEngine::set_relaxation), which needs no gradient pass of its own; this one serves
// tests and tools that relax a given particle set once.
#include <cstddef>

#include "common/particle_engine.hpp"
#include "common/particle_relaxation.hpp"
#include "common/vec3.hpp"

namespace rw::particles {

struct RelaxationCounts {
  std::size_t relaxed = 0;    // particles turned
  double max_turn_rad = 0.0;  // largest angle between a strength and its field's vorticity before
};

// One relaxation of every particle of `engine` with factor f in [0, 1] (0: nothing, 1: full
// realignment). Costs one velocity-gradient pass of the particles on themselves. Particles whose
// field has no vorticity (|omega| below kRelaxationOmegaFloor of the largest) keep their strength.
RelaxationCounts relax_to_vorticity(ParticleEngine& engine, double factor);

}  // namespace rw::particles
