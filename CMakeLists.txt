cmake_minimum_required(VERSION 3.25)
project(vlpg_nav VERSION 0.1.0 LANGUAGES CXX)

# Options (defaults in one place).
option(VLPG_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VLPG_BUILD_BENCH "Build the Google Benchmark suites (needs libfaiss-dev)" ON)
option(VLPG_WERROR "Treat compiler warnings as errors" ON)
# Builds only the libFuzzer targets of tests/fuzz (needs clang; docs/fuzzing.md): the parsers'
# translation units, nothing else, in a build tree of their own (the 'fuzz' presets).
option(VLPG_FUZZ "Build only the libFuzzer targets (tests/fuzz) instead of the project" OFF)
# The instruction set for every target (Eigen code built for different ones must not be mixed).
# Empty: the compiler's portable x86-64 baseline (SSE2), what CI and the Docker image build.
# On the robot, -DVLPG_MARCH=native (or x86-64-v3 / x86-64-v4) makes CLIP 2-3x faster (README).
set(VLPG_MARCH "" CACHE STRING "-march for all targets; empty: the compiler's default")
if(VLPG_MARCH)
  add_compile_options(-march=${VLPG_MARCH})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings for our own targets only (not for third-party headers).
add_library(vlpg_warnings INTERFACE)
target_compile_options(vlpg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(VLPG_WERROR)
  target_compile_options(vlpg_warnings INTERFACE -Werror)
  if(VLPG_MARCH)
    # GCC 12 flags its own AVX-512 intrinsics header (`__m512 __Y = __Y;`) as maybe-uninitialized
    # once Eigen's vectorized code is inlined: a known false positive, kept as a warning.
    target_compile_options(vlpg_warnings INTERFACE -Wno-error=maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Debian's split OpenCV packages (libopencv-{core,imgproc,imgcodecs}-dev) ship no CMake config
# (that comes with the whole libopencv-dev), so import the three modules by hand.
find_path(VLPG_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module IN ITEMS core imgproc imgcodecs)
  find_library(VLPG_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(opencv_${module} UNKNOWN IMPORTED)
  set_target_properties(opencv_${module} PROPERTIES
    IMPORTED_LOCATION "${VLPG_OPENCV_${module}_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${VLPG_OPENCV_INCLUDE_DIR};/usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/opencv4")
endforeach()
# Debian ships the C and the C++ builds of NLopt side by side with the same package name;
# import the C++ one (libnlopt-cxx-dev: nlopt.hpp, libnlopt_cxx) explicitly.
find_path(VLPG_NLOPT_INCLUDE_DIR nlopt.hpp REQUIRED)
find_library(VLPG_NLOPT_CXX_LIBRARY nlopt_cxx REQUIRED)
add_library(vlpg_nlopt_cxx UNKNOWN IMPORTED)
set_target_properties(vlpg_nlopt_cxx PROPERTIES IMPORTED_LOCATION "${VLPG_NLOPT_CXX_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${VLPG_NLOPT_INCLUDE_DIR}")
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)

if(VLPG_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(db)
add_subdirectory(server)

if(VLPG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
