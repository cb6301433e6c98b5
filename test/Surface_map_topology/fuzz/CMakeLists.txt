# libFuzzer harnesses of the package's file parsers and mesh validation (issue 6, Reliability).
# SPDX-License-Identifier: GPL-3.0-or-later
#
# With clang (libFuzzer ships with it) and SMT_BUILD_FUZZERS not explicitly OFF: one fuzzing
# executable per harness, CTest `<harness>_corpus` (one pass over corpus/<harness>) and
# `<harness>_crashes` (the reproducers of crashes/ that belong to it).
# With any other compiler (the CI's g++), or clang without libFuzzer: one program `fuzz_replay`
# that holds every harness (fuzz_replay.cpp, a single translation unit) and CTest
# `fuzz_replay_<X>` (harness fuzz_X), which feeds it the same corpus and reproducers, so that every bug the
# fuzzer found stays fixed in the normal build too.
# The reproducers of harness fuzz_X are the files crashes/X_* (for example
# crashes/mesh_obj_soup_precondition.obj for fuzz_mesh_obj).
# See README.md in this folder and run_fuzzers.sh.
set(smt_fuzz_harnesses
  fuzz_mesh_off fuzz_mesh_obj fuzz_mesh_ply fuzz_indexed_mesh
  fuzz_vtpm fuzz_landmarks fuzz_matrix
  fuzz_inp fuzz_lem fuzz_embedding_json)

# The reproducers of `harness` in crashes/ (absolute paths) in `out`.
function(smt_fuzz_crash_inputs harness out)
  string(REGEX REPLACE "^fuzz_" "" short ${harness})
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${short}_*)
  list(SORT files)
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# fuzz_replay and its tests (builds without libFuzzer). Skipped when SMT_TEST_PROGRAMS selects
# other programs (the sanitizer job): the clang fuzzing job replays the same inputs under
# ASan + UBSan.
function(smt_fuzz_replay_tests)
  if(SMT_TEST_PROGRAMS AND NOT fuzz_replay IN_LIST SMT_TEST_PROGRAMS)
    return()
  endif()
  add_executable(fuzz_replay fuzz_replay.cpp)
  target_link_libraries(fuzz_replay PRIVATE CGAL::Surface_map_topology CGAL::CGAL Eigen3::Eigen)
  # CGAL's preconditions stay checked, as in the fuzzing build (a violated one is a bug).
  target_compile_options(fuzz_replay PRIVATE -UNDEBUG)
  foreach(name ${smt_fuzz_harnesses})
    smt_fuzz_crash_inputs(${name} crashes)
    string(REGEX REPLACE "^fuzz_" "" short ${name})
    add_test(NAME fuzz_replay_${short}
             COMMAND fuzz_replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${crashes})
    set_tests_properties(fuzz_replay_${short} PROPERTIES TIMEOUT 600 LABELS fuzz)
  endforeach()
  # Bad inputs of readers that no tool reads: the reader's message (fuzz_replay --expect).
  set(lem ${CMAKE_CURRENT_SOURCE_DIR}/../data/bad_layouts)
  set(cases
    "lem|lem_ee_vertex_out_of_range.lem:6: layout vertex 4 out of range (the layout has 4 vertices)|${lem}/lem_ee_vertex_out_of_range.lem"
    "lem|lem_ee_malformed.lem:6: malformed ee line|${lem}/lem_ee_malformed.lem"
    "lem|lem_ee_bad_vertex.lem:6: malformed vertex index 'x'|${lem}/lem_ee_bad_vertex.lem"
    "lem|lem_ee_not_a_layout_edge.lem:6: no layout edge between 0 and 0|${lem}/lem_ee_not_a_layout_edge.lem"
    "lem|lem_missing_tf.lem: missing inp or tf line|${lem}/lem_missing_tf.lem"
    "lem|lem_unknown_tag.lem:5: unknown line type 'path'|${lem}/lem_unknown_tag.lem"
    "lem|lem_path_not_connected.lem:6: internal error: inserted path of layout edge 0 is not connected after refinement|${lem}/lem_path_not_connected.lem"
    "lem|does_not_exist.obj: cannot open file|${lem}/lem_missing_target.lem"
    "lem|lem_open_target.lem: the refined target a_open_target.obj has 1 boundary loop, the input target a_target_input.obj 0|${lem}/lem_open_target.lem"
    "matrix|empty_huge_columns.mat:1: matrix is 0 x 399999999999999991: a dimension larger than the file's|${CMAKE_CURRENT_SOURCE_DIR}/../data/bad_maps/empty_huge_columns.mat"
    "mesh|fan_diagonal_is_edge.off: face 0 cannot be split into a triangle fan from its first vertex: its diagonal (0, 2) is already an edge of face 1|${CMAKE_CURRENT_SOURCE_DIR}/../data/bad/fan_diagonal_is_edge.off")
  foreach(c ${cases})
    string(REPLACE "|" ";" parts "${c}")
    list(GET parts 0 reader)
    list(GET parts 1 text)
    list(GET parts 2 file)
    get_filename_component(base ${file} NAME_WE)
    add_test(NAME bad_input_${reader}_${base} COMMAND fuzz_replay --expect ${reader} "${text}" ${file})
    set_tests_properties(bad_input_${reader}_${base} PROPERTIES TIMEOUT 120 LABELS bad_input)
  endforeach()
  message(STATUS "Surface_map_topology fuzz harnesses: replayed by fuzz_replay (corpus and crashes/)")
