# The program as a user meets it: exit status and messages of each subcommand.
set(rw $<TARGET_FILE:rotorwake>)
set(cases ${CMAKE_SOURCE_DIR}/cases)
set(out ${CMAKE_BINARY_DIR}/cli_test_out)

add_test(NAME cli.version COMMAND ${rw} --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "rotorwake [0-9.]+ \\(revision .*backends: cpu \\(OpenMP.*CUDA device: ")

add_test(NAME cli.help COMMAND ${rw} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "run.*check")

add_test(NAME cli.check_prints_resolved_case COMMAND ${rw} check ${cases}/caradonna_tung_hover.yaml)
set_tests_properties(cli.check_prints_resolved_case PROPERTIES
  PASS_REGULAR_EXPRESSION "kinematic_viscosity: 1.46e-05  # m\\^2/s")

add_test(NAME cli.check_bad_override_fails COMMAND ${rw} check ${cases}/caradonna_tung_hover.yaml
  --set rotor.radius=-1)
set_tests_properties(cli.check_bad_override_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.check_bad_override_message COMMAND ${rw} check ${cases}/caradonna_tung_hover.yaml
  --set rotor.radius=-1)
set_tests_properties(cli.check_bad_override_message PROPERTIES
  PASS_REGULAR_EXPRESSION "--set rotor.radius=-1: rotor.radius: expected a positive number \\(m\\), found -1")

add_test(NAME cli.unknown_backend COMMAND ${rw} run ${cases}/caradonna_tung_hover.yaml --backend gpu)
set_tests_properties(cli.unknown_backend PROPERTIES WILL_FAIL TRUE)

add_test(NAME cli.missing_case_file COMMAND ${rw} run ${cases}/does_not_exist.yaml)
set_tests_properties(cli.missing_case_file PROPERTIES WILL_FAIL TRUE)

# Without a device, --backend cuda must be a clear error, not a crash. Where a device exists the
# run goes ahead, so this test only runs on machines without one (RW_TEST_HAS_GPU unset).
if(NOT DEFINED ENV{RW_TEST_HAS_GPU})
  add_test(NAME cli.cuda_without_device COMMAND ${rw} run ${cases}/caradonna_tung_hover.yaml
    --backend cuda --out ${out}/cuda)
  set_tests_properties(cli.cuda_without_device PROPERTIES
    PASS_REGULAR_EXPRESSION "--backend cuda: (no usable CUDA device|this build of rotorwake has no CUDA backend).*use --backend cpu")
endif()

# Bad input writes nothing: no output folder appears.
add_test(NAME cli.bad_input_writes_nothing COMMAND ${CMAKE_COMMAND}
  -DRW=${rw} -DCASE=${cases}/caradonna_tung_hover.yaml -DOUT=${out}/bad
  -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_writes_nothing.cmake)

# A noise job runs on its own and writes its results.
add_test(NAME cli.noise_job COMMAND ${rw} noise ${cases}/noise/uh1h_hover_thickness.yaml --out ${out}/noise)
set_tests_properties(cli.noise_job PROPERTIES PASS_REGULAR_EXPRESSION "noise results written to")

# A run that goes wrong keeps what it wrote: summary.json says failed and why.
add_test(NAME cli.failed_run_keeps_summary COMMAND ${CMAKE_COMMAND}
  -DRW=${rw} -DCASE=${cases}/caradonna_tung_hover.yaml -DOUT=${out}/failed
  -P ${CMAKE_CURRENT_SOURCE_DIR}/failed_run_keeps_summary.cmake)
