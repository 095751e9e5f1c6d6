# plinth::runs: many opaque tasks and rows at once, physics-free (it includes nothing of
# solver/ or objects/): the one thread pool, shards and ranks, the ordered row writer, the
# rank transport interface and the one progress reporter (docs/layout.md).
file(GLOB plinth_runs_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_runs ${plinth_runs_sources})
add_library(plinth::runs ALIAS plinth_runs)
target_compile_features(plinth_runs PUBLIC cxx_std_20)
target_include_directories(plinth_runs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_runs PRIVATE $<BUILD_INTERFACE:plinth_warnings> Threads::Threads)
