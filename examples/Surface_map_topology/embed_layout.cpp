// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command-line tool: embeds a layout (polygon mesh) into a triangle mesh with landmarks
// (thesis ch. 4) by branch-and-bound (4.4, default) or one of the greedy baselines, validates the result independently and
// writes it (JSON, reference .lem/.inp, OBJ polylines, SVG snapshot).
#include "smt_layout_input.h"
#include "smt_tool.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = smt_tool::Layout_mesh;

static const char* usage =
    "usage: embed_layout --target T --layout L [--landmarks F | --inp F] [options]\n"
    "Embeds the layout L (OBJ/OFF polygon mesh) into the triangle mesh T with one landmark per\n"
    "layout vertex, as non-crossing shortest paths (thesis chapter 4).\n"
    "  --target T        target triangle mesh (OFF, OBJ, PLY, ...)\n"
    "  --layout L        layout polygon mesh; its face orientation defines the rotation system\n"
    "  --landmarks F     text file: target vertex index of each layout vertex, one per line\n"
    "                    (default: the target vertex nearest to each layout vertex position)\n"
    "  --inp F           reference .inp file (lf / tif / mv lines); gives layout, target, landmarks\n"
    "  --method M        bnb (default; branch-and-bound, thesis 4.4) | greedy (shortest first,\n"
    "                    spanning tree first) | praun | kraevoy | schreiner\n"
    "  --time-limit S    seconds (default: 60 for bnb, none for greedy methods)\n"
    "  --gap G           relative optimality gap for bnb (default 0.01)\n"
    "  --threads N       bnb worker threads (default min(2, hardware threads); results do not\n"
    "                    depend on it)\n"
    "  --no-greedy-init  bnb without the greedy initial upper bound\n"
    "  --path-model P    nodes the paths may use: original (default for bnb; original vertices and\n"
    "                    midpoints of unsplit original edges, which makes the bnb lower bound sound\n"
    "                    and its 'proven' meaningful) | refined (default for greedy methods; also\n"
    "                    midpoints of edges made by refinement, as in the thesis; bnb then reports\n"
    "                    the gap reached but never 'proven')\n"
    "  --memory-limit MB bnb memory guard for the search data (default 1024)\n"
    "  --flip-layout     reverse the layout orientation (when it disagrees with the target)\n"
    "  --output DIR      write DIR/embedding.json, DIR/embedding.lem (+ .inp, OBJ files),\n"
    "                    DIR/embedding.obj and DIR/embedding.ply (refined target with the paths\n"
    "                    as polylines / edges)\n"
    "  --svg F           SVG snapshot of the embedding\n"
    "  --json            print a JSON summary on stdout: cost, lower_bound, gap, proven,\n"
    "                    time_s, time_to_best_s, states, peak_memory_mb, the greedy runs\n"
    "                    (greedy: method, success, completed, cost, time_s, status), late_greedy,\n"
    "                    best_greedy_cost, greedy_incomplete, path searches, the root's\n"
    "                    candidate and Lagrangian bounds (root_candidate_bound,\n"
    "                    root_lagrangian_bound, lagrangian_searches, lagrangian_time_s), the\n"
    "                    separating-cycle bound (root_cycle_bound, cycle_bound_time_s), the embedding\n"
    "  --quiet           no progress on stderr (errors are still printed)\n"
    "  --help            this text\n"
    "The layout is a closed surface; the target a triangle mesh of the same genus once its\n"
    "boundary loops (if any: a disk, a sphere with holes) are capped. Paths never cross a target\n"
    "boundary (they may run along it); each boundary loop ends up inside the layout face the\n"
    "method chooses, reported as outer_faces (one per loop) in the JSON summary.\n"
    "Exit codes: 0 embedded, 1 usage or input error, 2 no solution.";

static std::string first_boundary_vertex(const Mesh& m) {
  for(auto h : halfedges(m))
    if(is_border(h, m)) return " (first at vertex " + std::to_string(static_cast<std::size_t>(target(h, m))) + ")";
  return "";
}

