// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of IO/svg_snapshot.h: well-formed and deterministic SVG, the same picture from
// Surface_mesh, Polyhedron_3 and OpenMesh, visibility of polylines and markers against the
// depth buffer, input validation, atomic file writing, and (when rsvg-convert is installed)
// that a real SVG renderer accepts the output.
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#ifdef SMT_HAS_OPENMESH
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#endif

#include "smt_test.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
namespace SIO = CGAL::Surface_map_topology::IO;
namespace fs = std::filesystem;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface_mesh = CGAL::Surface_mesh<K::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3>;
using Point = SIO::Svg_snapshot::Point;

#ifdef SMT_HAS_OPENMESH
struct Om_traits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Om_mesh = OpenMesh::PolyMesh_ArrayKernelT<Om_traits>;
#endif

namespace {

// --- helpers --------------------------------------------------------------------------------

void icosahedron(std::vector<Point>& pts, std::vector<std::array<int, 3>>& tris) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  pts = {{{-1, t, 0}}, {{1, t, 0}}, {{-1, -t, 0}}, {{1, -t, 0}}, {{0, -1, t}}, {{0, 1, t}},
         {{0, -1, -t}}, {{0, 1, -t}}, {{t, 0, -1}}, {{t, 0, 1}}, {{-t, 0, -1}}, {{-t, 0, 1}}};
  tris = {{{0, 11, 5}}, {{0, 5, 1}},  {{0, 1, 7}},   {{0, 7, 10}}, {{0, 10, 11}},
          {{1, 5, 9}},  {{5, 11, 4}}, {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}},
          {{3, 9, 4}},  {{3, 4, 2}},  {{3, 2, 6}},   {{3, 6, 8}},  {{3, 8, 9}},
          {{4, 9, 5}},  {{2, 4, 11}}, {{6, 2, 10}},  {{8, 6, 7}},  {{9, 8, 1}}};
}

