# Geometrically exact beam (Hodges' mixed variational intrinsic formulation) and the blade
# structure interface the aeroelastic coupling calls.
file(GLOB rw_beam_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER rw_beam_sources EXCLUDE REGEX ".*_main\\.cpp$")
add_library(rw_beam STATIC ${rw_beam_sources})
target_link_libraries(rw_beam PUBLIC rw_common Eigen3::Eigen yaml-cpp PRIVATE rw_warnings)

# Rotating frequencies and fan plot of a blade (BO105 model rotor by default): CSV for plot_fan.py.
add_executable(rw_beam_fan fan_plot_main.cpp)
target_link_libraries(rw_beam_fan PRIVATE rw_beam CLI11::CLI11 rw_warnings)
