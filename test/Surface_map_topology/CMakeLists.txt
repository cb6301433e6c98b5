# Test suite: every test_*.cpp here is one program with many checks, registered with CTest.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Surface_map_topology_Tests LANGUAGES CXX)
file(GLOB smt_test_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_*.cpp)
list(SORT smt_test_sources)
# SMT_TEST_PROGRAMS (a ;-list of test program names) builds only those, e.g. for the sanitizer
# job of scripts/quickstart.sh, so that `cmake --build` compiles them in parallel.
set(SMT_TEST_PROGRAMS "" CACHE STRING "Build only these test programs (empty: all)")
foreach(source ${smt_test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(SMT_TEST_PROGRAMS AND NOT name IN_LIST SMT_TEST_PROGRAMS)
    continue()
  endif()
  smt_add_program(${source} TEST)
  # smt_random_landmarks.h (the benchmark manifest's random:SEED rule) lives with the tools' helpers.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             ${PROJECT_SOURCE_DIR}/../../examples/Surface_map_topology/include)
endforeach()

# find_package(Surface_map_topology) from an outside project, against the installed package.
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)

# Command-line tools against a corpus of bad inputs (exit codes, messages, no partial output).
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/tool_tests.cmake OPTIONAL)

# libFuzzer harnesses of the file parsers (built with clang only; see fuzz/CMakeLists.txt).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# The benchmark's proof-curve script (Fig. 4.13 plots), where Python 3 is installed.
find_program(SMT_PYTHON3 python3)
if(SMT_PYTHON3)
  add_test(NAME proof_curves_script
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${SMT_PYTHON3} -DSOURCE_DIR=${Surface_map_topology_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/proof_curves_work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/proof_curves/run_proof_curves_test.cmake)
  # The coarse sphere targets of manifest_coarse.txt are the generator's output.
  add_test(NAME icospheres_script
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${SMT_PYTHON3} -DSOURCE_DIR=${Surface_map_topology_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/icospheres_work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/icospheres/run_icospheres_test.cmake)
endif()

# Every C++ block of README.md, compiled against the package and run (see readme/).
find_program(SMT_CCACHE_FOR_SNIPPETS ccache)
add_test(NAME readme_snippets
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${Surface_map_topology_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_snippets
                 -DCGAL_MESH_DIR=${SMT_CGAL_MESH_DIR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DLAUNCHER=${SMT_CCACHE_FOR_SNIPPETS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme/run_readme_snippets.cmake)
set_tests_properties(readme_snippets PROPERTIES TIMEOUT 2400 LABELS readme)
