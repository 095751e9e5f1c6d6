cmake_minimum_required(VERSION 3.25)
project(plinth VERSION 0.1.0 LANGUAGES CXX)

# C++20 is a usage requirement of plinth::objects (target_compile_features), so it reaches every
# target that links plinth and an installed package's consumers; -std=c++20, not gnu++20.
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PLINTH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests and benchmarks by default only when plinth is the top-level project (not inside another
# project's add_subdirectory or FetchContent).
option(PLINTH_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(PLINTH_BUILD_BENCH "Build the benchmarks in bench/" ${PROJECT_IS_TOP_LEVEL})
option(PLINTH_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; scripts/fuzz.sh)" OFF)
option(PLINTH_INSTALL "Generate the install rules, the CMake package and plinth.pc (cmake/install.cmake)"
       ${PROJECT_IS_TOP_LEVEL})
option(PLINTH_MPI "Build plinth sweep with MPI (OpenMPI from Debian; scripts/test-mpi.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(NLopt 2.7 REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)

# Warnings and sanitizers apply to plinth's own targets only (fmt's CMake style).
add_library(plinth_warnings INTERFACE)
target_compile_options(plinth_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# No fused multiply-adds unless written: results are then the same whatever the compiler inlines
# or contracts, so "bit-identical" (tests/solver/test_golden.cpp) is a property of the build.
target_compile_options(plinth_warnings INTERFACE -ffp-contract=off)
# Clang 14 (the fuzz build) does not vectorise floating-point min/max reductions even under
# `#pragma omp simd` and says so; those loops are correct as scalar loops there.
target_compile_options(plinth_warnings INTERFACE $<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>)
if(PLINTH_SANITIZE)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function)
  # when instrumented; the Release build keeps the warning.
  target_compile_options(plinth_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
  target_link_options(plinth_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(objects)
add_subdirectory(solver)
add_subdirectory(optimizer)
add_subdirectory(cli)
if(PLINTH_INSTALL)
  include(cmake/install.cmake)
endif()

if(PLINTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLINTH_BUILD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()
