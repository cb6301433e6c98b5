// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared pieces of the libFuzzer harnesses: temporary files for parsers that take a path,
// the rule "a typed package error is a correct outcome, anything else is a bug", and small
// fixed meshes to check parsed files against.
#ifndef SMT_FUZZ_COMMON_H
#define SMT_FUZZ_COMMON_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace smt_fuzz {

/// A per-process scratch folder (removed at exit) in the system's temporary directory.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / ("smt_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("smt_fuzz_" + std::to_string(::getpid())), ec);
    });
    return d;
  }();
  return dir;
}

/// Writes bytes to `name` in the scratch folder and returns its path.
inline std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if(!out) std::abort();  // the harness itself failed, not the package
  return path;
}
inline std::string write_file(const std::string& name, const std::string& text) {
  return write_file(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

/// Fails loudly (libFuzzer reports the abort with the input) when a harness invariant breaks.
#define SMT_FUZZ_CHECK(cond)                                                                           \
  do {                                                                                                 \
    if(!(cond)) {                                                                                      \
      std::fprintf(stderr, "SMT_FUZZ_CHECK failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__);          \
      std::abort();                                                                                    \
    }                                                                                                  \
  } while(0)

/// Aborts, printing the validator's errors, unless `v.valid` (an accepted file must give an
/// embedding that the independent validator accepts).
template <class Validation>
void check_valid(const Validation& v) {
  if(v.valid) return;
  for(const auto& e : v.errors) std::fprintf(stderr, "validate_embedding: %s\n", e.c_str());
  SMT_FUZZ_CHECK(v.valid);
}

/// Runs `body`; package errors (CGAL::Surface_map_topology::Error and subclasses) are the
/// correct reaction to bad input and are swallowed. Any other exception escapes to libFuzzer,
/// which reports it as a crash ("deadly signal" after std::terminate) with the input.
template <class Body>
int run(Body&& body) {
  try {
    body();
  } catch(const CGAL::Surface_map_topology::Error& e) {
    // An error must say something.
    SMT_FUZZ_CHECK(e.what() != nullptr && e.what()[0] != '\0');
  }
  return 0;
}

/// The octahedron: 6 vertices, 8 outward-oriented triangles (closed, genus 0).
inline std::vector<CGAL::Surface_map_topology::internal::Point> octahedron_points() {
  return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}
inline std::vector<std::vector<int>> octahedron_faces() {
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}
inline const CGAL::Surface_map_topology::internal::Indexed_mesh& octahedron() {
  static const auto m = CGAL::Surface_map_topology::internal::build_indexed_mesh(octahedron_points(), octahedron_faces());
  return m;
}

} // namespace smt_fuzz

#endif // SMT_FUZZ_COMMON_H
