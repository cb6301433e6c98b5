# Examples and command-line tools: every .cpp here is one program named after its file.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Surface_map_topology_Examples LANGUAGES CXX)
file(GLOB smt_example_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.cpp)
list(SORT smt_example_sources)
foreach(source ${smt_example_sources})
  smt_add_program(${source})
  get_filename_component(name ${source} NAME_WE)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endforeach()
