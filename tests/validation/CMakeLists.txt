# Checks of the validation scripts and case files (Python). They run under Debian's
# /usr/bin/python3, whose python3-numpy, python3-matplotlib and python3-yaml they use; a check
# whose module is missing exits 77, which CTest reports as skipped rather than passed.
# tests/CMakeLists.txt picks this folder up by itself (it adds every subfolder with a CMakeLists).
find_program(RW_VALIDATION_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RW_VALIDATION_PYTHON)
  find_program(RW_VALIDATION_PYTHON NAMES python3)
endif()
if(NOT RW_VALIDATION_PYTHON)
  message(STATUS "tests/validation: no python3 found; validation-script checks not registered")
  return()
endif()

# compare_hart2.py on synthetic histories with known metrics, and on malformed input.
add_test(NAME validation_compare_hart2
         COMMAND ${RW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_hart2.py)
# The case files against their sources; with the program built, `rotorwake check` on each.
if(TARGET rotorwake)
  add_test(NAME validation_case_files
           COMMAND ${RW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_case_files.py
                   $<TARGET_FILE:rotorwake>)
else()
  add_test(NAME validation_case_files
           COMMAND ${RW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_case_files.py)
endif()
set_tests_properties(validation_compare_hart2 validation_case_files PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS validation)
# plot_noise.py (plane maps and tables, line signals) and plot_coupled.py on synthetic folders.
add_test(NAME validation_plot_scripts
         COMMAND ${RW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_scripts.py)
set_tests_properties(validation_plot_scripts PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS validation)
# wake_influence.py against the Biot-Savart velocity of straight particle lines.
add_test(NAME validation_wake_influence
         COMMAND ${RW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_wake_influence.py)
set_tests_properties(validation_wake_influence PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS validation)
# The reduced UH-1H forward-flight case run by the program: periodic, complete, and the
# thickness and loading noise where each should dominate.
if(TARGET rotorwake)
  add_test(NAME validation_uh1h_forward_reduced
           COMMAND ${RW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_uh1h_forward_reduced.py
                   $<TARGET_FILE:rotorwake>)
  set_tests_properties(validation_uh1h_forward_reduced PROPERTIES TIMEOUT 300 LABELS validation)
endif()
