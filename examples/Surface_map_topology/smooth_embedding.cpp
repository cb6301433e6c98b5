// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command-line tool: embeds a layout (or reads a stored embedding), smooths its paths after
// [PSS01] (thesis 4.3.4, Fig. 4.7c: straight lines in a parametrization of the two patches of
// each edge), validates the result with both validators (discrete and exact per-face polyline
// check) and writes it (.lem file set, OBJ with polylines, polylines on the input target, SVG).
#include "smt_tool.h"
#include "smt_layout_input.h"

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/smooth_embedding.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;

static const char* usage =
    "usage: smooth_embedding --target T --layout L [--landmarks F | --inp F] [options]\n"
    "Embeds the layout L into the triangle mesh T (or reads the embedding --embedding F) and\n"
    "smooths every path as a straight line in a parametrization of its two patches (thesis\n"
    "4.3.4, [PSS01]). A smoothed path is kept only if the embedding stays valid and the path is\n"
    "at most (1 + tolerance) times as long as before.\n"
    "  --target T        target triangle mesh (OFF, OBJ, PLY, ...)\n"
    "  --layout L        layout polygon mesh; its face orientation defines the rotation system\n"
    "  --landmarks F     text file: target vertex index of each layout vertex, one per line\n"
    "                    (default: the target vertex nearest to each layout vertex position)\n"
    "  --inp F           reference .inp file (lf / tif / mv lines); gives layout, target, landmarks\n"
    "  --embedding F     smooth this embedding (JSON written by embed_layout --output) instead\n"
    "                    of computing one\n"
    "  --method M        greedy (default) | praun | kraevoy | schreiner | bnb\n"
    "  --time-limit S    seconds for bnb (default 60)\n"
    "  --flip-layout     reverse the layout orientation (when it disagrees with the target)\n"
    "  --rounds N        smoothing rounds over all edges (default 3)\n"
    "  --tolerance X     relative length a smoothed path may gain over its input (default 0)\n"
    "  --taut N          sweeps pulling each straight line taut in its strip (default 0)\n"
    "  --weights W       mean-value (default) | uniform (Tutte) | cotangent\n"
    "  --output DIR      write DIR/smoothed.lem (+ .inp, OBJ files), DIR/smoothed.obj (refined\n"
    "                    target with the paths as polylines) and DIR/smoothed_polylines.txt\n"
    "                    (the paths as points of the input target)\n"
    "  --svg F           SVG snapshot of the smoothed embedding\n"
    "  --svg-before F    SVG snapshot of the embedding before smoothing\n"
    "  --json            print a JSON summary on stdout\n"
    "  --quiet           no progress on stderr\n"
    "  --help            this text\n"
    "Exit codes: 0 smoothed, 1 usage or input error, 2 no embedding found.\n";

/// Sum over the paths of the angles between consecutive segments (radians): a measure of how
/// jagged the paths are.
static double total_turning(const SMT::Layout_embedding& M) {
  using namespace SMT::internal::layout;
  double sum = 0;
  for(int e = 0; e < M.number_of_layout_edges(); ++e) {
    const auto p = M.path_points(e);
    for(std::size_t k = 1; k + 1 < p.size(); ++k) {
      const Vec3 a = vsub(p[k], p[k - 1]), b = vsub(p[k + 1], p[k]);
      const double na = vnorm(a), nb = vnorm(b);
      if(na > 0 && nb > 0) sum += std::acos(std::max(-1.0, std::min(1.0, vdot(a, b) / (na * nb))));
    }
  }
  return sum;
}

static std::string fixed3(double x) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << x;
  return o.str();
}

/// The input target shaded, the paths as colored polylines, the landmarks as numbered markers.
static void write_svg(const std::string& file, const SMT::Layout_embedding& M, const std::string& title) {
  SMT::IO::Svg_snapshot svg;
  SMT::IO::Svg_style style;
  style.title = title;
  svg.set_style(style);
  const auto& T = M.original_target();
  std::vector<std::array<int, 3>> tris;
  for(int f = 0; f < T.number_of_faces(); ++f) {
    const int h = T.face_he[f];
    tris.push_back({{T.from(h), T.to[h], T.to[T.next[h]]}});
  }
  svg.set_mesh(T.point, tris);
  for(int e = 0; e < M.number_of_layout_edges(); ++e)
    svg.add_polyline(M.path_points(e), SMT::IO::palette_color(static_cast<std::size_t>(e)), 2.0);
  for(int l = 0; l < M.number_of_layout_vertices(); ++l) svg.add_marker(T.point[M.landmark(l)], "#000000", 4.0, std::to_string(l));
  svg.write_file(file);
}

