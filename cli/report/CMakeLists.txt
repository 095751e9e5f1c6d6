# plinth::report: the SVG plots and the one escaper of SVG and HTML (plot::escape), and the
# curator's sentences of a recommendation (recommend_text.hpp, on plinth::spec's RecommendationText);
# the benchmarks draw their figures with it without the cli library.
file(GLOB plinth_report_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_report ${plinth_report_sources})
add_library(plinth::report ALIAS plinth_report)
target_compile_features(plinth_report PUBLIC cxx_std_20)
target_include_directories(plinth_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_report PUBLIC plinth::spec PRIVATE $<BUILD_INTERFACE:plinth_warnings>)
