# Helpers shared by examples/, test/ and benchmark/: one program per .cpp file, linked the same way.
# SPDX-License-Identifier: GPL-3.0-or-later

# smt_add_program(<source.cpp> [TEST])
# Builds one executable named after the file and links the package, CGAL, Eigen and, when
# available, OpenMesh. With TEST it is also registered with CTest.
function(smt_add_program source)
  cmake_parse_arguments(ARG "TEST" "" "" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE CGAL::Surface_map_topology CGAL::CGAL Eigen3::Eigen)
  if(TARGET OpenMeshCore)
    target_link_libraries(${name} PRIVATE OpenMeshCore)
    target_compile_definitions(${name} PRIVATE SMT_HAS_OPENMESH=1 _USE_MATH_DEFINES)
  endif()
  target_compile_definitions(${name} PRIVATE
    SMT_CGAL_MESH_DIR="${SMT_CGAL_MESH_DIR}"
    SMT_SHARED_DATA_DIR="${SMT_SHARED_DATA_DIR}"
    SMT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(ARG_TEST)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT 1500)
  endif()
endfunction()
