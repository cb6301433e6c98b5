// Minimal check framework for the Surface_map_topology tests.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks always run (they do not depend on NDEBUG, unlike assert and CGAL_assertion).
// A test program calls SMT_CHECK... as often as it likes and ends with
// `return smt_test::summary();`, which prints "N passed, N failed" and returns non-zero
// when a check failed.
#ifndef SMT_TEST_H
#define SMT_TEST_H

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace smt_test {

struct Counters {
  int passed = 0;
  int failed = 0;
  int skipped = 0;
};

inline Counters& counters() {
  static Counters c;
  return c;
}

inline void report(bool ok, const char* expr, const char* file, int line, const std::string& detail = {}) {
  if(ok) {
    ++counters().passed;
  } else {
    ++counters().failed;
    std::cerr << file << ":" << line << ": CHECK FAILED: " << expr;
    if(!detail.empty()) std::cerr << " (" << detail << ")";
    std::cerr << std::endl;
  }
}

/// Marks a group of checks as skipped, with the reason (for example missing data).
inline void skip(const std::string& what) {
  ++counters().skipped;
  std::cout << "SKIPPED: " << what << std::endl;
}

inline int summary() {
  const Counters& c = counters();
  std::cout << c.passed << " passed, " << c.failed << " failed";
  if(c.skipped) std::cout << " (" << c.skipped << " skipped)";
  std::cout << std::endl;
  return c.failed == 0 && c.passed > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

/// Path of a CGAL sample mesh ("sphere.off"), or "" when the sample meshes are not available.
inline std::string cgal_mesh(const std::string& name) {
  std::string path = std::string(SMT_CGAL_MESH_DIR) + "/" + name;
  std::ifstream in(path);
  return in ? path : std::string();
}

/// Path of a CGAL sample mesh, or "" after recording that the checks that need it are skipped.
inline std::string cgal_mesh_or_skip(const std::string& name) {
  const std::string path = cgal_mesh(name);
  if(path.empty()) skip("CGAL sample mesh " + name);
  return path;
}

/// Path of a file of the shared reference data ("homology_inference/donut.obj"), or "".
inline std::string shared_data(const std::string& name) {
  std::string path = std::string(SMT_SHARED_DATA_DIR) + "/" + name;
  std::ifstream in(path);
  return in ? path : std::string();
}

/// Path of a file under this test folder's data/ directory.
inline std::string test_data(const std::string& name) {
  return std::string(SMT_SOURCE_DIR) + "/data/" + name;
}

template <class A, class B>
std::string describe_pair(const A& a, const B& b) {
  std::ostringstream s;
  s << "left = " << a << ", right = " << b;
  return s.str();
}

} // namespace smt_test

#define SMT_CHECK(cond) ::smt_test::report(static_cast<bool>(cond), #cond, __FILE__, __LINE__)

#define SMT_CHECK_EQ(a, b)                                                                     \
  do {                                                                                         \
    const auto& smt_a_ = (a);                                                                  \
    const auto& smt_b_ = (b);                                                                  \
    ::smt_test::report(smt_a_ == smt_b_, #a " == " #b, __FILE__, __LINE__,                     \
                       ::smt_test::describe_pair(smt_a_, smt_b_));                             \
  } while(false)

#define SMT_CHECK_NEAR(a, b, tol)                                                              \
  do {                                                                                         \
    const double smt_a_ = (a);                                                                 \
    const double smt_b_ = (b);                                                                 \
    ::smt_test::report(std::abs(smt_a_ - smt_b_) <= (tol), #a " ~= " #b, __FILE__, __LINE__,   \
                       ::smt_test::describe_pair(smt_a_, smt_b_));                             \
  } while(false)

#define SMT_CHECK_LE(a, b)                                                                     \
  do {                                                                                         \
    const auto& smt_a_ = (a);                                                                  \
    const auto& smt_b_ = (b);                                                                  \
    ::smt_test::report(smt_a_ <= smt_b_, #a " <= " #b, __FILE__, __LINE__,                     \
                       ::smt_test::describe_pair(smt_a_, smt_b_));                             \
  } while(false)

/// Checks that `stmt` throws an exception of type `Exception` whose what() contains `substring`.
#define SMT_CHECK_THROWS(Exception, stmt, substring)                                           \
  do {                                                                                         \
    bool smt_thrown_ = false;                                                                  \
    std::string smt_msg_;                                                                      \
    try {                                                                                      \
      stmt;                                                                                    \
    } catch(const Exception& e) {                                                              \
      smt_thrown_ = true;                                                                      \
      smt_msg_ = e.what();                                                                     \
    } catch(const std::exception& e) {                                                         \
      smt_msg_ = std::string("other exception: ") + e.what();                                  \
    }                                                                                          \
    const bool smt_ok_ = smt_thrown_ && smt_msg_.find(substring) != std::string::npos;         \
    ::smt_test::report(smt_ok_, #stmt " throws " #Exception " with \"" substring "\"",         \
                       __FILE__, __LINE__, smt_msg_.empty() ? "nothing thrown" : smt_msg_);    \
  } while(false)

#endif // SMT_TEST_H
