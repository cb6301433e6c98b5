# Surface_map_topology: header-only CGAL-style package for the topology of maps between surfaces.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Surface_map_topology VERSION 0.1.0 LANGUAGES CXX)

# include(CTest) must precede find_package(CGAL), or create_single_source_cgal_program
# registers no tests (CGAL 5.5.1).
include(CTest)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SMT_BUILD_EXAMPLES "Build the examples and command-line tools" ON)
option(SMT_BUILD_TESTS "Build the test suite" ${BUILD_TESTING})
option(SMT_BUILD_BENCHMARKS "Build the benchmark drivers" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SMT_CCACHE ccache)
if(SMT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SMT_CCACHE})
endif()

# --- the header-only library target ---------------------------------------------------------
add_library(Surface_map_topology INTERFACE)
add_library(CGAL::Surface_map_topology ALIAS Surface_map_topology)
target_include_directories(Surface_map_topology INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Surface_map_topology INTERFACE cxx_std_17)

install(TARGETS Surface_map_topology EXPORT Surface_map_topologyTargets)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT Surface_map_topologyTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_DATADIR}/Surface_map_topology/cmake)
configure_package_config_file(cmake/Surface_map_topologyConfig.cmake.in
  ${PROJECT_BINARY_DIR}/Surface_map_topologyConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/Surface_map_topology/cmake)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/Surface_map_topologyConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/Surface_map_topologyConfig.cmake
              ${PROJECT_BINARY_DIR}/Surface_map_topologyConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/Surface_map_topology/cmake)
install(FILES LICENSE package_info/Surface_map_topology/license.txt
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/Surface_map_topology)

# --- data locations (never absolute paths of a particular machine in the sources) ----------
# CGAL's sample meshes ship with Debian's libcgal-demo as a tarball; extract them once.
set(SMT_CGAL_DATA_TARBALL "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL data tarball (Debian package libcgal-demo)")
set(SMT_CGAL_MESH_DIR "" CACHE PATH "Folder with CGAL's sample meshes (data/meshes)")
if(NOT SMT_CGAL_MESH_DIR)
  set(_smt_extracted "${PROJECT_BINARY_DIR}/cgal_data")
  if(NOT EXISTS "${_smt_extracted}/data/meshes/sphere.off" AND EXISTS "${SMT_CGAL_DATA_TARBALL}")
    message(STATUS "Extracting CGAL sample meshes from ${SMT_CGAL_DATA_TARBALL}")
    file(ARCHIVE_EXTRACT INPUT "${SMT_CGAL_DATA_TARBALL}" DESTINATION "${_smt_extracted}"
         PATTERNS "data/meshes/*")
  endif()
  if(EXISTS "${_smt_extracted}/data/meshes/sphere.off")
    set(SMT_CGAL_MESH_DIR "${_smt_extracted}/data/meshes")
  else()
    message(WARNING "CGAL sample meshes not found (install libcgal-demo); tests that need them are skipped")
  endif()
endif()
get_filename_component(SMT_SHARED_DATA_DIR_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(SMT_SHARED_DATA_DIR "${SMT_SHARED_DATA_DIR_DEFAULT}" CACHE PATH
    "Folder with the shared reference data (homology_inference/)")

if(SMT_BUILD_EXAMPLES OR SMT_BUILD_TESTS OR SMT_BUILD_BENCHMARKS)
  find_package(CGAL REQUIRED)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(OpenMesh CONFIG QUIET)
  include(cmake/Surface_map_topology_programs.cmake)
endif()
if(SMT_BUILD_EXAMPLES)
  add_subdirectory(examples/Surface_map_topology)
endif()
if(SMT_BUILD_TESTS)
  add_subdirectory(test/Surface_map_topology)
endif()
if(SMT_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Surface_map_topology)
endif()

# The documentation: `cmake --build build --target doc`; the test fails on any Doxygen warning.
find_program(SMT_DOXYGEN doxygen)
if(SMT_DOXYGEN)
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${SMT_DOXYGEN} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                            -DOUTPUT_DIR=${PROJECT_BINARY_DIR}/doc -P ${PROJECT_SOURCE_DIR}/doc/Surface_map_topology/check_doc.cmake)
  if(SMT_BUILD_TESTS)
    add_test(NAME doc_builds_without_warnings
             COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${SMT_DOXYGEN} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DOUTPUT_DIR=${PROJECT_BINARY_DIR}/doc_test -P ${PROJECT_SOURCE_DIR}/doc/Surface_map_topology/check_doc.cmake)
  endif()
endif()
