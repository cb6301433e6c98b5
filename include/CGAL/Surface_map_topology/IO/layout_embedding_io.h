// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing layout embeddings: the package's own JSON format (replayable: the
// refinement history and the paths), the reference implementation's text formats (.inp: layout
// file, target file, matching vertices; .lem: refined target file and embedded vertex paths),
// and OBJ / PLY exports of the refined target with the paths as polylines.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_IO_LAYOUT_EMBEDDING_IO_H
#define CGAL_SURFACE_MAP_TOPOLOGY_IO_LAYOUT_EMBEDDING_IO_H

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace IO {

namespace internal_io {

/// A small JSON value and parser: enough for the embedding files (numbers, strings, arrays,
/// objects, booleans, null), with errors naming the file and the line.
struct Json {
  enum Kind { null_k, bool_k, number_k, string_k, array_k, object_k } kind = null_k;
  double number = 0;
  bool boolean = false;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;
  const Json* find(const std::string& k) const {
    auto it = object.find(k);
    return it == object.end() ? nullptr : &it->second;
  }
};

class Json_parser {
public:
  Json_parser(const std::string& text, const std::string& file) : s_(text), file_(file) {}
  Json parse() {
    Json v = value();
    skip();
    if(i_ != s_.size()) fail("trailing characters");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    int line = 1;
    for(std::size_t k = 0; k < i_ && k < s_.size(); ++k) line += s_[k] == '\n';
    throw File_error(file_ + ":" + std::to_string(line) + ": invalid JSON: " + what);
  }
  void skip() { while(i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_; }
  bool eat(char c) { skip(); if(i_ < s_.size() && s_[i_] == c) { ++i_; return true; } return false; }
  void expect(char c) { if(!eat(c)) fail(std::string("expected '") + c + "'"); }
  // Nesting guard: the parser is recursive, and no file of ours nests deeper than a few levels.
  struct Depth {
    int& depth;
    explicit Depth(int& d) : depth(d) { ++depth; }
    ~Depth() { --depth; }
  };
  Json value() {
    const Depth guard(depth_);
    if(depth_ > 256) fail("nesting deeper than 256 levels");
    skip();
    if(i_ >= s_.size()) fail("unexpected end of file");
    Json v;
    const char c = s_[i_];
    if(c == '{') {
      ++i_;
      v.kind = Json::object_k;
      if(eat('}')) return v;
      do {
        skip();
        Json k = value();
        if(k.kind != Json::string_k) fail("object key is not a string");
        expect(':');
        v.object[k.string] = value();
      } while(eat(','));
      expect('}');
    } else if(c == '[') {
      ++i_;
      v.kind = Json::array_k;
      if(eat(']')) return v;
      do v.array.push_back(value()); while(eat(','));
      expect(']');
    } else if(c == '"') {
      ++i_;
      v.kind = Json::string_k;
      while(i_ < s_.size() && s_[i_] != '"') {
        if(s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;
        v.string += s_[i_++];
      }
      if(i_ >= s_.size()) fail("unterminated string");
      ++i_;
    } else if(s_.compare(i_, 4, "true") == 0) { i_ += 4; v.kind = Json::bool_k; v.boolean = true; }
    else if(s_.compare(i_, 5, "false") == 0) { i_ += 5; v.kind = Json::bool_k; }
    else if(s_.compare(i_, 4, "null") == 0) { i_ += 4; }
    else {
      const char* b = s_.c_str() + i_;
      char* e = nullptr;
      v.number = std::strtod(b, &e);
      if(e == b) fail("unexpected character");
      v.kind = Json::number_k;
      i_ += static_cast<std::size_t>(e - b);
    }
    return v;
  }
  const std::string& s_;
  std::string file_;
  std::size_t i_ = 0;
  int depth_ = 0;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if(!in) throw File_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string directory_of(const std::string& path) {
  const auto k = path.find_last_of("/\\");
  return k == std::string::npos ? std::string() : path.substr(0, k + 1);
}

inline std::string file_name_of(const std::string& path) {
  const auto k = path.find_last_of("/\\");
  return k == std::string::npos ? path : path.substr(k + 1);
}

/// Writes to `path` only once the content is complete (no half-written output files).
inline void write_text(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if(!out) throw File_error("cannot write " + path);
    out << text;
    if(!out) throw File_error("cannot write " + path);
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw File_error("cannot write " + path);
  }
}

inline int json_int(const Json& v, const std::string& file, const std::string& what) {
  // Range check first: casting a non-finite or huge double to an integer is undefined.
  if(v.kind != Json::number_k || !(std::abs(v.number) <= std::numeric_limits<int>::max()) ||
     v.number != std::floor(v.number))
    throw File_error(file + ": " + what + " is not an integer in the range of int");
  return static_cast<int>(v.number);
}

inline const Json& json_field(const Json& o, const std::string& k, const std::string& file) {
  const Json* v = o.find(k);
  if(!v) throw File_error(file + ": missing field \"" + k + "\"");
  return *v;
}

/// Calls `f(tag, rest, where)` for each line of `in` that has content: `tag` is its first
/// word, `rest` the stream of the remaining words, `where` the "file:line: " prefix of errors.
/// Blank lines and `#` comments are skipped (the .inp and .lem formats).
template <class Function>
void for_each_tagged_line(std::istream& in, const std::string& path, const Function& f) {
  std::string line;
  int ln = 0;
  while(std::getline(in, line)) {
    ++ln;
    std::istringstream ss(line);
    std::string tag;
    if(!(ss >> tag) || tag[0] == '#') continue;
    f(tag, ss, path + ":" + std::to_string(ln) + ": ");
  }
}

inline std::string obj_text(const Surface_map_topology::internal::layout::Halfedge_mesh& m, const std::vector<std::vector<int>>* lines = nullptr) {
  std::ostringstream o;
  o << std::setprecision(17);
  for(const auto& p : m.point) o << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(int f = 0; f < m.number_of_faces(); ++f) {
    o << 'f';
    int h = m.face_he[f];
    do { o << ' ' << m.from(h) + 1; h = m.next[h]; } while(h != m.face_he[f]);
    o << '\n';
  }
  if(lines)
    for(const auto& l : *lines) {
      if(l.empty()) continue;
      o << 'l';
      for(int v : l) o << ' ' << v + 1;
      o << '\n';
    }
  return o.str();
}

} // namespace internal_io

/// \ingroup PkgSurfaceMapTopologyRef
/// Writes `M` as JSON: the problem sizes, landmarks, the refinement history (the two ends of
/// every split edge, in split order), the insertion sequence, the vertex paths and the cost.
/// Reading it back against the same problem replays the refinement exactly.
/// \param M the embedding
/// \return the JSON text. Complexity: O(size of the refined mesh).
inline std::string embedding_json(const Layout_embedding& M) {
  std::ostringstream o;
  o << std::setprecision(17);
  const auto& mesh = M.mesh();
  o << "{\n  \"format\": \"surface_map_topology_layout_embedding\",\n  \"version\": 1,\n";
  o << "  \"layout_vertices\": " << M.number_of_layout_vertices() << ",\n  \"layout_edges\": " << M.number_of_layout_edges()
    << ",\n  \"target_vertices\": " << M.original_target().number_of_vertices() << ",\n  \"cost\": " << M.cost() << ",\n";
  auto list = [&o](const std::vector<int>& v) {
    o << '[';
    for(std::size_t k = 0; k < v.size(); ++k) o << (k ? ", " : "") << v[k];
    o << ']';
  };
  o << "  \"landmarks\": ";
  list(M.landmarks());
  o << ",\n  \"refinement\": [";
  const int n0 = M.original_target().number_of_vertices();
  for(int v = n0; v < mesh.number_of_vertices(); ++v)
    o << (v > n0 ? ", " : "") << '[' << mesh.parent_a[v - mesh.original_vertices] << ", " << mesh.parent_b[v - mesh.original_vertices] << ']';
  o << "],\n  \"insertion_sequence\": ";
  list(M.insertion_sequence());
  o << ",\n  \"paths\": [\n";
  for(int e = 0; e < M.number_of_layout_edges(); ++e) {
    o << "    ";
    list(M.path(e));
    o << (e + 1 < M.number_of_layout_edges() ? ",\n" : "\n");
  }
  o << "  ]\n}\n";
  return o.str();
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Writes `embedding_json()` of `M` to `path`, completely or not at all.
/// \param path the output file
/// \param M the embedding
/// Throws `File_error` if the file cannot be written.
/// Complexity: O(size of the refined mesh).
inline void write_embedding_json(const std::string& path, const Layout_embedding& M) {
  internal_io::write_text(path, embedding_json(M));
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Reads an embedding written by `write_embedding_json()` for the problem of `M0` (same layout,
/// target and landmarks; checked). Throws File_error naming the file on any inconsistency.
/// \param path the JSON file
/// \param M0 the empty embedding of the problem (as built by `make_layout_embedding()`)
/// \return the embedding, with the stored refinement replayed and the paths inserted in order.
/// Complexity: O(size of the refined mesh).
inline Layout_embedding read_embedding_json(const std::string& path, const Layout_embedding& M0) {
  using namespace internal_io;
  const std::string text = read_text(path);
  const Json j = Json_parser(text, path).parse();
  if(j.kind != Json::object_k) throw File_error(path + ": not a JSON object");
  auto ints = [&](const Json& a, const std::string& what) {
    if(a.kind != Json::array_k) throw File_error(path + ": " + what + " is not an array");
    std::vector<int> v;
    for(const Json& x : a.array) v.push_back(json_int(x, path, what));
    return v;
  };
  if(json_int(json_field(j, "layout_vertices", path), path, "layout_vertices") != M0.number_of_layout_vertices() ||
     json_int(json_field(j, "layout_edges", path), path, "layout_edges") != M0.number_of_layout_edges() ||
     json_int(json_field(j, "target_vertices", path), path, "target_vertices") != M0.original_target().number_of_vertices())
    throw File_error(path + ": the embedding is for a different layout or target");
  if(ints(json_field(j, "landmarks", path), "landmarks") != M0.landmarks()) throw File_error(path + ": different landmarks");
  Layout_embedding M = M0;
  M.reset();
  try {
    const Json& ref = json_field(j, "refinement", path);
    if(ref.kind != Json::array_k) throw File_error(path + ": refinement is not an array");
    for(const Json& pr : ref.array) {
      const std::vector<int> ab = ints(pr, "refinement entry");
      if(ab.size() != 2) throw File_error(path + ": refinement entry is not a pair");
      M.split_target_edge(ab[0], ab[1]);
    }
    const std::vector<int> seq = ints(json_field(j, "insertion_sequence", path), "insertion_sequence");
    const Json& paths = json_field(j, "paths", path);
    if(paths.kind != Json::array_k || static_cast<int>(paths.array.size()) != M.number_of_layout_edges())
      throw File_error(path + ": paths must list one array per layout edge");
    for(int e : seq) {
      if(e < 0 || e >= M.number_of_layout_edges()) throw File_error(path + ": insertion_sequence entry out of range");
      M.insert_path(e, ints(paths.array[e], "path"));
    }
  } catch(const File_error&) {
    throw;
  } catch(const Error& err) {
    throw File_error(path + ": inconsistent embedding: " + err.what());
  }
  return M;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Contents of a reference `.inp` file: layout file, target file (relative to the .inp file's
/// folder, as written) and the matching vertices (landmarks) by layout vertex index.
struct Inp_file {
  /// \var target_file
  /// The target mesh file (`tif` line).

  /// The layout mesh file (`lf` line).
  std::string layout_file, target_file;
  /// The layout vertex count is `landmarks.size()`; `landmarks[i]` is the target vertex of layout vertex i.
  std::vector<std::size_t> landmarks;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Reads a `.inp` file (`lf <file>`, `tif <file>`, `mv <layout vertex> <target vertex>`, `#`
/// comments). Every layout vertex 0..n-1 must have exactly one `mv` line.
/// \param path the `.inp` file
/// \return its contents. Throws `File_error` naming the file and line for unknown or malformed
/// lines, vertices matched twice or without an `mv` line.
/// Complexity: linear in the file size.
inline Inp_file read_inp(const std::string& path) {
  std::ifstream in(path);
  if(!in) throw File_error("cannot open " + path);
  Inp_file r;
  std::map<long, long> mv;
  internal_io::for_each_tagged_line(in, path, [&](const std::string& tag, std::istringstream& ss, const std::string& where) {
    if(tag == "lf") { if(!(ss >> r.layout_file)) throw File_error(where + "missing layout file name"); }
    else if(tag == "tif") { if(!(ss >> r.target_file)) throw File_error(where + "missing target file name"); }
    else if(tag == "mv") {
      long a, b;
      std::string rest;
      if(!(ss >> a >> b) || (ss >> rest) || a < 0 || b < 0) throw File_error(where + "malformed mv line (expected two vertex indices)");
      // Landmarks are int vertex indices downstream: a larger one must not wrap around.
      if(a > std::numeric_limits<int>::max() || b > std::numeric_limits<int>::max())
        throw File_error(where + "vertex index " + std::to_string(std::max(a, b)) + " is out of the range of int");
      if(mv.count(a)) throw File_error(where + "layout vertex " + std::to_string(a) + " matched twice");
      mv[a] = b;
    } else {
      throw File_error(where + "unknown line type '" + tag + "'");
    }
  });
  long expect = 0;
  for(const auto& kv : mv) {
    if(kv.first != expect) throw File_error(path + ": layout vertex " + std::to_string(expect) + " has no mv line");
    r.landmarks.push_back(static_cast<std::size_t>(kv.second));
    ++expect;
  }
  return r;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Writes a reference `.inp` file (the inverse of `read_inp()`), completely or not at all.
/// \param path the output file
/// \param layout_file the layout file name, relative to the folder of `path`
/// \param target_file the target file name, relative to the folder of `path`
/// \param landmarks the target vertex of every layout vertex
/// Complexity: O(number of landmarks).
/// Throws `File_error` if the file cannot be written (no partial file is left).
inline void write_inp(const std::string& path, const std::string& layout_file, const std::string& target_file,
                      const std::vector<std::size_t>& landmarks) {
  std::ostringstream o;
  o << "# layout embedding input\n\nlf " << layout_file << "\ntif " << target_file << "\n\n";
  for(std::size_t i = 0; i < landmarks.size(); ++i) o << "mv " << i << ' ' << landmarks[i] << '\n';
  internal_io::write_text(path, o.str());
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Writes the reference file set for `M` next to `lem_path` (which ends in `.lem`): the .lem
/// file (`inp`, `tf` and one `ee <from> <to> : <target vertices>` line per layout halfedge), the
/// refined target `<base>_target.obj`, the input `<base>.inp`, the layout `<base>_layout.obj`
/// and the unrefined target `<base>_target_input.obj`.
/// \param lem_path the `.lem` output file; the other files get names derived from it
/// \param M the embedding
/// Throws `File_error` if a file cannot be written.
/// Complexity: O(size of the refined mesh).
inline void write_lem(const std::string& lem_path, const Layout_embedding& M) {
  using namespace internal_io;
  std::string base = lem_path;
  if(base.size() > 4 && base.compare(base.size() - 4, 4, ".lem") == 0) base.resize(base.size() - 4);
  const std::string name = file_name_of(base);
  write_text(base + "_layout.obj", obj_text(M.layout().mesh));
  write_text(base + "_target_input.obj", obj_text(M.original_target()));
  write_text(base + "_target.obj", obj_text(M.mesh()));
  std::vector<std::size_t> lm(M.landmarks().begin(), M.landmarks().end());
  write_inp(base + ".inp", name + "_layout.obj", name + "_target_input.obj", lm);
  std::ostringstream o;
  o << "# " << name << "\n\ninp " << name << ".inp\ntf " << name << "_target.obj\n\n";
  const auto& L = M.layout().mesh;
  for(int lh = 0; lh < L.number_of_halfedges(); ++lh) {
    o << "ee " << L.from(lh) << ' ' << L.to[lh] << " :";
    std::vector<int> p = M.path(lh >> 1);
    if(lh & 1) std::reverse(p.begin(), p.end());
    for(int v : p) o << ' ' << v;
    o << '\n';
  }
  write_text(lem_path, o.str());
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Reads a `.lem` file set. The result is an embedding on the refined target of the file (its
/// original target is that refined mesh), with the layout and landmarks of the `.inp` file.
/// \param lem_path the `.lem` file
/// \return the embedding. Throws `File_error` naming the file (and line) when a file is missing
/// or malformed.
/// Complexity: linear in the sizes of the files.
inline Layout_embedding read_lem(const std::string& lem_path) {
  using namespace internal_io;
  using namespace Surface_map_topology::internal::layout;
  std::ifstream in(lem_path);
  if(!in) throw File_error("cannot open " + lem_path);
  const std::string dir = directory_of(lem_path);
  std::string inp, tf;
  std::vector<std::tuple<int, int, std::vector<int>, std::string>> ee;
  for_each_tagged_line(in, lem_path, [&](const std::string& tag, std::istringstream& ss, const std::string& where) {
    if(tag == "inp") ss >> inp;
    else if(tag == "tf") ss >> tf;
    else if(tag == "ee") {
      int a, b;
      std::string colon;
      if(!(ss >> a >> b >> colon) || colon != ":") throw File_error(where + "malformed ee line");
      std::vector<int> p;
      std::string tok;
      while(ss >> tok) {
        char* e = nullptr;
        const long v = std::strtol(tok.c_str(), &e, 10);
        if(*e != '\0' || v < 0 || v > std::numeric_limits<int>::max()) throw File_error(where + "malformed vertex index '" + tok + "'");
        p.push_back(static_cast<int>(v));
      }
      ee.emplace_back(a, b, p, where);
    } else {
      throw File_error(where + "unknown line type '" + tag + "'");
    }
  });
  if(inp.empty() || tf.empty()) throw File_error(lem_path + ": missing inp or tf line");
  const Inp_file input = read_inp(dir + inp);
  auto load = [&](const std::string& file, const std::string& what) {
    const Polygon_soup soup = read_polygon_soup(file); // file:line errors of the mesh readers
    Halfedge_mesh m = build_halfedge_mesh(static_cast<int>(soup.points.size()), soup.polygons, what + " " + file);
    m.point = soup.points;
    return m;
  };
  auto L = std::make_shared<Layout_data>();
  L->mesh = load(dir + input.layout_file, "layout");
  L->has_positions = true;
  L->boundary_loops = count_boundary_loops(L->mesh);
  L->genus = genus(L->mesh);
  auto T = std::make_shared<Halfedge_mesh>(load(dir + tf, "target"));
  std::vector<int> lm(input.landmarks.begin(), input.landmarks.end());
  Layout_embedding_options opt;
  opt.check_orientation = false;
  // Refinement never touches the boundary: the refined target may have holes only where the
  // input target of the .inp file has them (a face lost from the refined target is an error).
  if(const int holes = count_boundary_loops(*T)) {
    const int input_holes = count_boundary_loops(load(dir + input.target_file, "target"));
    if(holes != input_holes)
      throw File_error(lem_path + ": the refined target " + tf + " has " + std::to_string(holes) + " boundary loop" +
                       (holes > 1 ? "s" : "") + ", the input target " + input.target_file + " " + std::to_string(input_holes));
    opt.allow_target_boundary = true;  // as embed_layout does
  }
  try {
    check_embedding_input(*L, *T, lm, opt);
  } catch(const File_error&) {
    throw;
  } catch(const Error& err) { // name the file set that holds the inconsistency
    throw File_error(lem_path + ": " + err.what());
  }
  Layout_embedding M(L, T, lm);
  for(const auto& t : ee) {
    const int a = std::get<0>(t), b = std::get<1>(t);
    std::vector<int> p = std::get<2>(t);
    // find_halfedge() indexes by vertex: the file's indices are checked first.
    const int nl = L->mesh.number_of_vertices();
    if(a < 0 || a >= nl || b < 0 || b >= nl)
      throw File_error(std::get<3>(t) + "layout vertex " + std::to_string(a < 0 || a >= nl ? a : b) +
                       " out of range (the layout has " + std::to_string(nl) + " vertices)");
    const int h = L->mesh.find_halfedge(a, b);
    if(h < 0) throw File_error(std::get<3>(t) + "no layout edge between " + std::to_string(a) + " and " + std::to_string(b));
    if(p.empty() || M.is_embedded(h >> 1)) continue;  // each edge appears once per direction
    if(h & 1) std::reverse(p.begin(), p.end());
    try {
      M.insert_path(h >> 1, p);
    } catch(const Error& err) {
      throw File_error(std::get<3>(t) + err.what());
    }
  }
  // The file set is not trusted: an embedding the independent validator rejects (for example
  // on a target whose topology the layout does not have) is an input error, not a result.
  const Embedding_validation v = validate_embedding(M);
  if(!v.valid)
    throw File_error(lem_path + ": the embedding is not valid: " + (v.errors.empty() ? std::string("?") : v.errors.front()) +
                     (v.errors.size() > 1 ? " (and " + std::to_string(v.errors.size() - 1) + " more)" : ""));
  return M;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// OBJ export of the refined target with one polyline (`l` line) per embedded path.
/// \param path the output file (written completely or not at all)
/// \param M the embedding
/// Complexity: O(size of the refined mesh).
/// Throws `File_error` if the file cannot be written (no partial file is left).
inline void write_embedding_obj(const std::string& path, const Layout_embedding& M) {
  internal_io::write_text(path, internal_io::obj_text(M.mesh(), &M.paths()));
}

/// \ingroup PkgSurfaceMapTopologyRef
/// PLY export (ASCII) of the refined target with the embedded paths: the `vertex` and `face`
/// elements are the refined mesh, the `edge` element lists every path segment with the
/// `layout_edge` it belongs to (PLY's usual element for line segments).
/// \param path the output file (written completely or not at all)
/// \param M the embedding
/// Complexity: O(size of the refined mesh).
/// Throws `File_error` if the file cannot be written (no partial file is left).
inline void write_embedding_ply(const std::string& path, const Layout_embedding& M) {
  const auto& m = M.mesh();
  std::size_t segments = 0;
  for(const auto& p : M.paths()) segments += p.size() > 1 ? p.size() - 1 : 0;
  std::ostringstream o;
  o << std::setprecision(17) << "ply\nformat ascii 1.0\n"
    << "comment Surface_map_topology layout embedding: refined target, paths as edges\n"
    << "element vertex " << m.number_of_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n"
    << "element face " << m.number_of_faces() << "\nproperty list uchar int vertex_indices\n"
    << "element edge " << segments << "\nproperty int vertex1\nproperty int vertex2\nproperty int layout_edge\n"
    << "end_header\n";
  for(const auto& p : m.point) o << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(int f = 0; f < m.number_of_faces(); ++f) {
    std::vector<int> face;
    int h = m.face_he[f];
    do { face.push_back(m.from(h)); h = m.next[h]; } while(h != m.face_he[f]);
    o << face.size();
    for(int v : face) o << ' ' << v;
    o << '\n';
  }
  for(std::size_t e = 0; e < M.paths().size(); ++e) {
    const auto& p = M.paths()[e];
    for(std::size_t k = 1; k < p.size(); ++k) o << p[k - 1] << ' ' << p[k] << ' ' << e << '\n';
  }
  internal_io::write_text(path, o.str());
}

} // namespace IO
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_IO_LAYOUT_EMBEDDING_IO_H
