// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command-line tool: embeds a layout (polygon mesh) into a triangle mesh with landmarks
// (thesis ch. 4) by branch-and-bound (4.4, default) or one of the greedy baselines, validates the result independently and
// writes it (JSON, reference .lem/.inp, OBJ polylines, SVG snapshot).
#include "smt_tool.h"
#include "smt_layout_input.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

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
using Mesh = CGAL::Surface_mesh<K::Point_3>;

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
    "  --threads N       bnb worker threads (default 1; results do not depend on it)\n"
    "  --no-greedy-init  bnb without the greedy initial upper bound\n"
    "  --memory-limit MB bnb memory guard for the search data (default 1024)\n"
    "  --flip-layout     reverse the layout orientation (when it disagrees with the target)\n"
    "  --output DIR      write DIR/embedding.json, DIR/embedding.lem (+ .inp, OBJ files) and\n"
    "                    DIR/embedding.obj (refined target with paths as polylines)\n"
    "  --svg F           SVG snapshot of the embedding\n"
    "  --json            print a JSON summary on stdout\n"
    "  --quiet           no progress on stderr\n"
    "  --help            this text\n"
    "Exit codes: 0 embedded, 1 usage or input error, 2 no solution.\n";

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

static Mesh read_mesh(const std::string& path, const std::string& what) { return smt_tool::read_layout_mesh(path, what); }

static std::vector<std::size_t> read_landmarks(const std::string& path) { return smt_tool::read_landmark_file(path); }

static std::string json_number(double x) {
  if(!std::isfinite(x)) return "null";
  std::ostringstream o;
  o << std::setprecision(12) << x;
  return o.str();
}

