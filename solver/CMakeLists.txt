file(GLOB plinth_solver_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_solver ${plinth_solver_sources})
add_library(plinth::solver ALIAS plinth_solver)
target_include_directories(plinth_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(plinth_solver PUBLIC plinth::objects PRIVATE $<BUILD_INTERFACE:plinth_warnings>)
# Only the `#pragma omp simd` loops (the rest fast path): no OpenMP runtime is linked.
target_compile_options(plinth_solver PRIVATE -fopenmp-simd)
