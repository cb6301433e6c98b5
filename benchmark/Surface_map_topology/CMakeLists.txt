# Benchmark drivers: every benchmark_*.cpp here is one program named after its file.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Surface_map_topology_Benchmarks LANGUAGES CXX)
file(GLOB smt_benchmark_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS benchmark_*.cpp)
list(SORT smt_benchmark_sources)
foreach(source ${smt_benchmark_sources})
  smt_add_program(${source})
  get_filename_component(name ${source} NAME_WE)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             ${PROJECT_SOURCE_DIR}/../../examples/Surface_map_topology/include)
endforeach()
