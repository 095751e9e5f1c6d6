# A project outside plinth that uses an installed plinth, as a user would:
#   cmake -S tests/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<plinth prefix>
# tests/consumer/run.sh builds it this way and once more through pkg-config.
cmake_minimum_required(VERSION 3.25)
project(plinth_consumer LANGUAGES CXX)
# No CMAKE_CXX_STANDARD: C++20 comes with plinth's targets (a usage requirement).

find_package(plinth 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE plinth::report)  # brings plinth::spec, plinth::optimizer, plinth::solver, plinth::objects
