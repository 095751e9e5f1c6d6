# Install and export: libraries, public headers, the executable, a CMake package
# (find_package(plinth) -> plinth::objects, plinth::solver, plinth::runs, plinth::optimizer,
# plinth::spec, plinth::report, plinth::plinth)
# and plinth.pc. Included from the top-level CMakeLists.txt after the targets exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The library targets a consumer links to, by their exported names (plinth::<name>).
set(plinth_exported_libraries plinth_objects plinth_solver plinth_runs plinth_optimizer plinth_spec plinth_report)
set_target_properties(plinth_objects PROPERTIES EXPORT_NAME objects)
set_target_properties(plinth_solver PROPERTIES EXPORT_NAME solver)
set_target_properties(plinth_runs PROPERTIES EXPORT_NAME runs)
set_target_properties(plinth_optimizer PROPERTIES EXPORT_NAME optimizer)
set_target_properties(plinth_spec PROPERTIES EXPORT_NAME spec)
set_target_properties(plinth_report PROPERTIES EXPORT_NAME report)

# Shared builds: while the major version is 0, every minor release may break the ABI
# (CHANGELOG.md), so the soname carries MAJOR.MINOR until 1.0 and MAJOR from then on.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(plinth_soversion ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(plinth_soversion ${PROJECT_VERSION_MAJOR})
endif()
foreach(lib IN LISTS plinth_exported_libraries ITEMS plinth_cli)
  set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${plinth_soversion})
endforeach()
# The installed executables find the installed shared libraries, and those find each other
# (RUNPATH does not carry over to a library's own dependencies), wherever the prefix is.
file(RELATIVE_PATH plinth_bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(plinth-full PROPERTIES INSTALL_RPATH "$ORIGIN/${plinth_bin_to_lib}")
get_target_property(plinth_front_link_options plinth LINK_OPTIONS)
if(NOT "-static" IN_LIST plinth_front_link_options)  # a static front has no libraries to find
  set_target_properties(plinth PROPERTIES INSTALL_RPATH "$ORIGIN/${plinth_bin_to_lib}")
endif()
set_target_properties(${plinth_exported_libraries} plinth_cli PROPERTIES INSTALL_RPATH "$ORIGIN")

install(TARGETS ${plinth_exported_libraries} plinth
  EXPORT plinthTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The front `plinth` execs plinth-full from its own folder for the optimisation commands.
install(TARGETS plinth-full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The executable's own library (the CLI11 subcommands) is not an API: installed only when it is
# a shared library the executable needs at run time, and never exported.
get_target_property(plinth_cli_type plinth_cli TYPE)
if(plinth_cli_type STREQUAL "SHARED_LIBRARY")
  install(TARGETS plinth_cli LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
foreach(folder objects solver optimizer optimizer/runs cli/spec cli/report)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/include/plinth DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(plinth_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/plinth)
install(EXPORT plinthTargets NAMESPACE plinth:: DESTINATION ${plinth_cmake_dir})
# The config finds the PRIVATE dependencies too for static libraries: their archives leave
# the link to the consumer.
get_target_property(plinth_objects_type plinth_objects TYPE)
if(plinth_objects_type STREQUAL "STATIC_LIBRARY")
  set(PLINTH_STATIC ON)
else()
  set(PLINTH_STATIC OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/plinthConfig.cmake.in
  ${PROJECT_BINARY_DIR}/plinthConfig.cmake INSTALL_DESTINATION ${plinth_cmake_dir})
# 0.x: only the same minor version is compatible (see SOVERSION above).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(plinth_compatibility SameMinorVersion)
else()
  set(plinth_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/plinthConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${plinth_compatibility})
install(FILES ${PROJECT_BINARY_DIR}/plinthConfig.cmake ${PROJECT_BINARY_DIR}/plinthConfigVersion.cmake
        DESTINATION ${plinth_cmake_dir})

# plinth.pc: relocatable (the prefix is found from the .pc file's own folder), so that
# `cmake --install build --prefix P` gives a working file for any P. Static archives list
# their dependencies as public ones, so a plain `pkg-config --libs plinth` links.
set(plinth_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH plinth_pc_to_prefix /${plinth_pc_dir} /)
string(REGEX REPLACE "/$" "" plinth_pc_to_prefix "${plinth_pc_to_prefix}")
if(PLINTH_STATIC)
  set(PLINTH_PC_REQUIRES "nlohmann_json >= 3.11, nlopt_cxx >= 2.7, ipopt")
  set(PLINTH_PC_REQUIRES_PRIVATE "")
  set(PLINTH_PC_LIBS_EXTRA "-pthread")
else()
  set(PLINTH_PC_REQUIRES "nlohmann_json >= 3.11")
  set(PLINTH_PC_REQUIRES_PRIVATE "nlopt_cxx >= 2.7, ipopt")
  set(PLINTH_PC_LIBS_EXTRA "")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/plinth.pc.in ${PROJECT_BINARY_DIR}/plinth.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/plinth.pc DESTINATION ${plinth_pc_dir})
