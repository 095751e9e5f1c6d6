file(GLOB plinth_objects_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_objects ${plinth_objects_sources})
add_library(plinth::objects ALIAS plinth_objects)
target_compile_features(plinth_objects PUBLIC cxx_std_20)
target_include_directories(plinth_objects PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_objects PRIVATE $<BUILD_INTERFACE:plinth_warnings>)
# Only the `#pragma omp simd` loop of motion validation: no OpenMP runtime is linked.
target_compile_options(plinth_objects PRIVATE -fopenmp-simd)
