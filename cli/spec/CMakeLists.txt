# plinth::spec: the JSON layer, the only user of nlohmann-json. Every spec in (the scene,
# simulate, recommend, calibrate, sweep and fragility specs with their key tables and schema)
# and the results' JSON and CSV text out; the optimizer, solver and objects below know no JSON.
file(GLOB plinth_spec_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_spec ${plinth_spec_sources})
add_library(plinth::spec ALIAS plinth_spec)
target_include_directories(plinth_spec PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_spec
  PUBLIC plinth::optimizer plinth::solver plinth::objects nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:plinth_warnings>)
# A spec's "plinth_version" is checked against this one, and the schema's title names it.
target_compile_definitions(plinth_spec PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")

# The built-in pad catalogue (objects/data/pads.json) is embedded at build time so that the
# binary needs no data files next to it; editing the JSON re-runs the configure step.
set(plinth_pads_json ${PROJECT_SOURCE_DIR}/objects/data/pads.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${plinth_pads_json})
file(READ ${plinth_pads_json} PLINTH_PADS_JSON_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/plinth_pads_json.hpp
     CONTENT "#pragma once\n// Generated from objects/data/pads.json by cli/spec/CMakeLists.txt; do not edit.\nnamespace plinth::cli {\ninline constexpr const char* kBuiltinPadsJson = R\"plinthpads(@PLINTH_PADS_JSON_TEXT@)plinthpads\";\n}\n"
     @ONLY)
target_include_directories(plinth_spec PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