// The layout must be a closed surface: the Euler test of make_layout_embedding() caps
// boundary loops, so an open layout would pass it. Checked here too, to name the file. Targets
// may have boundary loops (thesis 4.1): they are capped virtually (Layout_embedding_options).
static void require_closed_layout(const std::string& target_file, const Mesh& target, const std::string& layout_file,
                                  const Mesh& layout) {
  const SMT::Topology_summary t = SMT::analyze_topology(target), l = SMT::analyze_topology(layout);
  if(l.boundary_cycles > 0) {
    std::ostringstream s;
    s << layout_file << ": the layout has " << l.boundary_cycles << " boundary loop" << (l.boundary_cycles == 1 ? "" : "s")
      << first_boundary_vertex(layout) << "; the layout must be a closed surface of the genus of the target " << target_file
      << " (" << t.genus << (t.boundary_cycles > 0 ? ", its boundary loops capped" : "") << ")";
    throw SMT::Invalid_mesh(s.str());
  }
}

static double non_negative(const smt_tool::Arguments& args, const std::string& name, double fallback) {
  const double x = args.number(name, fallback);
  if(!(x >= 0)) throw smt_tool::Usage_error("option " + name + " needs a non-negative number, found '" + args.value(name) + "'");
  return x;
}

static void write_svg(const std::string& file, const SMT::Layout_embedding& E) {
  SMT::IO::Svg_snapshot svg;
  const auto& m = E.mesh();
  std::vector<std::array<int, 3>> tris;
  for(int f = 0; f < m.number_of_faces(); ++f) {
    const int h = m.face_he[f];
    tris.push_back({{m.from(h), m.to[h], m.to[m.next[h]]}});
  }
  svg.set_mesh(m.point, tris);
  for(int e = 0; e < E.number_of_layout_edges(); ++e)
    if(E.is_embedded(e)) svg.add_polyline(E.path_points(e), SMT::IO::palette_color(static_cast<std::size_t>(e)), 2.0);
  for(int l = 0; l < E.number_of_layout_vertices(); ++l)
    svg.add_marker(m.point[E.landmark(l)], "#000000", 4.0, std::to_string(l));
  svg.write_file(file);
}

// The greedy runs behind a result, as a JSON array: those of the bnb initialization, or the
// one greedy method that ran.
static std::string greedy_runs_json(const std::vector<SMT::Greedy_summary>& runs) {
  std::string s = "[";
  for(std::size_t i = 0; i < runs.size(); ++i) {
    const SMT::Greedy_summary& g = runs[i];
    smt_tool::Json_object o;
    o.add("method", SMT::greedy_method_name(g.method))
        .add("success", g.success)
        .add("completed", g.completed)
        .add("cost", g.cost)
        .add("time_s", g.time_s)
        .add("status", g.status);
    s += (i ? "," : "") + o.str();
  }
  return s + "]";
}

