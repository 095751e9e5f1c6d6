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

add_executable(plinth src/main.cpp)
target_link_libraries(plinth PRIVATE plinth::cli plinth_warnings)
target_compile_definitions(plinth PRIVATE PLINTH_VERSION="${PROJECT_VERSION}")
