add_library(plinth_objects
  src/body.cpp
  src/ground_motion.cpp
  src/motion_readers.cpp
  src/generators.cpp
  src/intensity.cpp
  src/default_set.cpp
  src/spec.cpp
  src/spec_keys.cpp
  src/spectra.cpp
  src/motion_pair.cpp
  src/design_spectrum.cpp
  src/floor.cpp
  src/site.cpp
  src/spec_site.cpp
)
add_library(plinth::objects ALIAS plinth_objects)
target_include_directories(plinth_objects PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_objects
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:plinth_warnings>)
# Only the `#pragma omp simd` loop of motion validation: no OpenMP runtime is linked.
target_compile_options(plinth_objects PRIVATE -fopenmp-simd)