/// True if every tag is closed in order and every '&' starts a known entity.
bool well_formed(const std::string& s, std::string& why) {
  std::vector<std::string> stack;
  for(std::size_t i = 0; i < s.size(); ++i) {
    if(s[i] == '&') {
      static const char* entities[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
      bool ok = false;
      for(const char* e : entities) ok = ok || s.compare(i, std::char_traits<char>::length(e), e) == 0;
      if(!ok) return why = "bad entity at " + std::to_string(i), false;
    }
    if(s[i] == '>') return why = "stray '>' at " + std::to_string(i), false;
    if(s[i] != '<') continue;
    const std::size_t end = s.find('>', i);
    if(end == std::string::npos) return why = "unterminated tag", false;
    const std::string tag = s.substr(i + 1, end - i - 1);
    if(tag.find('<') != std::string::npos) return why = "'<' inside a tag", false;
    if(tag.empty()) return why = "empty tag", false;
    if(tag[0] == '/') {
      if(stack.empty() || stack.back() != tag.substr(1)) return why = "unbalanced </" + tag.substr(1) + ">", false;
      stack.pop_back();
    } else if(tag.back() != '/') {
      stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
    i = end;
  }
  if(!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
  return true;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for(std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::vector<Point> points_of(const Surface_mesh& m) {
  std::vector<Point> pts;
  for(auto v : m.vertices()) pts.push_back({{m.point(v).x(), m.point(v).y(), m.point(v).z()}});
  return pts;
}

std::vector<std::array<int, 3>> triangles_of(const Surface_mesh& m) {
  std::vector<std::array<int, 3>> tris;
  for(auto f : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[k++] = static_cast<int>(v.idx());
    tris.push_back(t);
  }
  return tris;
}

/// The closed curve where the plane {p : p.n = c} cuts a closed triangle mesh, chained through
/// the crossed edges. Its points lie exactly on the surface, like an embedded path.
std::vector<Point> plane_section(const Surface_mesh& m, const Point& n, double c) {
  auto side = [&](Surface_mesh::Vertex_index v) {
    const auto& p = m.point(v);
    return p.x() * n[0] + p.y() * n[1] + p.z() * n[2] - c;
  };
  auto crossing = [&](Surface_mesh::Halfedge_index h) {
    const double a = side(m.source(h)), b = side(m.target(h));
    const auto &p = m.point(m.source(h)), &q = m.point(m.target(h));
    const double t = a / (a - b);
    return Point{{p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()), p.z() + t * (q.z() - p.z())}};
  };
  auto crossed = [&](Surface_mesh::Halfedge_index h) {
    return (side(m.source(h)) < 0) != (side(m.target(h)) < 0);
  };
  Surface_mesh::Halfedge_index start;
  for(auto h : m.halfedges())
    if(crossed(h) && side(m.source(h)) < 0) {
      start = h;
      break;
    }
  std::vector<Point> loop;
  if(start == Surface_mesh::null_halfedge()) return loop;
  Surface_mesh::Halfedge_index h = start;
  do {
    loop.push_back(crossing(h));
    // Leave the face of h through its other crossed edge, then step into the next face.
    Surface_mesh::Halfedge_index g = m.next(h);
    while(!crossed(g)) g = m.next(g);
    h = m.opposite(g);
  } while(h != start && loop.size() <= m.number_of_halfedges());
  return loop;
}

Point unit(Point v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {{v[0] / l, v[1] / l, v[2] / l}};
}

/// Largest distance of a vertex from the origin (the sample spheres are centered there).
double radius(const Surface_mesh& m) {
  double r = 0;
  for(auto v : m.vertices()) r = std::max(r, std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(v), K::Point_3(CGAL::ORIGIN)))));
  return r;
}

double run_length(const SIO::Svg_polyline_run& r) {
  double len = 0;
  for(std::size_t i = 1; i < r.points.size(); ++i)
    len += std::hypot(r.points[i][0] - r.points[i - 1][0], r.points[i][1] - r.points[i - 1][1]);
  return len;
}

fs::path scratch_dir() {
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  fs::path d = fs::temp_directory_path() / ("smt_test_svg_snapshot_" + std::to_string(stamp));
  fs::create_directories(d);
  return d;
}

// --- tests ----------------------------------------------------------------------------------

void test_icosahedron_document() {
  std::vector<Point> pts;
  std::vector<std::array<int, 3>> tris;
  icosahedron(pts, tris);
  SIO::Svg_style style;
  style.title = "Icosahedron <20 faces> & 'friends'";
  SIO::Svg_snapshot snap(style);
  snap.set_mesh(pts, tris);
  snap.add_polyline({pts[0], pts[5], pts[4]}, SIO::palette_color(0), 2.0);
  snap.add_marker(pts[5], SIO::palette_color(1), 5.0, "v5 <top>");
  const std::string svg = snap.to_string();

  SMT_CHECK(svg.rfind("<svg", 0) == 0);
  SMT_CHECK(svg.size() > 7 && svg.compare(svg.size() - 7, 7, "</svg>\n") == 0);
  std::string why;
  SMT_CHECK(well_formed(svg, why));
  if(!why.empty()) std::cerr << "  not well formed: " << why << std::endl;
  SMT_CHECK(svg.find("Icosahedron &lt;20 faces&gt; &amp; &apos;friends&apos;") != std::string::npos);
  SMT_CHECK(svg.find("v5 &lt;top&gt;") != std::string::npos);
  SMT_CHECK(svg.find("<top>") == std::string::npos);
  // Closed convex mesh: about half the faces face the camera, each one subpath.
  const std::size_t subpaths = count(svg, "z");
  SMT_CHECK(subpaths >= 6 && subpaths <= 14);
  // 20 large faces on 800 px: edges are drawn automatically.
  SMT_CHECK(svg.find("stroke=\"#4a4d57\"") != std::string::npos);

  // Deterministic: a second object with the same input gives the same bytes.
  SIO::Svg_snapshot again(style);
  again.set_mesh(pts, tris);
  again.add_polyline({pts[0], pts[5], pts[4]}, SIO::palette_color(0), 2.0);
  again.add_marker(pts[5], SIO::palette_color(1), 5.0, "v5 <top>");
  SMT_CHECK(again.to_string() == svg);
  std::ostringstream os;
  snap.write(os);
  SMT_CHECK(os.str() == svg);

  // Rotating every triangle (same orientation) does not change the text.
  std::vector<std::array<int, 3>> rotated = tris;
  for(auto& t : rotated) t = {{t[1], t[2], t[0]}};
  SIO::Svg_snapshot rot(style);
  rot.set_mesh(pts, rotated);
  rot.add_polyline({pts[0], pts[5], pts[4]}, SIO::palette_color(0), 2.0);
  rot.add_marker(pts[5], SIO::palette_color(1), 5.0, "v5 <top>");
  SMT_CHECK(rot.to_string() == svg);

  // Per-face colors are shaded and used.
  std::vector<std::string> colors(tris.size(), "#ff0000");
  snap.set_face_colors(colors);
  const std::string red = snap.to_string();
  SMT_CHECK(red != svg);
  SMT_CHECK(red.find(style.face_color) == std::string::npos);
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.set_face_colors(std::vector<std::string>(3, "#fff")), "3 colors given for 20 faces");
  colors[7] = "red";
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.set_face_colors(colors), "face 7");

  // Without back-face culling more faces are drawn.
  SIO::Svg_style all = style;
  all.cull_back_faces = false;
  SIO::Svg_snapshot both(all);
  both.set_mesh(pts, tris);
  SMT_CHECK(count(both.to_string(), "z") > subpaths);
}

