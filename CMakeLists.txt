cmake_minimum_required(VERSION 3.25)
project(rotorwake VERSION 0.1.0 LANGUAGES CXX)

# CUDA is part of the build wherever nvcc is found; without it only the OpenMP backend is built.
include(CheckLanguage)
if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
  # 90 = H100. "native" would fail on machines without a GPU (CI).
  set(CMAKE_CUDA_ARCHITECTURES 90 CACHE STRING "CUDA architectures to build for")
endif()
option(RW_ENABLE_CUDA "Build the CUDA backend when nvcc is available" ON)
if(RW_ENABLE_CUDA)
  check_language(CUDA)
endif()
if(RW_ENABLE_CUDA AND CMAKE_CUDA_COMPILER)
  enable_language(CUDA)
  # CMake 3.25 predates nvcc's C++20 support and knows no flag for it: give it the flag, then ask
  # for the standard explicitly (CMAKE_CXX_STANDARD alone does not reach .cu files).
  if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
    set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
    set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  endif()
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  find_package(CUDAToolkit REQUIRED)
  set(RW_HAVE_CUDA ON)
else()
  set(RW_HAVE_CUDA OFF)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Warnings for our own code only; no global -march=native or -ffast-math (results must be portable).
add_library(rw_warnings INTERFACE)
target_compile_options(rw_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas>)

# The build's identity for `rotorwake --version`, refreshed at every build.
set(RW_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(rw_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${RW_GENERATED_DIR}/rw_revision.hpp -P ${CMAKE_SOURCE_DIR}/cmake/write_revision.cmake
  BYPRODUCTS ${RW_GENERATED_DIR}/rw_revision.hpp
  COMMENT "Recording the git revision")

enable_testing()
add_subdirectory(common)
if(RW_HAVE_CUDA)
  add_subdirectory(gpu)
endif()
add_subdirectory(cpu)
add_subdirectory(tests)
add_subdirectory(perf)

message(STATUS "rotorwake ${PROJECT_VERSION}, CUDA backend: ${RW_HAVE_CUDA}"
               " (architectures ${CMAKE_CUDA_ARCHITECTURES})")