static void write_polylines(const std::string& file, const SMT::Smoothing_result& r) {
  std::ofstream out(file);
  if(!out) throw SMT::File_error("cannot write " + file + " (does the folder exist and is it writable?)");
  out << std::setprecision(17);
  out << "# smoothed paths as points of the input target: one 'path <layout edge> <points>' line per\n"
         "# layout edge, then one line per point: 'v <vertex>', 'e <u> <v> <t>' for (1-t) p(u) + t p(v),\n"
         "# or 'f <face> <b1> <b2>' for barycentric coordinates (1-b1-b2, b1, b2) of the face's corners\n";
  for(std::size_t e = 0; e < r.polylines.size(); ++e) {
    out << "path " << e << ' ' << r.polylines[e].size() << '\n';
    for(const SMT::Surface_point& p : r.polylines[e]) {
      if(p.type == SMT::Surface_point::ON_VERTEX) out << "v " << p.a << '\n';
      else if(p.type == SMT::Surface_point::ON_EDGE) out << "e " << p.a << ' ' << p.b << ' ' << p.s << '\n';
      else out << "f " << p.a << ' ' << p.s << ' ' << p.r << '\n';
    }
  }
  if(!out) throw SMT::File_error("cannot write " + file);
}

static SMT::Parametrization_weights parse_weights(const std::string& w) {
  if(w == "mean-value") return SMT::Parametrization_weights::mean_value;
  if(w == "uniform") return SMT::Parametrization_weights::uniform;
  if(w == "cotangent") return SMT::Parametrization_weights::cotangent;
  throw smt_tool::Usage_error("--weights expects mean-value, uniform or cotangent, found '" + w + "'");
}

/// Embeds with the chosen method; returns false (with `status`) when no embedding is found.
static bool compute_embedding(const SMT::Layout_embedding& M0, const std::string& method, double time_limit, bool quiet,
                              SMT::Layout_embedding& M, std::string& status) {
  if(method == "bnb") {
    SMT::Branch_and_bound_settings bs;
    bs.time_limit = time_limit;
    bs.progress = !quiet;
    const SMT::Branch_and_bound_result b = SMT::branch_and_bound_embedding(M0, bs);
    status = b.status + (b.message.empty() ? "" : ": " + b.message);
    M = b.embedding;
    return b.found;
  }
  SMT::Greedy_method gm = SMT::Greedy_method::shortest_first;
  if(method == "praun") gm = SMT::Greedy_method::praun;
  else if(method == "kraevoy") gm = SMT::Greedy_method::kraevoy;
  else if(method == "schreiner") gm = SMT::Greedy_method::schreiner;
  else if(method != "greedy") throw smt_tool::Usage_error("unknown method '" + method + "'");
  const SMT::Greedy_result g = SMT::greedy_embedding(M0, gm);
  status = g.status;
  M = g.embedding;
  return g.success;
}