endfunction()

option(SMT_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only)" ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "Surface_map_topology fuzz harnesses: no libFuzzer (need clang, compiler is ${CMAKE_CXX_COMPILER_ID})")
  smt_fuzz_replay_tests()
  return()
endif()
if(NOT SMT_BUILD_FUZZERS)
  message(STATUS "Surface_map_topology fuzz harnesses: SMT_BUILD_FUZZERS=OFF")
  smt_fuzz_replay_tests()
  return()
endif()

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
]] SMT_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT SMT_HAVE_LIBFUZZER)
  message(STATUS "Surface_map_topology fuzz harnesses: clang without libFuzzer")
  smt_fuzz_replay_tests()
  return()
endif()

set(SMT_FUZZ_SANITIZERS "fuzzer,address,undefined" CACHE STRING "Sanitizers of the fuzz harnesses (-fsanitize=...)")
message(STATUS "Surface_map_topology fuzz harnesses: ${smt_fuzz_harnesses} (-fsanitize=${SMT_FUZZ_SANITIZERS})")

foreach(name ${smt_fuzz_harnesses})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Surface_map_topology CGAL::CGAL Eigen3::Eigen)
  # CGAL's assertions stay on (no NDEBUG): a violated CGAL precondition is a bug the fuzzer
  # must see. Undefined behaviour aborts instead of only printing.
  target_compile_options(${name} PRIVATE -UNDEBUG -g -fsanitize=${SMT_FUZZ_SANITIZERS}
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=${SMT_FUZZ_SANITIZERS})
  # One pass over the seed corpus (crash-free inputs kept in the repo), no fuzzing.
  add_test(NAME ${name}_corpus
           COMMAND ${name} -runs=0 -timeout=10 -rss_limit_mb=2048 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name}_corpus PROPERTIES TIMEOUT 600 LABELS fuzz)
  smt_fuzz_crash_inputs(${name} crashes)
  if(crashes)
    add_test(NAME ${name}_crashes COMMAND ${name} -runs=1 -timeout=10 -rss_limit_mb=2048 ${crashes})
    set_tests_properties(${name}_crashes PROPERTIES TIMEOUT 600 LABELS fuzz)
  endif()
endforeach()

# All harnesses as one target, so that `cmake --build -j N --target smt_fuzz_harnesses` compiles
# them in parallel (a list of targets is built one after the other).
add_custom_target(smt_fuzz_harnesses DEPENDS ${smt_fuzz_harnesses})

# Writes the seeds of the layout harnesses (an embedding on a small fixed target); not a test.
add_executable(fuzz_make_layout_seeds make_layout_seeds.cpp)
target_link_libraries(fuzz_make_layout_seeds PRIVATE CGAL::Surface_map_topology CGAL::CGAL Eigen3::Eigen)
