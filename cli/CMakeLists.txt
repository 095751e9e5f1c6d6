# The JSON layer (specs in, results out): its own library, below the subcommands.
add_subdirectory(spec)
# cli/report: plinth::report, the SVG plots, the one escaper and the HTML reports (above spec).
add_subdirectory(report)

# Every cli/src/*.cpp except main.cpp: one file per subcommand plus shared output helpers.
file(GLOB plinth_cli_sources CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM plinth_cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(plinth_cli ${plinth_cli_sources})
add_library(plinth::cli ALIAS plinth_cli)
target_include_directories(plinth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(plinth_cli
  PUBLIC plinth::report plinth::spec plinth::optimizer plinth::solver plinth::objects nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE plinth_warnings)
target_compile_definitions(plinth_cli PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")
if(PLINTH_MPI)  # `mpirun -np N plinth sweep ...` (cli/src/sweep_mpi.cpp); C API only
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(plinth_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(plinth_cli PRIVATE PLINTH_HAVE_MPI=1)
endif()

# Start-up: `plinth` is a front that runs simulate and motion info itself and execs
# plinth-full (next to it; every command) for the rest, so that a simulation does not load
# Ipopt, NLopt and their BLAS/LAPACK/MUMPS/Scotch stack: with static plinth libraries the front
# links only the objects it calls, and --as-needed drops the shared libraries none of them use.
add_executable(plinth-full src/main.cpp)
target_link_libraries(plinth-full PRIVATE plinth::cli plinth_warnings)
target_compile_definitions(plinth-full PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")
add_executable(plinth src/main.cpp)
target_compile_definitions(plinth PRIVATE PLINTH_VERSION="${PROJECT_VERSION}" PLINTH_FRONT=1)
add_dependencies(plinth plinth-full)
# Where it can be, the front is a static executable: no dynamic loader, no symbol lookups, half
# the page faults; a small simulate then starts within about 1.5 ms of /bin/true instead of
# 4.3 ms (bench_startup). It is linked from plinth's own archives by file, with their headers,
# so that the optimisation stack's shared libraries (which the front never calls) are not on
# its link line. Not with the sanitizers (they need the shared runtime), MPI or shared plinth
# libraries: then the libraries as usual, with --as-needed.
include(CheckLinkerFlag)
check_linker_flag(CXX -static PLINTH_CAN_LINK_STATIC)
if(PLINTH_CAN_LINK_STATIC AND NOT PLINTH_SANITIZE AND NOT PLINTH_MPI AND NOT BUILD_SHARED_LIBS)
  foreach(lib plinth_cli plinth_report plinth_spec plinth_optimizer plinth_runs plinth_solver plinth_objects)
    target_include_directories(plinth PRIVATE $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
    target_link_libraries(plinth PRIVATE $<TARGET_FILE:${lib}>)
    add_dependencies(plinth ${lib})
  endforeach()
  target_link_libraries(plinth PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 plinth_warnings)
  target_compile_features(plinth PRIVATE cxx_std_20)  # not inherited: no plinth target is linked
  target_link_options(plinth PRIVATE -static)
else()
  target_link_libraries(plinth PRIVATE plinth::cli plinth_warnings)
  target_link_options(plinth PRIVATE -Wl,--as-needed)
endif()
if(PLINTH_MPI)
  # Sequential MUMPS (through Ipopt) exports dummy MPI_* symbols; libmpi must come first in the
  # binary's NEEDED list or MPI_Finalize resolves to the dummy and mpirun reports an abort.
  target_link_libraries(plinth-full PRIVATE MPI::MPI_CXX)
endif()


# `import plinth` (cli/python, docs/python.md)
add_subdirectory(python)
