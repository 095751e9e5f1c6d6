add_subdirectory(runs)

file(GLOB plinth_optimizer_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(plinth_optimizer ${plinth_optimizer_sources})
add_library(plinth::optimizer ALIAS plinth_optimizer)
target_include_directories(plinth_optimizer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(plinth_optimizer
  PUBLIC plinth::solver plinth::runs
  PRIVATE $<BUILD_INTERFACE:plinth_warnings> $<BUILD_INTERFACE:Eigen3::Eigen> Threads::Threads NLopt::nlopt_cxx
          PkgConfig::IPOPT)
