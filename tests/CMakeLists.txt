find_package(GTest REQUIRED)
include(GoogleTest)

# Real records are read in place from the shared folder; tests skip when it is absent.
set(PLINTH_RECORDS_DIR "${PROJECT_SOURCE_DIR}/../shared/records" CACHE PATH "Folder of real records")

# plinth_test(<name> <library> <sources...>): one test executable per top-level folder.
function(plinth_test name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main GTest::gmock plinth_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    PLINTH_RECORDS_DIR="${PLINTH_RECORDS_DIR}"
    PLINTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLINTH_BINARY="$<TARGET_FILE:plinth>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB objects_tests CONFIGURE_DEPENDS objects/*.cpp)
file(GLOB solver_tests CONFIGURE_DEPENDS solver/*.cpp)
file(GLOB optimizer_tests CONFIGURE_DEPENDS optimizer/*.cpp)
file(GLOB cli_tests CONFIGURE_DEPENDS cli/*.cpp)
if(objects_tests)
  plinth_test(test_objects plinth::objects ${objects_tests})
endif()
if(solver_tests)
  plinth_test(test_solver plinth::solver ${solver_tests})
  # test_dopri5.cpp tests the header-only integrator internals directly.
  target_include_directories(test_solver PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
  # The golden-trajectory data (tests/solver/golden/) is JSON.
  target_link_libraries(test_solver PRIVATE nlohmann_json::nlohmann_json)
endif()
if(optimizer_tests)
  plinth_test(test_optimizer plinth::optimizer ${optimizer_tests})
  # test_window.cpp tests the recommender's internal window function directly.
  target_include_directories(test_optimizer PRIVATE ${PROJECT_SOURCE_DIR}/optimizer/src)
endif()
if(cli_tests)
  plinth_test(test_cli plinth::cli ${cli_tests})
  add_dependencies(test_cli plinth)
endif()

# Python tests (pytest, Debian's /usr/bin/python3): the schema against the parsers with
# python3-jsonschema (skipped without it), and the `import plinth` module when it is built.
find_program(PLINTH_PYTEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PLINTH_PYTEST_PYTHON AND cli_tests)
  execute_process(COMMAND ${PLINTH_PYTEST_PYTHON} -c "import pytest" RESULT_VARIABLE plinth_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(plinth_no_pytest EQUAL 0)
    add_test(NAME cli.schema_jsonschema
             COMMAND ${PLINTH_PYTEST_PYTHON} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_schema.py)
    # Labelled slow: under ASan it took 175 of the suite's 320 s (the parser runs once per schema
    # case); scripts/test.sh runs it in the Release suite, and fuzz_spec drives the parser under ASan.
    set_tests_properties(cli.schema_jsonschema PROPERTIES TIMEOUT 600 LABELS slow SKIP_REGULAR_EXPRESSION "PLINTH_SKIP"
      ENVIRONMENT "PLINTH_BINARY=$<TARGET_FILE:plinth>;PLINTH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    if(TARGET plinth_python)
      add_test(NAME python.module
               COMMAND ${PLINTH_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/cli/python/tests)
      set_tests_properties(python.module PROPERTIES TIMEOUT 600
        ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:plinth_python>;PLINTH_BINARY=$<TARGET_FILE:plinth>;PLINTH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endif()
  else()
    message(STATUS "plinth: python3-pytest not found; the schema and Python module tests are not registered")
  endif()
endif()

# An outside project built against an installed prefix (tests/consumer/run.sh), through
# find_package and through pkg-config. The sanitizer build is left out: a consumer of
# instrumented archives would need the sanitizer flags too.
if(PLINTH_INSTALL AND NOT PLINTH_SANITIZE)
  add_test(NAME consumer.install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer)
  set_tests_properties(consumer.install PROPERTIES LABELS install TIMEOUT 300)
endif()

# libFuzzer targets (scripts/fuzz.sh); libFuzzer comes with clang only.
if(PLINTH_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(fuzz)
elseif(PLINTH_FUZZ)
  message(WARNING "PLINTH_FUZZ needs clang (libFuzzer); the fuzz targets are not built")
endif()
