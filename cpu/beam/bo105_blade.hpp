#pragma once
// The BO105 40 % Mach-scaled model rotor blade (HELINOISE; HART II rotor) as used by Opoku &
// Nitzsche: section properties of their Table 2, rotor data of their Table 1.
#include "cpu/beam/blade_structure.hpp"

namespace rw::beam {

// R = 2 m; clamped at r = 0.44 m, the end of the root cut-out (0.22 R, HART II), because the
// paper models only the lifting surface, cantilevered at its root, and the pre-twist of
// -4 deg/m starts there (Table 1); uniform Table 2 properties (reference axis at 21 % chord, c.g.
// and tension axis on it: the paper gives no offsets); shear stiffness left practically rigid;
// precone 2.5 deg (HART II); 1050 rpm; zero collective.
BeamModel bo105_model(int n_elements = 20);

inline constexpr double kBo105NominalRpm = 1050.0;

}  // namespace rw::beam
