# libFuzzer harnesses of the package's file parsers and mesh validation (issue 6, Reliability).
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Built only with clang (libFuzzer ships with it): either when the compiler is clang and
# SMT_BUILD_FUZZERS is not explicitly OFF, or never with another compiler. With g++ (the CI
# default) this file adds nothing, so the normal build is not slowed down.
# See README.md in this folder and run_fuzzers.sh.
option(SMT_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only)" ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "Surface_map_topology fuzz harnesses: skipped (need clang, compiler is ${CMAKE_CXX_COMPILER_ID})")
  return()
endif()
if(NOT SMT_BUILD_FUZZERS)
  message(STATUS "Surface_map_topology fuzz harnesses: skipped (SMT_BUILD_FUZZERS=OFF)")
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
  message(STATUS "Surface_map_topology fuzz harnesses: skipped (clang without libFuzzer)")
  return()
endif()

set(SMT_FUZZ_SANITIZERS "fuzzer,address,undefined" CACHE STRING "Sanitizers of the fuzz harnesses (-fsanitize=...)")
set(smt_fuzz_harnesses
  fuzz_mesh_off fuzz_mesh_obj fuzz_indexed_mesh
  fuzz_vtpm fuzz_landmarks fuzz_matrix
  fuzz_inp fuzz_lem fuzz_embedding_json)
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
  set_tests_properties(${name}_corpus PROPERTIES TIMEOUT 600)
endforeach()

# Writes the seeds of the layout harnesses (an embedding on a small fixed target); not a test.
add_executable(fuzz_make_layout_seeds make_layout_seeds.cpp)
target_link_libraries(fuzz_make_layout_seeds PRIVATE CGAL::Surface_map_topology CGAL::CGAL Eigen3::Eigen)
