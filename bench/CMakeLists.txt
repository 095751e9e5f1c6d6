# Benchmarks (docs in bench/README.md; scripts/bench.sh builds Release and runs them all).
# Each bench/*.cpp with a main is one executable; rk4_baseline.cpp is the fixed-step reference
# integrator they share. All take the results folder as their first argument.

# The SVG plots come from plinth::report (cli/report), a library: bench/ links no cli sources.
add_library(plinth_bench_support STATIC rk4_baseline.cpp)
target_include_directories(plinth_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(plinth_bench_support PUBLIC plinth::report plinth::solver plinth::objects PRIVATE plinth_warnings)

set(PLINTH_RECORDS_DIR "${PROJECT_SOURCE_DIR}/../shared/records" CACHE PATH "Folder of real records")

# plinth_bench(<target> <source> [libraries...])
function(plinth_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE plinth_bench_support plinth_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE PLINTH_RECORDS_DIR="${PLINTH_RECORDS_DIR}")
endfunction()

plinth_bench(bench_work_precision work_precision.cpp)
plinth_bench(bench_scaling scaling.cpp)
plinth_bench(bench_alloc_check alloc_check.cpp)
# One simulate() of a throughput scene, for valgrind's instruction counts (bench/README).
plinth_bench(bench_instructions instructions.cpp)

# Throughput uses Google Benchmark (found in the root with find_package(benchmark QUIET)).
if(benchmark_FOUND)
  plinth_bench(bench_throughput throughput.cpp benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: bench_throughput is not built")
endif()

# The allocation check is a test too: simulate() without histories must allocate a constant,
# small number of times whatever the record length (no allocation in the hot loop).
if(PLINTH_BUILD_TESTS)
  add_test(NAME bench.alloc_check COMMAND bench_alloc_check)
endif()

# Process start-up of the plinth front against /bin/true.
plinth_bench(bench_startup startup.cpp)
add_dependencies(bench_startup plinth)

# plinth recommend over 50 records: simulations needed and wall time.
plinth_bench(bench_recommend bench_recommend.cpp plinth::optimizer)

# plinth sweep: points per second at 1 and 2 threads, machinery overhead (the cli's own sweep
# engine, plinth::spec's sweep_run.hpp).
plinth_bench(bench_sweep bench_sweep.cpp plinth::spec)