void test_validation() {
  std::vector<Point> pts;
  std::vector<std::array<int, 3>> tris;
  icosahedron(pts, tris);
  SIO::Svg_snapshot snap;

  auto bad = tris;
  bad[13][1] = 12;
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.set_mesh(pts, bad), "triangle 13 has vertex index 12 out of range [0, 12)");
  bad[13][1] = -1;
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.set_mesh(pts, bad), "triangle 13 has vertex index -1");
  auto nan_pts = pts;
  nan_pts[4][2] = std::numeric_limits<double>::quiet_NaN();
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.set_mesh(nan_pts, tris), "vertex 4 has a non-finite coordinate");
  nan_pts[4][2] = std::numeric_limits<double>::infinity();
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.set_mesh(nan_pts, tris), "vertex 4");
  SMT_CHECK(snap.number_of_faces() == 0); // failed calls leave the object unchanged

  snap.set_mesh(pts, tris);
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.add_polyline({pts[0], nan_pts[4]}), "polyline 0: point 1 has a non-finite");
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.add_polyline({pts[0]}), "polyline 0 has 1 points");
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.add_polyline({pts[0], pts[1]}, "#000", 0.0), "width");
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.add_marker(nan_pts[4]), "marker 0 has a non-finite");
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.add_marker(pts[0], "#000", -1.0), "radius");

  SIO::Svg_style style;
  style.width = 0;
  snap.set_style(style);
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.to_string(), "width and height");
  style = SIO::Svg_style();
  style.view_direction = {{0, 0, 0}};
  snap.set_style(style);
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.to_string(), "view_direction");
  style = SIO::Svg_style();
  style.face_color = "grey";
  snap.set_style(style);
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.to_string(), "face_color");

  // An up vector parallel to the view falls back to another axis instead of failing.
  style = SIO::Svg_style();
  style.view_direction = {{0, 2, 0}};
  snap.set_style(style);
  std::string why;
  SMT_CHECK(well_formed(snap.to_string(), why));

  // An empty snapshot is still a valid document.
  SIO::Svg_snapshot empty;
  SMT_CHECK(well_formed(empty.to_string(), why));
}