static int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--help", "-h", "--json", "--quiet", "--no-greedy-init", "--flip-layout"},
                                 {"--target", "--layout", "--landmarks", "--inp", "--method", "--time-limit", "--gap",
                                  "--threads", "--memory-limit", "--path-model", "--output", "--svg"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(!args.positional().empty()) throw smt_tool::Usage_error("unexpected argument '" + args.positional().front() + "'");
  const bool json = args.flag("--json"), quiet = args.flag("--quiet");
  std::string target_file = args.value("--target"), layout_file = args.value("--layout");
  const std::string landmark_file = args.value("--landmarks"), inp_file = args.value("--inp"), method = args.value("--method", "bnb");
  const std::string output_dir = args.value("--output"), svg_file = args.value("--svg");
  if(!landmark_file.empty() && !inp_file.empty()) throw smt_tool::Usage_error("give --landmarks or --inp, not both");
  SMT::IO::Inp_file inp;
  if(!inp_file.empty()) {
    inp = SMT::IO::read_inp(inp_file);
    const std::string dir = SMT::IO::internal_io::directory_of(inp_file);
    if(target_file.empty() && !inp.target_file.empty()) target_file = dir + inp.target_file;
    if(layout_file.empty() && !inp.layout_file.empty()) layout_file = dir + inp.layout_file;
  }
  if(target_file.empty() || layout_file.empty())
    throw smt_tool::Usage_error("--target and --layout are required (or an --inp file naming them)");
  SMT::Greedy_method gm = SMT::Greedy_method::shortest_first;
  const bool bnb = method == "bnb";
  if(method == "greedy") gm = SMT::Greedy_method::shortest_first;
  else if(method == "praun") gm = SMT::Greedy_method::praun;
  else if(method == "kraevoy") gm = SMT::Greedy_method::kraevoy;
  else if(method == "schreiner") gm = SMT::Greedy_method::schreiner;
  else if(!bnb) throw smt_tool::Usage_error("unknown method '" + method + "'");
  const double time_limit =
      non_negative(args, "--time-limit", bnb ? 60.0 : std::numeric_limits<double>::infinity());
  const double gap = non_negative(args, "--gap", 0.01), memory_limit = non_negative(args, "--memory-limit", 1024);
  const long threads = args.integer("--threads", SMT::default_bnb_threads());
  if(threads < 1) throw smt_tool::Usage_error("--threads needs a positive integer");
  const std::string model_name = args.value("--path-model", bnb ? "original" : "refined");
  SMT::Path_model path_model = SMT::Path_model::original_midpoints;
  if(model_name == "refined") path_model = SMT::Path_model::refined_midpoints;
  else if(model_name != "original")
    throw smt_tool::Usage_error("unknown --path-model '" + model_name + "' (expected original or refined)");

  const auto t0 = std::chrono::steady_clock::now();
  const Mesh target = smt_tool::read_layout_mesh(target_file, "target");
  const Mesh layout = smt_tool::read_layout_mesh(layout_file, "layout");
  require_closed_layout(target_file, target, layout_file, layout);
  std::vector<std::size_t> landmarks;
  if(!inp_file.empty()) landmarks = inp.landmarks;
  else if(!landmark_file.empty()) landmarks = smt_tool::read_landmark_file(landmark_file);
  else landmarks = SMT::match_landmarks_by_position(target, layout);
  SMT::Layout_embedding_options opt;
  opt.flip_layout_orientation = args.flag("--flip-layout");
  opt.allow_target_boundary = true;  // the outputs describe the embedding on the target as given
  // Explicit landmarks need not resemble the layout's geometry: compare orientations only
  // when the landmarks come from the layout positions.
  opt.check_orientation = landmark_file.empty() && inp_file.empty();
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, landmarks, opt);
  if(!quiet)
    std::cerr << "embed_layout: layout " << M0.number_of_layout_vertices() << " vertices, " << M0.number_of_layout_edges()
              << " edges, " << M0.number_of_layout_faces() << " faces; target " << M0.original_target().number_of_vertices()
              << " vertices; method " << method << std::endl;
  // One result shape for both kinds of method.
  SMT::Greedy_result r;
  SMT::Branch_and_bound_result b;
  if(bnb) {
    SMT::Branch_and_bound_settings bs;
    bs.time_limit = time_limit;
    bs.relative_gap = gap;
    bs.threads = static_cast<int>(threads);
    bs.greedy_initialization = !args.flag("--no-greedy-init");
    bs.memory_limit_mb = memory_limit;
    bs.progress = !quiet;
    bs.path_model = path_model;
    b = SMT::branch_and_bound_embedding(M0, bs);
    r.success = b.found;
    r.status = b.status + (b.message.empty() ? "" : ": " + b.message);
    r.embedding = b.embedding;
    r.cost = b.cost;
    if(M0.target_genus() > 0)
      r.warning = "target has genus " + std::to_string(M0.target_genus()) +
                  ": shortest-path embeddings need not cut it into disks (thesis 4.6.1)";
  } else {
    SMT::Greedy_settings settings;
    settings.time_limit = time_limit;
    settings.path_model = path_model;
    r = SMT::greedy_embedding(M0, gm, settings);
  }
  const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<SMT::Greedy_summary> greedy_runs = b.greedy;
  if(!bnb) greedy_runs.push_back({gm, r.success, r.cost, r.time_s, r.status, !r.interrupted});
  const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
  const bool ok = r.success && v.valid && v.complete;
  if(!quiet) {
    std::cerr << "embed_layout: " << r.status << "; cost " << smt_tool::Json_object::number(r.cost) << "; validator "
              << (v.valid ? "valid" : "INVALID") << (v.complete ? "" : " (incomplete)") << "; " << time_s << " s" << std::endl;
    for(const auto& e : v.errors) std::cerr << "  " << e << std::endl;
    if(!r.warning.empty()) std::cerr << "embed_layout: warning: " << r.warning << std::endl;
    for(std::size_t k = 0; k < v.boundary_faces.size(); ++k)
      std::cerr << "embed_layout: target boundary loop " << k << " lies in layout face " << v.boundary_faces[k] << std::endl;
  }
  // A failed output removes the outputs written before it (no partial results).
  smt_tool::Output_files outputs;
  if(ok && !output_dir.empty()) {
    std::filesystem::create_directories(output_dir);
    const std::string base = output_dir + "/embedding";
    for(const char* file : {".json", ".lem", ".inp", "_layout.obj", "_target_input.obj", "_target.obj", ".obj", ".ply"})
      outputs.add(base + file); // with the files write_lem() writes beside the others
    SMT::IO::write_embedding_json(base + ".json", r.embedding);
    SMT::IO::write_lem(base + ".lem", r.embedding);
    SMT::IO::write_embedding_obj(base + ".obj", r.embedding);
    SMT::IO::write_embedding_ply(base + ".ply", r.embedding);
  }
  if(ok && !svg_file.empty()) {  // no partial output after a failure
    outputs.add(svg_file);
    write_svg(svg_file, r.embedding);
  }
  outputs.commit();
  if(json) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto& seq = r.embedding.insertion_sequence();
    smt_tool::Json_object o;
    o.add("method", method)
        .add("status", ok ? "ok" : "no_solution")
        .add("message", r.status)
        .add("cost", ok ? r.cost : nan)
        .add("lower_bound", bnb ? b.lower_bound : nan)
        .add("gap", bnb ? b.gap : nan)
        .add("proven", bnb && b.proven && ok)
        .add("time_s", time_s)
        .add("time_to_best_s", bnb ? b.time_to_best_s : (ok ? r.time_s : nan))
        .add("states", bnb ? b.states_explored : std::size_t(0))
        .add("peak_memory_mb", bnb ? b.peak_memory_mb : 0.0)
        .add("best_source", bnb ? b.best_source : method)
        .add("late_greedy", bnb ? b.late_greedy : std::size_t(0))
        .add("best_greedy_cost", bnb ? b.best_greedy_cost : r.cost)
        .add("greedy_incomplete", bnb ? b.greedy_incomplete : std::size_t(r.interrupted ? 1 : 0))
        .raw("greedy", greedy_runs_json(greedy_runs))
        .add("path_searches", bnb ? b.path_searches : r.path_searches)
        .add("root_candidate_bound", bnb ? b.root_candidate_bound : nan)
        .add("root_lagrangian_bound", bnb ? b.root_lagrangian_bound : nan)
        .add("root_cycle_bound", bnb ? b.root_cycle_bound : nan)
        .add("cycle_bound_time_s", bnb ? b.cycle_bound_time_s : 0.0)
        .add("lagrangian_searches", bnb ? b.lagrangian_searches : std::size_t(0))
        .add("lagrangian_time_s", bnb ? b.lagrangian_time_s : 0.0)
        .add("settled_nodes", bnb ? b.settled_nodes : r.settled_nodes)
        .add("threads", bnb ? b.threads : 1)
        .add("path_model", SMT::path_model_name(path_model))
        .add("layout_vertices", M0.number_of_layout_vertices())
        .add("layout_edges", M0.number_of_layout_edges())
        .add("layout_faces", M0.number_of_layout_faces())
        .add("target_vertices", M0.original_target().number_of_vertices())
        .add("target_boundary_loops", SMT::internal::layout::count_boundary_loops(M0.original_target()))
        .add_array("outer_faces", v.boundary_faces)
        .add("refined_vertices", r.embedding.mesh().number_of_vertices())
        .add("valid", v.valid && v.complete)
        .add("swirls", SMT::count_swirls(r.embedding))
        .add("postponed_swirls", r.postponed_swirls)
        .add("warning", r.warning)
        .add_array("insertion_sequence", seq);
    std::cout << o.str() << std::endl;
  }
  if(!ok) std::cerr << "embed_layout: no valid embedding: " << r.status << std::endl;
  return ok ? smt_tool::success : smt_tool::no_solution;
}

int main(int argc, char** argv) { return smt_tool::run("embed_layout", usage, [&] { return run(argc, argv); }); }
