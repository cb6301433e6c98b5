// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes valid seeds of the layout harnesses for the fixed problem of fuzz_layout.h:
//   make_layout_seeds <corpus folder>
// gives <corpus>/fuzz_embedding_json/valid.json, <corpus>/fuzz_lem/valid and
// <corpus>/fuzz_inp/valid.inp (a greedy embedding of the tetrahedron layout).
#include "fuzz_layout.h"

#include <CGAL/Surface_map_topology/greedy_embedding.h>

#include <iostream>

int main(int argc, char** argv) {
  namespace SMT = CGAL::Surface_map_topology;
  if(argc != 2) { std::cerr << "usage: make_layout_seeds <corpus folder>\n"; return 1; }
  const std::string out = argv[1];
  const SMT::Greedy_result r = SMT::greedy_embedding(smt_fuzz::layout_problem(), SMT::Greedy_method::kraevoy);
  if(!r.success) { std::cerr << "greedy embedding failed: " << r.status << "\n"; return 1; }
  SMT::IO::write_embedding_json(out + "/fuzz_embedding_json/valid.json", r.embedding);
  const std::string dir = smt_fuzz::scratch_dir().string() + "/";
  SMT::IO::write_lem(dir + "a.lem", r.embedding);
  auto text = [](const std::string& p) { return SMT::IO::internal_io::read_text(p); };
  SMT::IO::internal_io::write_text(out + "/fuzz_lem/valid", text(dir + "a.lem") + "\n=====\n" + text(dir + "a.inp") +
                                                                "\n=====\n" + text(dir + "a_layout.obj") + "\n=====\n" +
                                                                text(dir + "a_target.obj"));
  SMT::IO::internal_io::write_text(out + "/fuzz_inp/valid.inp", text(dir + "a.inp"));
  std::cout << "seeds written, cost " << r.cost << "\n";
  return 0;
}
