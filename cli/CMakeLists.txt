# Every cli/src/*.cpp except main.cpp: one file per subcommand plus shared output helpers.
file(GLOB plinth_cli_sources CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM plinth_cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(plinth_cli ${plinth_cli_sources})
add_library(plinth::cli ALIAS plinth_cli)
target_include_directories(plinth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(plinth_cli
  PUBLIC plinth::optimizer plinth::solver plinth::objects nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE plinth_warnings)
target_compile_definitions(plinth_cli PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")
# The commit in every JSON result (src/provenance.cpp): read at configure time, and a new commit
# re-runs the configure step (git's HEAD and the branch's ref are configure dependencies).
set(plinth_commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE plinth_git_head RESULT_VARIABLE plinth_git_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(plinth_git_rc EQUAL 0)
    set(plinth_commit ${plinth_git_head})
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path HEAD --git-path packed-refs
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE plinth_git_files ERROR_QUIET
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE plinth_git_ref ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(plinth_git_ref)
      execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${plinth_git_ref}
                      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE plinth_git_ref_file ERROR_QUIET
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      string(APPEND plinth_git_files "\n${plinth_git_ref_file}")
    endif()
    string(REPLACE "\n" ";" plinth_git_files "${plinth_git_files}")
    foreach(file IN LISTS plinth_git_files)
      if(EXISTS "${file}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
      endif()
    endforeach()
  endif()
endif()
set_source_files_properties(src/provenance.cpp PROPERTIES COMPILE_DEFINITIONS PLINTH_COMMIT="${plinth_commit}")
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
target_link_libraries(plinth PRIVATE plinth::cli plinth_warnings)
target_compile_definitions(plinth PRIVATE PLINTH_VERSION="${PROJECT_VERSION}" PLINTH_FRONT=1)
target_link_options(plinth PRIVATE -Wl,--as-needed)
add_dependencies(plinth plinth-full)
if(PLINTH_MPI)
  # Sequential MUMPS (through Ipopt) exports dummy MPI_* symbols; libmpi must come first in the
  # binary's NEEDED list or MPI_Finalize resolves to the dummy and mpirun reports an abort.
  target_link_libraries(plinth-full PRIVATE MPI::MPI_CXX)
endif()

# The built-in pad catalogue (objects/data/pads.json) is embedded at build time so that the
# binary needs no data files next to it; editing the JSON re-runs the configure step.
set(plinth_pads_json ${PROJECT_SOURCE_DIR}/objects/data/pads.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${plinth_pads_json})
file(READ ${plinth_pads_json} PLINTH_PADS_JSON_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/plinth_pads_json.hpp
     CONTENT "#pragma once\n// Generated from objects/data/pads.json by cli/CMakeLists.txt; do not edit.\nnamespace plinth::cli {\ninline constexpr const char* kBuiltinPadsJson = R\"plinthpads(@PLINTH_PADS_JSON_TEXT@)plinthpads\";\n}\n"
     @ONLY)
target_include_directories(plinth_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
