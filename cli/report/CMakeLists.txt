# plinth::report: the SVG/HTML layer, above plinth::spec. The SVG plots and the one escaper of
# SVG and HTML (plot::escape), and the pages and figures built on them: the recommend and
# calibrate reports, the sweep and fragility plots, the provenance line under each; and the curator's sentences of a
# recommendation (recommend_text.hpp, into plinth::spec's RecommendationText). It writes
# and reads no JSON (plinth::spec does), so that the benchmarks draw their figures from a library.
file(GLOB plinth_report_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_report ${plinth_report_sources})
add_library(plinth::report ALIAS plinth_report)
target_compile_features(plinth_report PUBLIC cxx_std_20)
target_include_directories(plinth_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_report
  PUBLIC plinth::spec plinth::optimizer plinth::solver plinth::objects
  PRIVATE $<BUILD_INTERFACE:plinth_warnings>)
