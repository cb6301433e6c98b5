// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: dense matrix files (.mat) through IO::read_matrix, without and with an
// expected size (the first byte chooses: none, 2 x 2, 4 x any).
#include "fuzz_common.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size == 0 || size > 64 * 1024) return 0;
  const std::string path = smt_fuzz::write_file("input.mat", data + 1, size - 1);
  const long rows[] = {-1, 2, 4}, cols[] = {-1, 2, -1};
  const int mode = data[0] % 3;
  return smt_fuzz::run([&] {
    const Eigen::MatrixXd m = SMT::IO::read_matrix(path, rows[mode], cols[mode]);
    // The dimensions are bounded by the file, even of an empty matrix (loops over them must stay short).
    SMT_FUZZ_CHECK(static_cast<std::size_t>(m.rows()) <= size && static_cast<std::size_t>(m.cols()) <= size);
    SMT_FUZZ_CHECK(m.allFinite());
    if(rows[mode] >= 0) SMT_FUZZ_CHECK(m.rows() == rows[mode]);
    if(cols[mode] >= 0) SMT_FUZZ_CHECK(m.cols() == cols[mode]);
    // Every value is in the file, so the matrix is never larger than the file.
    SMT_FUZZ_CHECK(static_cast<std::size_t>(m.size()) <= size);
  });
}
