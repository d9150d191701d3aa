# Aeroelastic coupling: load transfer, schedule, trim, periodicity, checkpoints.
add_library(rw_coupling STATIC load_transfer.cpp trim_controller.cpp periodicity_monitor.cpp
  checkpoint.cpp)
target_link_libraries(rw_coupling PUBLIC rw_common PRIVATE rw_warnings)
