#pragma once
// Section drag and moment from the rotor's C81 airfoil tables, blended linearly between the
// stations' airfoils like the mean line (blade_geometry.hpp).
#include <memory>

#include "common/case_model.hpp"
#include "cpu/panel/section_loads.hpp"

namespace rw::panel {

// Null when the rotor names no airfoil table (then the loads are potential lift only).
std::unique_ptr<SectionPolars> make_c81_polars(const Rotor& rotor);

}  // namespace rw::panel
