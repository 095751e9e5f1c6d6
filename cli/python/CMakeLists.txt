# `import plinth` (docs/python.md): a pybind11 module over the CLI's own spec parsers and result
# writers. Built when Python 3 (with its headers) and pybind11 are found (Debian: python3-dev,
# pybind11-dev); tested with pytest from tests/CMakeLists.txt.
option(PLINTH_PYTHON "Build the Python module when Python 3 and pybind11 are found" ON)
# Instrumented archives would need the sanitizer runtime preloaded into python3.
if(NOT PLINTH_PYTHON OR PLINTH_SANITIZE OR PLINTH_FUZZ)
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
# Debian's interpreter (with python3-numpy) rather than a pyenv shim first on PATH; the module is
# built for, and tested with, this one (-DPython3_EXECUTABLE=... chooses another).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "plinth: Python bindings not built (need python3-dev and pybind11-dev)")
  return()
endif()
# A shared module links the static plinth libraries: they must be position-independent. Without
# semantic interposition gcc still inlines and calls directly inside them, as in the executable.
foreach(lib plinth_objects plinth_solver plinth_runs plinth_optimizer plinth_spec plinth_report plinth_cli)
  set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
  set_property(TARGET ${lib} APPEND PROPERTY COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endforeach()
pybind11_add_module(plinth_python MODULE plinth_module.cpp)
set_target_properties(plinth_python PROPERTIES OUTPUT_NAME plinth)
target_link_libraries(plinth_python PRIVATE plinth::cli plinth_warnings)
target_compile_definitions(plinth_python PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")
# The interpreter for its tests (tests/CMakeLists.txt).
set(PLINTH_PYTHON_INTERPRETER ${Python3_EXECUTABLE} CACHE INTERNAL "The Python the module is built for")
