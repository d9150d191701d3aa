# Rotor noise: Farassat Formulation 1A (thickness and loading), observers, spectra, outputs.
file(GLOB rw_acoustics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rw_acoustics STATIC ${rw_acoustics_sources})
target_link_libraries(rw_acoustics PUBLIC rw_common OpenMP::OpenMP_CXX PRIVATE rw_warnings)
