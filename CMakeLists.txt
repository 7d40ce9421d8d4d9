cmake_minimum_required(VERSION 3.25)
project(thicken VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O3 without -ffast-math and without FMA contraction: results must be bitwise reproducible across
# thread counts, and the same whatever instruction set the build targets.
set(THICKEN_ARCH "native" CACHE STRING "-march= value (native: the building machine, which runs it)")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=${THICKEN_ARCH} -ffp-contract=off -DNDEBUG")
# GCC vectorises the pair loop's reads of its j particles with gather instructions. On this
# project's machines (Zen 5) an 8-lane gather costs about twice as much as loading the 8 values one
# by one (Intel CPUs with the GDS microcode mitigation are slow at them too). Without them whole
# runs are 1.07-1.08x faster (bench/RESULTS.md, vectorisation). Tuning only: the same bits.
option(THICKEN_GATHERS "Let GCC vectorise indexed reads with gather instructions" OFF)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mtune-ctrl=^use_gather,^use_gather_2parts,^use_gather_4parts" THICKEN_CAN_AVOID_GATHERS)
if(NOT THICKEN_GATHERS AND THICKEN_CAN_AVOID_GATHERS)
  string(APPEND CMAKE_CXX_FLAGS_RELEASE " -mtune-ctrl=^use_gather,^use_gather_2parts,^use_gather_4parts")
endif()
add_compile_options(-Wall -Wextra)
include(cmake/sanitize.cmake)

option(THICKEN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(THICKEN_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# The git revision is recorded in every output file (conventions.md, /parameters).
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE THICKEN_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT THICKEN_GIT_REV)
  set(THICKEN_GIT_REV "unknown")
endif()
# Reconfigure after a commit or checkout, so the recorded revision does not go stale.
if(EXISTS ${CMAKE_SOURCE_DIR}/.git/logs/HEAD)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/.git/logs/HEAD)
endif()

add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(run)
add_subdirectory(apps)
if(THICKEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(THICKEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/thickenInstall.cmake)