int main(int argc, char** argv) {
  return smt_tool::run("smooth_embedding", usage, [&]() -> int {
    const smt_tool::Arguments args(argc, argv, {"--help", "--json", "--quiet", "--flip-layout"},
                                   {"--target", "--layout", "--landmarks", "--inp", "--embedding", "--method", "--time-limit",
                                    "--rounds", "--tolerance", "--taut", "--weights", "--output", "--svg", "--svg-before"});
    if(args.flag("--help")) { std::cout << usage; return smt_tool::success; }
    if(!args.positional().empty()) throw smt_tool::Usage_error("unexpected argument '" + args.positional().front() + "'");
    const bool quiet = args.flag("--quiet"), json = args.flag("--json");
    std::string target_file = args.value("--target"), layout_file = args.value("--layout");
    const std::string method = args.value("--method", "greedy");
    if(args.has("--landmarks") && args.has("--inp")) throw smt_tool::Usage_error("give --landmarks or --inp, not both");
    const long rounds = args.integer("--rounds", 3), taut = args.integer("--taut", 0);
    const double tolerance = args.number("--tolerance", 0.0), time_limit = args.number("--time-limit", 60.0);
    if(rounds < 0) throw smt_tool::Usage_error("--rounds expects a non-negative integer, found " + std::to_string(rounds));
    if(taut < 0) throw smt_tool::Usage_error("--taut expects a non-negative integer, found " + std::to_string(taut));
    if(!(tolerance >= 0)) throw smt_tool::Usage_error("--tolerance expects a non-negative number, found " + args.value("--tolerance"));
    if(!(time_limit > 0)) throw smt_tool::Usage_error("--time-limit expects a positive number of seconds");
    const SMT::Parametrization_weights weights = parse_weights(args.value("--weights", "mean-value"));
    if(method != "greedy" && method != "praun" && method != "kraevoy" && method != "schreiner" && method != "bnb")
      throw smt_tool::Usage_error("unknown method '" + method + "'");
    SMT::IO::Inp_file inp;
    if(args.has("--inp")) {
      inp = SMT::IO::read_inp(args.value("--inp"));
      const std::string dir = SMT::IO::internal_io::directory_of(args.value("--inp"));
      if(target_file.empty() && !inp.target_file.empty()) target_file = dir + inp.target_file;
      if(layout_file.empty() && !inp.layout_file.empty()) layout_file = dir + inp.layout_file;
    }
    if(target_file.empty() || layout_file.empty()) throw smt_tool::Usage_error("--target and --layout are required (or an --inp file naming them)");

    const auto t0 = std::chrono::steady_clock::now();
    const smt_tool::Layout_mesh target = smt_tool::read_layout_mesh(target_file, "target");
    const smt_tool::Layout_mesh layout = smt_tool::read_layout_mesh(layout_file, "layout");
    std::vector<std::size_t> landmarks;
    if(args.has("--inp")) landmarks = inp.landmarks;
    else if(args.has("--landmarks")) landmarks = smt_tool::read_landmark_file(args.value("--landmarks"));
    else landmarks = SMT::match_landmarks_by_position(target, layout);
    SMT::Layout_embedding_options opt;
    opt.flip_layout_orientation = args.flag("--flip-layout");
    opt.check_orientation = !args.has("--landmarks") && !args.has("--inp");
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, landmarks, opt);
    SMT::Layout_embedding M;
    std::string status = "read from " + args.value("--embedding");
    if(args.has("--embedding")) {
      M = SMT::IO::read_embedding_json(args.value("--embedding"), M0);
      if(!M.is_complete()) throw SMT::Invalid_input(args.value("--embedding") + ": the embedding is not complete");
    } else if(!compute_embedding(M0, method, time_limit, quiet, M, status)) {
      std::cerr << "smooth_embedding: no embedding found: " << status << std::endl;
      if(json) std::cout << smt_tool::Json_object().add("status", "no_solution").add("message", status).str() << std::endl;
      return smt_tool::no_solution;
    }
    if(!quiet) std::cerr << "smooth_embedding: embedding (" << status << "), length " << M.cost() << std::endl;
    const SMT::Smoothing_result r = SMT::smooth_embedding(
        M, SMT::parameters::length_tolerance(tolerance)
               .parametrization_weights(weights)
               .progress(!quiet)
               .number_of_iterations(static_cast<int>(rounds))
               .number_of_relaxation_steps(static_cast<int>(taut)));
    const SMT::Embedding_validation v = SMT::validate_smoothed_embedding(r);
    const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(!quiet) {
      std::cerr << "smooth_embedding: length " << r.input_length() << " -> " << r.output_length() << " ("
                << std::setprecision(3) << 100.0 * (1 - r.output_length() / r.input_length()) << std::setprecision(6)
                << "% shorter); validators " << (v.valid && v.complete ? "valid" : "INVALID") << "; " << time_s << " s" << std::endl;
      for(const auto& e : v.errors) std::cerr << "  " << e << std::endl;
      for(const auto& n : r.notes) std::cerr << "  note: " << n << std::endl;
    }
    if(!v.valid || !v.complete) throw SMT::Error("internal error: the smoothed embedding does not validate: " + v.errors.front());
    // A failed output removes the outputs written before it (no partial results).
    smt_tool::Output_files outputs;
    if(args.has("--output")) {
      const std::string dir = args.value("--output");
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if(ec) throw SMT::File_error("cannot create directories " + dir + ": " + ec.message());
      const std::string base = dir + "/smoothed";
      for(const char* file : {".lem", ".inp", "_layout.obj", "_target_input.obj", "_target.obj", ".obj", "_polylines.txt"})
        outputs.add(base + file);
      SMT::IO::write_lem(base + ".lem", r.embedding);
      SMT::IO::write_embedding_obj(base + ".obj", r.embedding);
      write_polylines(base + "_polylines.txt", r);
    }
    if(args.has("--svg-before")) {
      outputs.add(args.value("--svg-before"));
      write_svg(args.value("--svg-before"), M, "before smoothing: length " + fixed3(M.cost()));
    }
    if(args.has("--svg")) {
      outputs.add(args.value("--svg"));
      write_svg(args.value("--svg"), r.embedding, "smoothed: length " + fixed3(r.output_length()));
    }
    outputs.commit();
    if(json) {
      int accepted = 0, longer = 0, invalid = 0, skipped = 0;
      for(const auto& rd : r.rounds) {
        accepted += rd.accepted;
        longer += rd.rejected_longer;
        invalid += rd.rejected_invalid;
        skipped += rd.skipped;
      }
      smt_tool::Json_object o;
      o.add("status", "ok").add("message", status).add("method", args.has("--embedding") ? std::string("file") : method)
          .add("valid", v.valid && v.complete).add("input_length", r.input_length()).add("output_length", r.output_length())
          .add("reduction_percent", 100.0 * (1 - r.output_length() / r.input_length()))
          .add_array("round_lengths", r.round_lengths).add("rounds", static_cast<int>(r.rounds.size()))
          .add("replaced", accepted).add("rejected_longer", longer).add("rejected_invalid", invalid).add("skipped", skipped)
          .add("turning_before", total_turning(M)).add("turning_after", total_turning(r.embedding))
          .add("tolerance", tolerance).add("taut", static_cast<int>(taut))
          .add("layout_vertices", M.number_of_layout_vertices()).add("layout_edges", M.number_of_layout_edges())
          .add("target_vertices", M.original_target().number_of_vertices())
          .add("refined_vertices", r.embedding.mesh().number_of_vertices()).add("time_s", time_s);
      std::cout << o.str() << std::endl;
    }
    return smt_tool::success;
  });
}
