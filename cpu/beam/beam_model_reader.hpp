#pragma once
// Reads a blade's structural model from a case-file map (schema-checked: units, bounds, unknown
// keys and list lengths give rw::InputError with file:line:column and the key path). Layout:
//   structure:
//     stations: [0.44, 2.0]        # m from the hub centre along the reference line; first = clamp
//     elements: 20
//     precone: 2.5                 # deg
//     pitch: 0.0                   # deg, initial pitch-bearing rotation
//     rotor_speed: 1050            # rpm
//     twist: [0.0, -6.24]          # deg per station (optional, default 0)
//     mass: [0.948, 0.948]         # kg/m, and per station:
//     I11, I22, I33                # kg m^2/m about the c.g.
//     EA, GA_chord, GA_flap        # N (shear optional, default 1e12: rigid)
//     GJ, EI_flap, EI_lag          # N m^2
//     cg_chordwise, cg_flapwise, tension_chordwise, tension_flapwise   # m (optional, default 0)
#include "common/yaml_reader.hpp"
#include "cpu/beam/blade_structure.hpp"

namespace rw::beam {

BeamModel read_beam_model(input::MapReader& structure);

}  // namespace rw::beam