static std::string json_string(const std::string& s) {
  std::string o = "\"";
  for(char c : s) {
    if(c == '"' || c == '\\') { o += '\\'; o += c; }
    else if(static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

int main(int argc, char** argv) {
  std::string target_file, layout_file, landmark_file, inp_file, method = "bnb", output_dir, svg_file;
  double time_limit = std::numeric_limits<double>::infinity(), gap = 0.01, threads = 1, memory_limit = 1024;
  bool json = false, quiet = false, flip = false, greedy_init = true, time_given = false;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc) throw Usage_error("option " + a + " needs a value");
        return argv[++i];
      };
      auto number = [&]() {
        const std::string v = value();
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if(end == v.c_str() || *end != '\0' || !(x >= 0)) throw Usage_error("option " + a + " needs a non-negative number, got '" + v + "'");
        return x;
      };
      if(a == "--help" || a == "-h") { std::cout << usage; return 0; }
      else if(a == "--target") target_file = value();
      else if(a == "--layout") layout_file = value();
      else if(a == "--landmarks") landmark_file = value();
      else if(a == "--inp") inp_file = value();
      else if(a == "--method") method = value();
      else if(a == "--time-limit") { time_limit = number(); time_given = true; }
      else if(a == "--gap") gap = number();
      else if(a == "--threads") threads = number();
      else if(a == "--memory-limit") memory_limit = number();
      else if(a == "--no-greedy-init") greedy_init = false;
      else if(a == "--output") output_dir = value();
      else if(a == "--svg") svg_file = value();
      else if(a == "--json") json = true;
      else if(a == "--quiet") quiet = true;
      else if(a == "--flip-layout") flip = true;
      else throw Usage_error("unknown option '" + a + "'");
    }
    if(!landmark_file.empty() && !inp_file.empty()) throw Usage_error("give --landmarks or --inp, not both");
    SMT::IO::Inp_file inp;
    if(!inp_file.empty()) {
      inp = SMT::IO::read_inp(inp_file);
      const std::string dir = SMT::IO::internal_io::directory_of(inp_file);
      if(target_file.empty() && !inp.target_file.empty()) target_file = dir + inp.target_file;
      if(layout_file.empty() && !inp.layout_file.empty()) layout_file = dir + inp.layout_file;
    }
    if(target_file.empty() || layout_file.empty()) throw Usage_error("--target and --layout are required (or an --inp file naming them)");
    SMT::Greedy_method gm = SMT::Greedy_method::shortest_first;
    const bool bnb = method == "bnb";
    if(method == "greedy") gm = SMT::Greedy_method::shortest_first;
    else if(method == "praun") gm = SMT::Greedy_method::praun;
    else if(method == "kraevoy") gm = SMT::Greedy_method::kraevoy;
    else if(method == "schreiner") gm = SMT::Greedy_method::schreiner;
    else if(!bnb) throw Usage_error("unknown method '" + method + "'");
    if(bnb && !time_given) time_limit = 60;
    if(threads < 1 || threads != std::floor(threads)) throw Usage_error("--threads needs a positive integer");

    const auto t0 = std::chrono::steady_clock::now();
    const Mesh target = read_mesh(target_file, "target");
    const Mesh layout = read_mesh(layout_file, "layout");
    std::vector<std::size_t> landmarks;
    if(!inp_file.empty()) landmarks = inp.landmarks;
    else if(!landmark_file.empty()) landmarks = read_landmarks(landmark_file);
    else landmarks = SMT::match_landmarks_by_position(target, layout);
    SMT::Layout_embedding_options opt;
    opt.flip_layout_orientation = flip;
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
      bs.greedy_initialization = greedy_init;
      bs.memory_limit_mb = memory_limit;
      bs.progress = !quiet;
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
      r = SMT::greedy_embedding(M0, gm, settings);
    }
    const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
    const bool ok = r.success && v.valid && v.complete;
    if(!quiet) {
      std::cerr << "embed_layout: " << r.status << "; cost " << json_number(r.cost) << "; validator " << (v.valid ? "valid" : "INVALID")
                << (v.complete ? "" : " (incomplete)") << "; " << time_s << " s" << std::endl;
      for(const auto& e : v.errors) std::cerr << "  " << e << std::endl;
      if(!r.warning.empty()) std::cerr << "embed_layout: warning: " << r.warning << std::endl;
    }
    // A failed output removes the outputs written before it (no partial results).
    smt_tool::Output_files outputs;
    if(ok && !output_dir.empty()) {
      std::filesystem::create_directories(output_dir);
      const std::string base = output_dir + "/embedding";
      for(const char* file : {".json", ".lem", ".inp", "_layout.obj", "_target_input.obj", "_target.obj", ".obj"})
        outputs.add(base + file); // the files write_lem() writes beside the others
      SMT::IO::write_embedding_json(base + ".json", r.embedding);
      SMT::IO::write_lem(base + ".lem", r.embedding);
      SMT::IO::write_embedding_obj(base + ".obj", r.embedding);
    }
    if(!svg_file.empty()) {
      SMT::IO::Svg_snapshot svg;
      const auto& m = r.embedding.mesh();
      std::vector<std::array<int, 3>> tris;
      for(int f = 0; f < m.number_of_faces(); ++f) {
        const int h = m.face_he[f];
        tris.push_back({{m.from(h), m.to[h], m.to[m.next[h]]}});
      }
      svg.set_mesh(m.point, tris);
      for(int e = 0; e < r.embedding.number_of_layout_edges(); ++e)
        if(r.embedding.is_embedded(e))
          svg.add_polyline(r.embedding.path_points(e), SMT::IO::palette_color(static_cast<std::size_t>(e)), 2.0);
      for(int l = 0; l < r.embedding.number_of_layout_vertices(); ++l)
        svg.add_marker(m.point[r.embedding.landmark(l)], "#000000", 4.0, std::to_string(l));
      outputs.add(svg_file);
      svg.write_file(svg_file);
    }
    outputs.commit();
    if(json) {
      std::cout << "{\"method\": " << json_string(method) << ", \"status\": " << json_string(ok ? "ok" : "no_solution")
                << ", \"message\": " << json_string(r.status) << ", \"cost\": " << json_number(ok ? r.cost : NAN)
                << ", \"lower_bound\": " << json_number(bnb ? b.lower_bound : NAN) << ", \"gap\": " << json_number(bnb ? b.gap : NAN)
                << ", \"proven\": " << (bnb && b.proven && ok ? "true" : "false") << ", \"time_s\": " << json_number(time_s)
                << ", \"time_to_best_s\": " << json_number(bnb ? b.time_to_best_s : (ok ? r.time_s : NAN))
                << ", \"states\": " << (bnb ? b.states_explored : 0) << ", \"peak_memory_mb\": " << json_number(bnb ? b.peak_memory_mb : 0.0)
                << ", \"best_source\": " << json_string(bnb ? b.best_source : method) << ", \"threads\": " << (bnb ? b.threads : 1)
                << ", \"layout_vertices\": " << M0.number_of_layout_vertices() << ", \"layout_edges\": " << M0.number_of_layout_edges()
                << ", \"layout_faces\": " << M0.number_of_layout_faces()
                << ", \"target_vertices\": " << M0.original_target().number_of_vertices()
                << ", \"refined_vertices\": " << r.embedding.mesh().number_of_vertices()
                << ", \"valid\": " << (v.valid && v.complete ? "true" : "false") << ", \"swirls\": " << SMT::count_swirls(r.embedding)
                << ", \"postponed_swirls\": " << r.postponed_swirls << ", \"warning\": " << json_string(r.warning)
                << ", \"insertion_sequence\": [";
      const auto& seq = r.embedding.insertion_sequence();
      for(std::size_t k = 0; k < seq.size(); ++k) std::cout << (k ? ", " : "") << seq[k];
      std::cout << "]}" << std::endl;
    }
    return ok ? 0 : 2;
  } catch(const Usage_error& e) {
    std::cerr << "embed_layout: " << e.what() << "\n" << usage;
    return 1;
  } catch(const SMT::Error& e) {
    std::cerr << "embed_layout: error: " << e.what() << std::endl;
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "embed_layout: error: " << e.what() << std::endl;
    return 1;
  }
}
