add_library(plinth_cli
  src/spec_options.cpp
  src/output.cpp
  src/cmd_simulate.cpp
  src/cmd_motion.cpp
)
add_library(plinth::cli ALIAS plinth_cli)
target_include_directories(plinth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(plinth_cli
  PUBLIC plinth::optimizer plinth::solver plinth::objects nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE plinth_warnings)
target_compile_definitions(plinth_cli PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")

add_executable(plinth src/main.cpp)
target_link_libraries(plinth PRIVATE plinth::cli plinth_warnings)
target_compile_definitions(plinth PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")