void test_palette() {
  std::map<std::string, int> seen;
  for(std::size_t i = 0; i < 40; ++i) {
    const std::string c = SIO::palette_color(i);
    SIO::internal::svg::Rgb rgb;
    SMT_CHECK(c.size() == 7 && SIO::internal::svg::parse_color(c, rgb));
    ++seen[c];
  }
  SMT_CHECK_EQ(seen.size(), std::size_t(40));
  SMT_CHECK_EQ(SIO::palette_color(3), SIO::palette_color(3));
}

void test_number_format() {
  using SIO::internal::svg::fmt;
  SMT_CHECK_EQ(fmt(12.34, 1), std::string("12.3"));
  SMT_CHECK_EQ(fmt(-0.04, 1), std::string("0"));
  SMT_CHECK_EQ(fmt(-2.5, 2), std::string("-2.5"));
  SMT_CHECK_EQ(fmt(3.0, 2), std::string("3"));
  SMT_CHECK_EQ(fmt(0.05, 2), std::string("0.05"));
}

void test_write_file() {
  std::vector<Point> pts;
  std::vector<std::array<int, 3>> tris;
  icosahedron(pts, tris);
  SIO::Svg_snapshot snap;
  snap.set_mesh(pts, tris);
  const fs::path dir = scratch_dir();

  const fs::path missing = dir / "no_such_folder" / "out.svg";
  SMT_CHECK_THROWS(SMT::File_error, snap.write_file(missing.string()), "no_such_folder");
  SMT_CHECK(!fs::exists(missing));
  SMT_CHECK(!fs::exists(missing.parent_path()));

  // Success: the file has the document, and no temporary file is left next to it.
  const fs::path good = dir / "ico.svg";
  { std::ofstream old(good); old << "old content"; }
  snap.write_file(good.string());
  std::ifstream in(good, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SMT_CHECK(content == snap.to_string());
  std::size_t entries = 0;
  for(const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  SMT_CHECK_EQ(entries, std::size_t(1));

  // A style error is reported before anything is created.
  SIO::Svg_style style;
  style.height = -5;
  snap.set_style(style);
  const fs::path never = dir / "never.svg";
  SMT_CHECK_THROWS(SMT::Invalid_input, snap.write_file(never.string()), "width and height");
  SMT_CHECK(!fs::exists(never));
  fs::remove_all(dir);
}

/// The sphere with a loop on its front, one on its back and one around it (half hidden).
void add_test_loops(SIO::Svg_snapshot& snap, const Surface_mesh& m, const SIO::Svg_style& style,
                    std::vector<Point>& front, std::vector<Point>& back, std::vector<Point>& around) {
  const Point d = unit(style.view_direction);
  const double r = radius(m);
  front = plane_section(m, d, -0.6 * r);
  back = plane_section(m, d, 0.6 * r);
  // A great circle whose plane is tilted against the view: its front half is visible.
  const Point tilted = unit({{style.up[0] + 0.4 * d[0], style.up[1] + 0.4 * d[1], style.up[2] + 0.4 * d[2]}});
  around = plane_section(m, tilted, 0.1 * r);
  snap.add_polyline(front, SIO::palette_color(0), 2.5, true);
  snap.add_polyline(back, SIO::palette_color(1), 2.5, true);
  snap.add_polyline(around, SIO::palette_color(2), 2.5, true);
  snap.add_marker({{-r * d[0], -r * d[1], -r * d[2]}}, SIO::palette_color(3), 5, "front pole");
  snap.add_marker({{r * d[0], r * d[1], r * d[2]}}, SIO::palette_color(4), 5, "back pole");
}

void test_sphere(const std::string& path) {
  Surface_mesh sm;
  SMT_CHECK(CGAL::IO::read_polygon_mesh(path, sm));
  SMT_CHECK(sm.number_of_faces() > 0);
  SIO::Svg_style style;
  style.title = "sphere.off";

  SIO::Svg_snapshot from_sm(style);
  from_sm.set_face_graph(sm);
  std::vector<Point> front, back, around;
  add_test_loops(from_sm, sm, style, front, back, around);
  const std::string svg = from_sm.to_string();
  std::string why;
  SMT_CHECK(well_formed(svg, why));
  SMT_CHECK(front.size() > 8 && back.size() > 8 && around.size() > 8);

  // The same picture from every data structure, and from plain arrays.
  Polyhedron poly;
  SMT_CHECK(CGAL::IO::read_polygon_mesh(path, poly));
  SIO::Svg_snapshot from_poly(style);
  from_poly.set_face_graph(poly);
  add_test_loops(from_poly, sm, style, front, back, around);
  SMT_CHECK(from_poly.to_string() == svg);

  SIO::Svg_snapshot from_arrays(style);
  from_arrays.set_mesh(points_of(sm), triangles_of(sm));
  add_test_loops(from_arrays, sm, style, front, back, around);
  SMT_CHECK(from_arrays.to_string() == svg);

#ifdef SMT_HAS_OPENMESH
  Om_mesh om;
  SMT_CHECK(CGAL::IO::read_polygon_mesh(path, om));
  SIO::Svg_snapshot from_om(style);
  from_om.set_face_graph(om);
  add_test_loops(from_om, sm, style, front, back, around);
  SMT_CHECK(from_om.to_string() == svg);
#else
  smt_test::skip("OpenMesh not available: Surface_mesh/OpenMesh comparison");
#endif

  // Visibility, tested directly: the front loop is one visible run, the back loop one hidden
  // run, the loop around the sphere has a long visible and a long hidden part.
  const auto front_runs = from_sm.classify_polyline(front, true);
  SMT_CHECK_EQ(front_runs.size(), std::size_t(1));
  SMT_CHECK(!front_runs.empty() && front_runs[0].visible);
  const auto back_runs = from_sm.classify_polyline(back, true);
  SMT_CHECK_EQ(back_runs.size(), std::size_t(1));
  SMT_CHECK(!back_runs.empty() && !back_runs[0].visible);
  const auto around_runs = from_sm.classify_polyline(around, true);
  double vis = 0, hid = 0;
  for(const auto& r : around_runs) (r.visible ? vis : hid) += run_length(r);
  SMT_CHECK(vis > 300 && hid > 300);
  SMT_CHECK_EQ(around_runs.size(), std::size_t(2)); // the run through the start is not split
  for(std::size_t i = 0; i < around_runs.size(); ++i) // consecutive runs share their boundary point
    SMT_CHECK(around_runs[i].points.front() == around_runs[(i + around_runs.size() - 1) % around_runs.size()].points.back());
  // Every point of the front loop is visible; every point of the back loop hidden.
  bool all_front = true, none_back = true;
  for(const Point& p : front) all_front = all_front && from_sm.is_visible(p);
  for(const Point& p : back) none_back = none_back && !from_sm.is_visible(p);
  SMT_CHECK(all_front);
  SMT_CHECK(none_back);
  const Point d = unit(style.view_direction);
  const double r = radius(sm);
  SMT_CHECK(from_sm.is_visible({{-r * d[0], -r * d[1], -r * d[2]}}));
  SMT_CHECK(!from_sm.is_visible({{r * d[0], r * d[1], r * d[2]}}));
  // Hidden parts are dashed in the document: the back loop, half of the loop around and the
  // back marker.
  SMT_CHECK_EQ(count(svg, "stroke-dasharray"), std::size_t(3));

  // Lines on the surface need (almost) no depth tolerance: the depth test compares against the
  // farthest of the neighboring pixel centers. The boundary of every face turned towards the
  // camera is visible, the centroid of every face turned away is hidden.
  {
    SIO::Svg_style tight = style;
    tight.depth_tolerance = 1e-4;
    SIO::Svg_snapshot snap(tight);
    const auto pts = points_of(sm);
    const auto tris = triangles_of(sm);
    snap.set_mesh(pts, tris);
    std::size_t front_faces = 0, back_faces = 0, front_ok = 0, back_ok = 0;
    for(const auto& t : tris) {
      const Point &a = pts[t[0]], &b = pts[t[1]], &c = pts[t[2]];
      const Point u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, w{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
      const Point n = unit({{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}});
      const double facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
      if(facing < -0.2) {
        ++front_faces;
        const auto runs = snap.classify_polyline({a, b, c}, true);
        front_ok += runs.size() == 1 && runs[0].visible;
      } else if(facing > 0.2) {
        ++back_faces;
        back_ok += !snap.is_visible({{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}});
      }
    }
    SMT_CHECK(front_faces > 100 && back_faces > 100);
    SMT_CHECK_EQ(front_ok, front_faces);
    SMT_CHECK_EQ(back_ok, back_faces);
  }

  // With hidden parts omitted nothing is dashed and the back marker's label is gone.
  SIO::Svg_style omit = style;
  omit.hidden = SIO::Svg_hidden_mode::omitted;
  from_sm.set_style(omit);
  const std::string omitted = from_sm.to_string();
  SMT_CHECK(omitted.find("stroke-dasharray") == std::string::npos);
  SMT_CHECK(omitted.find("back pole") == std::string::npos);
  SMT_CHECK(omitted.find("front pole") != std::string::npos);
  from_sm.set_style(style);

  // A rendered file is accepted by a real SVG renderer.
  if(std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    const fs::path dir = scratch_dir();
    const fs::path svg_path = dir / "sphere.svg", png_path = dir / "sphere.png";
    from_sm.write_file(svg_path.string());
    const std::string cmd = "rsvg-convert -o \"" + png_path.string() + "\" \"" + svg_path.string() + "\"";
    SMT_CHECK_EQ(std::system(cmd.c_str()), 0);
    std::ifstream png(png_path, std::ios::binary);
    char magic[4] = {};
    png.read(magic, 4);
    SMT_CHECK(png && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G');
    fs::remove_all(dir);
  } else {
    smt_test::skip("rsvg-convert not installed: PNG conversion");
  }
}

void test_quad_faces() {
  // A cube of quads: fan-triangulated for display, colors given per quad.
  Surface_mesh m;
  std::vector<Surface_mesh::Vertex_index> v;
  for(int i = 0; i < 8; ++i) v.push_back(m.add_vertex(K::Point_3(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads) SMT_CHECK(m.add_face(v[q[0]], v[q[1]], v[q[2]], v[q[3]]) != Surface_mesh::null_face());
  SIO::Svg_snapshot snap;
  snap.set_face_graph(m);
  SMT_CHECK_EQ(snap.number_of_faces(), std::size_t(6));
  std::vector<std::string> colors;
  for(std::size_t i = 0; i < 6; ++i) colors.push_back(SIO::palette_color(i));
  snap.set_face_colors(colors);
  const std::string svg = snap.to_string();
  std::string why;
  SMT_CHECK(well_formed(svg, why));
  // The default view sees three sides of the cube: six triangles.
  SMT_CHECK_EQ(count(svg, "z"), std::size_t(6));
}

void test_larger_mesh(const std::string& path) {
  Surface_mesh sm;
  SMT_CHECK(CGAL::IO::read_polygon_mesh(path, sm));
  SIO::Svg_snapshot snap;
  snap.set_face_graph(sm);
  const std::string svg = snap.to_string();
  std::string why;
  SMT_CHECK(well_formed(svg, why));
  // Compact output: well under 100 bytes per input face.
  SMT_CHECK_LE(svg.size(), 100 * sm.number_of_faces());
}

} // namespace

int main() {
  test_number_format();
  test_palette();
  test_icosahedron_document();
  test_validation();
  test_write_file();
  test_quad_faces();
  const std::string sphere = smt_test::cgal_mesh("sphere.off");
  if(sphere.empty()) smt_test::skip("CGAL sample meshes missing: sphere.off tests");
  else test_sphere(sphere);
  const std::string tric = smt_test::cgal_mesh("triceratops.off");
  if(tric.empty()) smt_test::skip("CGAL sample meshes missing: triceratops.off size test");
  else test_larger_mesh(tric);
  return smt_test::summary();
}
