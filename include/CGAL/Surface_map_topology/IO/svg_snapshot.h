// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// SVG snapshots for the documentation and the command-line tools: an orthographic view of a
// shaded triangle mesh, with colored polylines lying on the surface (embedded layout paths,
// homology loops, cut graphs) and landmark markers. The output needs no renderer beyond an
// SVG viewer, is deterministic (same input, same bytes) so figures can be diffed, and stays
// at a few MB for meshes of 50k faces.
//
// How it works: faces are drawn back to front (painter's algorithm) after back-face culling,
// with Lambert + ambient shading. Polylines cannot be depth-sorted with the faces in SVG, so
// their visibility is decided beforehand against a software depth buffer of the triangles;
// visible runs are drawn solid on top of the mesh, hidden runs dashed and faded (or omitted).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_IO_SVG_SNAPSHOT_H
#define CGAL_SURFACE_MAP_TOPOLOGY_IO_SVG_SNAPSHOT_H

#include <CGAL/Surface_map_topology/exceptions.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace IO {

/// \ingroup PkgSurfaceMapTopologyRef
/// When mesh edges are drawn on top of the faces.
enum class Svg_edge_mode {
  automatic, ///< only when faces are large on screen (mean area of the drawn faces >= 24 px^2)
  always,
  never
};

/// \ingroup PkgSurfaceMapTopologyRef
/// How the parts of polylines and markers hidden behind the surface are drawn.
enum class Svg_hidden_mode {
  dashed, ///< dashed and faded (opacity `Svg_style::hidden_opacity`)
  omitted ///< not drawn at all
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Camera and appearance of an `Svg_snapshot`. Colors are SVG color strings; face colors must
/// be `#rrggbb` or `#rgb` because they are shaded.
struct Svg_style {
  /// Direction the camera looks along (need not be unit). The default looks mostly along -z,
  /// slightly from the right and from above, so the classical CGAL sample meshes (y up, facing
  /// +z) are seen from the front with some relief.
  std::array<double, 3> view_direction{{-0.35, -0.3, -1.0}};
  /// Up direction of the image; only its part orthogonal to the view direction matters. When
  /// it is parallel to the view direction, the coordinate axis least aligned with the view
  /// direction is used instead.
  std::array<double, 3> up{{0.0, 1.0, 0.0}};
  int width = 800;       ///< image width in pixels
  int height = 800;      ///< image height in pixels
  double margin = 20.0;  ///< free border around the fitted geometry, in pixels
  std::string background = "#ffffff"; ///< "none" or "" for a transparent background
  std::string face_color = "#c9ccd6"; ///< base color of faces without a color of their own
  /// Direction towards the light in camera coordinates (x right, y up, z towards the viewer),
  /// so shading does not change when the view direction changes.
  std::array<double, 3> light_direction{{-0.35, 0.5, 1.0}};
  double ambient = 0.3;  ///< ambient share of the shading, in [0, 1]
  bool cull_back_faces = true; ///< skip faces whose normal points away from the camera
  /// Which mesh edges to draw.
  Svg_edge_mode edges = Svg_edge_mode::automatic;
  /// SVG color of the mesh edges.
  std::string edge_color = "#4a4d57";
  double edge_width = 0.35;   ///< in pixels
  /// How lines hidden by the mesh are drawn.
  Svg_hidden_mode hidden = Svg_hidden_mode::dashed;
  /// Opacity of hidden lines, in [0, 1].
  double hidden_opacity = 0.45;
  /// Depth tolerance of the visibility test as a fraction of the bounding-box diagonal: lines
  /// lie on the surface, so without it they would flicker against their own faces.
  double depth_tolerance = 0.005;
  /// Resolution of the depth buffer relative to the image (2 = twice as many pixels per side).
  double depth_buffer_scale = 2.0;
  /// Runs of a polyline shorter than this (pixels) take the visibility of their neighbors,
  /// which removes dash noise where a line grazes a silhouette.
  double min_run_length = 1.5;
  std::string title; ///< drawn at the top when not empty (XML-escaped)
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A maximal piece of a polyline that is entirely visible or entirely hidden, in image
/// coordinates (pixels, y down).
struct Svg_polyline_run {
  /// Whether the run is visible.
  bool visible = true;
  /// The points of the run, in image coordinates.
  std::vector<std::array<double, 2>> points;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Returns the `i`-th color of a palette of distinct, print-friendly colors (`#rrggbb`). The
/// first ten are hand-picked; later ones walk the hue circle by the golden angle, so any
/// number of polylines get colors that differ from their neighbors in the sequence.
/// \param i any index
/// \return the color
/// Complexity: constant.
inline std::string palette_color(std::size_t i);

namespace internal {
namespace svg {

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

struct Rgb {
  int r = 0, g = 0, b = 0;
};

inline int hex_digit(char c) {
  if(c >= '0' && c <= '9') return c - '0';
  if(c >= 'a' && c <= 'f') return c - 'a' + 10;
  if(c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Parses "#rrggbb" or "#rgb"; false for anything else (named colors cannot be shaded).
inline bool parse_color(const std::string& s, Rgb& out) {
  if(s.empty() || s[0] != '#' || (s.size() != 7 && s.size() != 4)) return false;
  int d[6];
  const std::size_t n = s.size() - 1;
  for(std::size_t k = 0; k < n; ++k)
    if((d[k] = hex_digit(s[k + 1])) < 0) return false;
  if(n == 3) out = Rgb{d[0] * 17, d[1] * 17, d[2] * 17};
  else out = Rgb{d[0] * 16 + d[1], d[2] * 16 + d[3], d[4] * 16 + d[5]};
  return true;
}

inline std::string to_hex(const Rgb& c) {
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for(int v : {c.r, c.g, c.b}) {
    v = std::min(255, std::max(0, v));
    s += digits[v >> 4];
    s += digits[v & 15];
  }
  return s;
}

inline std::string escape_xml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for(char c : s) {
    switch(c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    case '\'': out += "&apos;"; break;
    default:
      // Control characters other than tab/newline are not allowed in XML 1.0 at all.
      if(static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += ' ';
      else out += c;
    }
  }
  return out;
}

/// Appends v / 10^decimals without trailing zeros. Integer formatting, so the output does not
/// depend on the C locale (no decimal commas) and is identical on every platform.
inline void append_scaled(std::string& out, long long v, int decimals) {
  if(v < 0) {
    out += '-';
    v = -v;
  }
  long long p = 1;
  for(int k = 0; k < decimals; ++k) p *= 10;
  out += std::to_string(v / p);
  long long frac = v % p;
  if(frac == 0) return;
  std::string f = std::to_string(frac);
  f.insert(0, static_cast<std::size_t>(decimals) - f.size(), '0');
  while(!f.empty() && f.back() == '0') f.pop_back();
  out += '.';
  out += f;
}

inline long long round_to(double v, int decimals) {
  double p = 1;
  for(int k = 0; k < decimals; ++k) p *= 10;
  return static_cast<long long>(std::llround(v * p));
}

inline std::string fmt(double v, int decimals = 2) {
  std::string s;
  append_scaled(s, round_to(v, decimals), decimals);
  return s == "-0" ? std::string("0") : s;
}

/// Appends a path number in tenths; a separator is needed unless the minus sign provides one.
inline void append_path_number(std::string& out, long long tenths, bool separate) {
  if(separate && tenths >= 0) out += ' ';
  append_scaled(out, tenths, 1);
}

/// Orthographic camera fitted to a set of points, mapping world points to image pixels
/// (x right, y down) and a depth in pixels (0 at the nearest point, growing away).
struct Camera {
  Vec3 right{{1, 0, 0}}, up{{0, 1, 0}}, dir{{0, 0, -1}};
  double scale = 1, xmid = 0, ymid = 0, dmin = 0, cx = 0, cy = 0;

  Vec3 project(const Vec3& p) const {
    return {{cx + scale * (dot(p, right) - xmid), cy - scale * (dot(p, up) - ymid),
             scale * (dot(p, dir) - dmin)}};
  }
  /// Camera-space vector (x right, y up, z towards the viewer) of a world vector.
  Vec3 to_camera(const Vec3& v) const { return {{dot(v, right), dot(v, up), -dot(v, dir)}}; }
};

/// Software z-buffer of the triangles in image pixels scaled by `k`, storing the nearest
/// depth per pixel (infinity where no triangle covers the pixel center).
class Depth_buffer {
public:
  void reset(int image_width, int image_height, double k) {
    k_ = k;
    w_ = std::max(1, static_cast<int>(std::ceil(image_width * k)));
    h_ = std::max(1, static_cast<int>(std::ceil(image_height * k)));
    depth_.assign(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_),
                  std::numeric_limits<float>::infinity());
  }

  double scale() const { return k_; }

  /// Rasterizes a projected triangle (image pixels + depth). Pixel centers on an edge count
  /// as inside both neighbors, so the buffer has no cracks between adjacent triangles.
  void rasterize(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double ax = a[0] * k_, ay = a[1] * k_, bx = b[0] * k_, by = b[1] * k_;
    const double qx = c[0] * k_, qy = c[1] * k_;
    const double area = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
    if(area == 0) return; // seen edge-on: covers no pixel center reliably, neighbors do
    const int i0 = std::max(0, static_cast<int>(std::floor(std::min({ax, bx, qx}) - 0.5)));
    const int i1 = std::min(w_ - 1, static_cast<int>(std::ceil(std::max({ax, bx, qx}) - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::floor(std::min({ay, by, qy}) - 0.5)));
    const int j1 = std::min(h_ - 1, static_cast<int>(std::ceil(std::max({ay, by, qy}) - 0.5)));
    const double inv = 1.0 / area;
    for(int j = j0; j <= j1; ++j) {
      const double py = j + 0.5;
      for(int i = i0; i <= i1; ++i) {
        const double px = i + 0.5;
        // Barycentric weights, made non-negative inside whatever the winding.
        const double wa = ((bx - px) * (qy - py) - (by - py) * (qx - px)) * inv;
        const double wb = ((qx - px) * (ay - py) - (qy - py) * (ax - px)) * inv;
        const double wc = 1.0 - wa - wb;
        const double eps = -1e-9;
        if(wa < eps || wb < eps || wc < eps) continue;
        float& d = depth_[static_cast<std::size_t>(j) * w_ + i];
        d = std::min(d, static_cast<float>(wa * a[2] + wb * b[2] + wc * c[2]));
      }
    }
  }

  /// Farthest stored depth among the 3x3 pixel centers around an image point. For a locally
  /// planar surface the point lies in the hull of these centers, so its own depth is at most
  /// this value: points on the surface pass the test without relying on the tolerance.
  double farthest_near(double x, double y) const {
    const int ci = static_cast<int>(std::floor(x * k_)), cj = static_cast<int>(std::floor(y * k_));
    double far = -std::numeric_limits<double>::infinity();
    for(int j = cj - 1; j <= cj + 1; ++j)
      for(int i = ci - 1; i <= ci + 1; ++i) {
        if(i < 0 || j < 0 || i >= w_ || j >= h_) return std::numeric_limits<double>::infinity();
        far = std::max(far, static_cast<double>(depth_[static_cast<std::size_t>(j) * w_ + i]));
      }
    return far;
  }

private:
  double k_ = 1;
  int w_ = 0, h_ = 0;
  std::vector<float> depth_;
};

/// Reads a face graph into points and fan-triangulated faces. Polygons are rotated to start at
/// their lexicographically smallest point before the fan, so the triangulation depends on the
/// geometry only, not on where each data structure starts the face's halfedge cycle.
template <class FaceGraph, class NamedParameters>
void read_face_graph(const FaceGraph& g, const NamedParameters& np, std::vector<Vec3>& points,
                     std::vector<std::array<int, 3>>& triangles, std::vector<std::size_t>& face_of) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, g));
  // Unqualified get/put: the overloads for each graph type are found by argument-dependent
  // lookup at instantiation; a qualified CGAL::get would bind to the generic fallbacks
  // visible here.
  auto vid = get(CGAL::dynamic_vertex_property_t<int>(), g);

  int i = 0;
  for(vertex_descriptor v : vertices(g)) {
    put(vid, v, i++);
    const auto& p = get(vpm, v);
    points.push_back({{CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])}});
  }
  std::size_t f_index = 0;
  std::vector<int> poly;
  for(auto f : faces(g)) {
    poly.clear();
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, g), g)) poly.push_back(get(vid, v));
    if(poly.size() < 3)
      throw Invalid_input("Svg_snapshot::set_face_graph: face " + std::to_string(f_index) + " has " +
                          std::to_string(poly.size()) + " vertices, expected at least 3");
    auto first = std::min_element(poly.begin(), poly.end(), [&](int a, int b) {
      return std::make_pair(points[a], a) < std::make_pair(points[b], b);
    });
    std::rotate(poly.begin(), first, poly.end());
    for(std::size_t k = 1; k + 1 < poly.size(); ++k) {
      triangles.push_back({{poly[0], poly[k], poly[k + 1]}});
      face_of.push_back(f_index);
    }
    ++f_index;
  }
}

} // namespace svg
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Renders a triangle mesh with polylines and markers on it into an SVG image.
///
/// Usage: set the mesh (`set_mesh()` or `set_face_graph()`), add polylines and markers, then
/// `write()` or `write_file()`. The view is fitted to the mesh (to the polylines and markers
/// when there is no mesh), so adding polylines does not move the camera.
///
/// The const queries (`project()`, `is_visible()`, `classify_polyline()`, `write()`) build the
/// camera and the depth buffer on first use and cache them; an object must therefore not be
/// used from several threads at once.
class Svg_snapshot {
public:
  /// A point in 3D (also an image position and depth, see `project()`).
  using Point = std::array<double, 3>;

  /// A snapshot with the given style and nothing to draw yet.
  /// \param style the style (checked when writing)
  explicit Svg_snapshot(const Svg_style& style = Svg_style()) : style_(style) {}

  /// \return the style
  const Svg_style& style() const { return style_; }
  /// Replaces the style (the camera and depth buffer are recomputed on next use).
  /// \param style the new style
  void set_style(const Svg_style& style) {
    style_ = style;
    invalidate();
  }

  /// Sets the mesh. Throws `Invalid_input` naming the vertex with a non-finite coordinate or the
  /// triangle with an index out of range. Removes face colors set before.
  /// \param points the vertex positions
  /// \param triangles vertex index triples
  void set_mesh(const std::vector<Point>& points, const std::vector<std::array<int, 3>>& triangles) {
    std::vector<std::size_t> face_of(triangles.size());
    for(std::size_t t = 0; t < face_of.size(); ++t) face_of[t] = t;
    assign_mesh(points, triangles, std::move(face_of), triangles.size());
  }

  /// Sets the mesh from a `FaceListGraph`, using the named parameter `vertex_point_map`
  /// (default: the internal vertex point map; any point type with `p[0..2]` convertible by
  /// `CGAL::to_double`). Polygonal faces are fan-triangulated for display; face colors are then
  /// given per face of `g`, in the order of `faces(g)`.
  /// \tparam FaceGraph a model of `FaceListGraph`
  /// \tparam NamedParameters a sequence of named parameters
  /// \param g the mesh
  /// \param np optional named parameters described below
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the positions of the vertices of `g`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor of the mesh as key type and a point type whose `p[0]`, `p[1]`, `p[2]` convert with `CGAL::to_double()` as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
  void set_face_graph(const FaceGraph& g, const NamedParameters& np = CGAL::parameters::default_values()) {
    std::vector<Point> points;
    std::vector<std::array<int, 3>> triangles;
    std::vector<std::size_t> face_of;
    internal::svg::read_face_graph(g, np, points, triangles, face_of);
    const std::size_t n_faces = face_of.empty() ? 0 : face_of.back() + 1;
    assign_mesh(points, triangles, std::move(face_of), n_faces);
  }

  /// Number of input faces (triangles for `set_mesh()`, faces of the graph for
  /// `set_face_graph()`).
  /// \return the number of input faces
  std::size_t number_of_faces() const { return number_of_faces_; }

  /// Gives each input face its own base color (`#rrggbb` or `#rgb`), shaded like the default
  /// one. Throws `Invalid_input` if the size differs from `number_of_faces()` or a color
  /// cannot be parsed (naming the face).
  /// \param colors one color per input face
  void set_face_colors(const std::vector<std::string>& colors) {
    if(colors.size() != number_of_faces_)
      throw Invalid_input("Svg_snapshot::set_face_colors: " + std::to_string(colors.size()) +
                          " colors given for " + std::to_string(number_of_faces_) + " faces");
    std::vector<internal::svg::Rgb> parsed(colors.size());
    for(std::size_t f = 0; f < colors.size(); ++f)
      if(!internal::svg::parse_color(colors[f], parsed[f]))
        throw Invalid_input("Svg_snapshot::set_face_colors: color '" + colors[f] + "' of face " +
                            std::to_string(f) + " is not #rrggbb or #rgb");
    face_colors_ = std::move(parsed);
  }

  /// Adds a polyline of at least two points, drawn with an SVG `color` and a `width` in pixels;
  /// `closed` joins the last point to the first. Throws `Invalid_input` for non-finite points
  /// (naming the polyline and point index), fewer than two points or a non-positive width.
  /// \param points the points (3D)
  /// \param color an SVG color
  /// \param width the line width in pixels
  /// \param closed whether to join the last point to the first
  void add_polyline(const std::vector<Point>& points, const std::string& color = "#d62728",
                    double width = 2.0, bool closed = false) {
    const std::string what = "Svg_snapshot::add_polyline: polyline " + std::to_string(polylines_.size());
    if(points.size() < 2)
      throw Invalid_input(what + " has " + std::to_string(points.size()) + " points, expected at least 2");
    for(std::size_t i = 0; i < points.size(); ++i)
      if(!internal::svg::is_finite(points[i]))
        throw Invalid_input(what + ": point " + std::to_string(i) + " has a non-finite coordinate");
    if(!(width > 0) || !std::isfinite(width))
      throw Invalid_input(what + ": width must be positive and finite");
    polylines_.push_back(Polyline{points, color, width, closed});
  }

  /// Adds a marker (a disk of `radius` pixels) at a point, with an optional label. Throws
  /// `Invalid_input` for a non-finite point or a non-positive radius.
  /// \param p the point (3D)
  /// \param color an SVG color
  /// \param radius the radius in pixels
  /// \param label text drawn next to the marker (none if empty)
  void add_marker(const Point& p, const std::string& color = "#1f77b4", double radius = 4.0,
                  const std::string& label = std::string()) {
    const std::string what = "Svg_snapshot::add_marker: marker " + std::to_string(markers_.size());
    if(!internal::svg::is_finite(p)) throw Invalid_input(what + " has a non-finite coordinate");
    if(!(radius > 0) || !std::isfinite(radius))
      throw Invalid_input(what + ": radius must be positive and finite");
    markers_.push_back(Marker{p, color, radius, label});
  }

  /// Removes polylines and markers, keeping the mesh.
  void clear_overlays() {
    polylines_.clear();
    markers_.clear();
  }

  /// Image position (pixels, y down) and depth (pixels from the nearest mesh point) of `p`.
  /// \param p a point
  /// \return (x, y, depth) in pixels
  Point project(const Point& p) const { return frame().camera.project(p); }

  /// Whether `p` (typically on the surface) is not hidden by the mesh.
  /// \param p a point
  /// \return whether its projection is in front of the depth buffer (within the tolerance)
  bool is_visible(const Point& p) const { return visible_projected(project(p)); }

  /// Splits a polyline into visible and hidden runs in image coordinates. The polyline is
  /// sampled every half depth-buffer pixel; a run boundary is put halfway between two samples
  /// of different visibility, and consecutive runs share that point. For a closed polyline the
  /// run through the first point is not split there.
  /// \param points the polyline
  /// \param closed whether the polyline is closed
  /// \return the runs, in order along the polyline. Complexity: linear in the projected length in pixels.
  std::vector<Svg_polyline_run> classify_polyline(const std::vector<Point>& points, bool closed = false) const;

  /// Writes the SVG document. Throws `Invalid_input` for an invalid style and `File_error` if
  /// the stream fails.
  /// \param out the output stream
  void write(std::ostream& out) const {
    const std::string doc = render();
    out.write(doc.data(), static_cast<std::streamsize>(doc.size()));
    out.flush();
    if(!out) throw File_error("Svg_snapshot::write: the output stream failed");
  }

  /// The SVG document as a string.
  /// \return the SVG document
  std::string to_string() const { return render(); }

  /// Writes the SVG document to `path` atomically: to a temporary file in the same folder,
  /// renamed over `path` at the end. Throws `File_error` naming the path if it cannot be
  /// written; no partial file is left behind.
  /// \param path the output file
  void write_file(const std::string& path) const;

private:
  struct Polyline {
    std::vector<Point> points;
    std::string color;
    double width;
    bool closed;
  };
  struct Marker {
    Point p;
    std::string color;
    double radius;
    std::string label;
  };
  // Everything derived from the mesh and the style: camera, projected vertices, depth buffer.
  struct Frame {
    internal::svg::Camera camera;
    std::vector<Point> screen;  // projected vertices
    internal::svg::Depth_buffer depth;
    double tolerance = 0;       // depth tolerance in pixels
  };

  void invalidate() { frame_valid_ = false; }

  void assign_mesh(const std::vector<Point>& points, const std::vector<std::array<int, 3>>& triangles,
                   std::vector<std::size_t> face_of, std::size_t n_faces);
  void validate_style() const;
  internal::svg::Camera fit_camera() const;
  const Frame& frame() const;
  bool visible_projected(const Point& s) const {
    const Frame& fr = frame();
    return s[2] <= fr.depth.farthest_near(s[0], s[1]) + fr.tolerance;
  }

  std::string render() const;
  void render_faces(std::string& out) const;
  void render_runs(std::string& out, bool visible) const;
  void render_markers(std::string& out, bool visible) const;
  void render_title(std::string& out) const;

  Svg_style style_;
  std::vector<Point> points_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::size_t> face_of_;  // input face of each triangle
  std::size_t number_of_faces_ = 0;
  std::vector<internal::svg::Rgb> face_colors_;  // per input face, or empty
  std::vector<Polyline> polylines_;
  std::vector<Marker> markers_;
  mutable Frame frame_;
  mutable bool frame_valid_ = false;
};

// ------------------------------------------------------------------------------------------
// Implementation
// ------------------------------------------------------------------------------------------

inline std::string palette_color(std::size_t i) {
  // Tableau 10: distinct in print and for the common forms of color blindness.
  static const char* const base[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                     "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
  if(i < 10) return base[i];
  // Golden-angle hue walk at fixed saturation/value; integer arithmetic keeps it exact.
  const double h = std::fmod(static_cast<double>(i - 10) * 137.50776405, 360.0) / 60.0;
  const double s = 0.65, v = 0.85;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double rgb[3];
  switch(sector) {
  case 0: rgb[0] = v; rgb[1] = t; rgb[2] = p; break;
  case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
  case 2: rgb[0] = p; rgb[1] = v; rgb[2] = t; break;
  case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
  case 4: rgb[0] = t; rgb[1] = p; rgb[2] = v; break;
  default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
  }
  return internal::svg::to_hex(internal::svg::Rgb{static_cast<int>(std::lround(rgb[0] * 255)),
                                                  static_cast<int>(std::lround(rgb[1] * 255)),
                                                  static_cast<int>(std::lround(rgb[2] * 255))});
}

inline void Svg_snapshot::assign_mesh(const std::vector<Point>& points,
                                      const std::vector<std::array<int, 3>>& triangles,
                                      std::vector<std::size_t> face_of, std::size_t n_faces) {
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!internal::svg::is_finite(points[v]))
      throw Invalid_input("Svg_snapshot: vertex " + std::to_string(v) + " has a non-finite coordinate");
  const long long n = static_cast<long long>(points.size());
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
      if(triangles[t][k] < 0 || triangles[t][k] >= n)
        throw Invalid_input("Svg_snapshot: triangle " + std::to_string(t) + " has vertex index " +
                            std::to_string(triangles[t][k]) + " out of range [0, " +
                            std::to_string(n) + ")");
  points_ = points;
  triangles_ = triangles;
  face_of_ = std::move(face_of);
  number_of_faces_ = n_faces;
  face_colors_.clear();
  invalidate();
}

inline void Svg_snapshot::validate_style() const {
  auto fail = [](const std::string& what) { throw Invalid_input("Svg_style: " + what); };
  const Svg_style& s = style_;
  if(s.width < 1 || s.height < 1 || s.width > 100000 || s.height > 100000)
    fail("width and height must be in [1, 100000] pixels");
  if(!(s.margin >= 0) || 2 * s.margin >= std::min(s.width, s.height))
    fail("margin must be non-negative and leave room for the image");
  if(!internal::svg::is_finite(s.view_direction) || internal::svg::norm(s.view_direction) == 0)
    fail("view_direction must be finite and non-zero");
  if(!internal::svg::is_finite(s.up) || !internal::svg::is_finite(s.light_direction) ||
     internal::svg::norm(s.light_direction) == 0)
    fail("up and light_direction must be finite, light_direction non-zero");
  if(!(s.ambient >= 0 && s.ambient <= 1)) fail("ambient must be in [0, 1]");
  if(!(s.hidden_opacity >= 0 && s.hidden_opacity <= 1)) fail("hidden_opacity must be in [0, 1]");
  if(!(s.depth_tolerance >= 0) || !std::isfinite(s.depth_tolerance)) fail("depth_tolerance must be >= 0");
  if(!(s.depth_buffer_scale > 0 && s.depth_buffer_scale <= 8)) fail("depth_buffer_scale must be in (0, 8]");
  if(!(s.edge_width > 0) || !std::isfinite(s.edge_width)) fail("edge_width must be positive");
  if(!(s.min_run_length >= 0) || !std::isfinite(s.min_run_length)) fail("min_run_length must be >= 0");
  internal::svg::Rgb dummy;
  if(!internal::svg::parse_color(s.face_color, dummy)) fail("face_color must be #rrggbb or #rgb");
}

inline internal::svg::Camera Svg_snapshot::fit_camera() const {
  using namespace internal::svg;
  Camera cam;
  cam.dir = style_.view_direction;
  const double dn = norm(cam.dir);
  for(double& c : cam.dir) c /= dn;
  Vec3 right = cross(cam.dir, style_.up);
  if(norm(right) < 1e-9 * std::max(1.0, norm(style_.up))) {
    // Up is parallel to the view: take the axis least aligned with the view direction.
    int axis = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(cam.dir[k]) < std::abs(cam.dir[axis])) axis = k;
    Vec3 e{{0, 0, 0}};
    e[axis] = 1;
    right = cross(cam.dir, e);
  }
  const double rn = norm(right);
  for(double& c : right) c /= rn;
  cam.right = right;
  cam.up = cross(right, cam.dir);

  // Fit to the mesh vertices that faces use (isolated vertices should not shrink the view),
  // or to the overlays when there is no mesh.
  std::vector<const Point*> fit;
  if(!triangles_.empty()) {
    std::vector<char> used(points_.size(), 0);
    for(const auto& t : triangles_)
      for(int v : t) used[v] = 1;
    for(std::size_t v = 0; v < points_.size(); ++v)
      if(used[v]) fit.push_back(&points_[v]);
  } else {
    for(const Polyline& pl : polylines_)
      for(const Point& p : pl.points) fit.push_back(&p);
    for(const Marker& m : markers_) fit.push_back(&m.p);
  }
  const double inf = std::numeric_limits<double>::infinity();
  double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
  for(const Point* p : fit) {
    const double c[3] = {dot(*p, cam.right), dot(*p, cam.up), dot(*p, cam.dir)};
    for(int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  if(fit.empty())
    for(int k = 0; k < 3; ++k) lo[k] = hi[k] = 0;

  const double title_band = style_.title.empty() ? 0.0 : 28.0;
  const double avail_w = style_.width - 2 * style_.margin;
  const double avail_h = std::max(1.0, style_.height - 2 * style_.margin - title_band);
  const double ext_w = hi[0] - lo[0], ext_h = hi[1] - lo[1];
  double scale = std::numeric_limits<double>::max();
  if(ext_w > 0) scale = std::min(scale, avail_w / ext_w);
  if(ext_h > 0) scale = std::min(scale, avail_h / ext_h);
  if(scale == std::numeric_limits<double>::max()) scale = 1; // a single point
  cam.scale = scale;
  cam.xmid = 0.5 * (lo[0] + hi[0]);
  cam.ymid = 0.5 * (lo[1] + hi[1]);
  cam.dmin = lo[2];
  cam.cx = 0.5 * style_.width;
  cam.cy = style_.margin + title_band + 0.5 * avail_h;
  return cam;
}

inline const Svg_snapshot::Frame& Svg_snapshot::frame() const {
  if(frame_valid_) return frame_;
  validate_style();
  Frame fr;
  fr.camera = fit_camera();
  fr.screen.resize(points_.size());
  for(std::size_t v = 0; v < points_.size(); ++v) fr.screen[v] = fr.camera.project(points_[v]);

  // The depth buffer holds all triangles, front- or back-facing: occlusion is physical,
  // whatever the orientation.
  fr.depth.reset(style_.width, style_.height, style_.depth_buffer_scale);
  for(const auto& t : triangles_) fr.depth.rasterize(fr.screen[t[0]], fr.screen[t[1]], fr.screen[t[2]]);

  double diag2 = 0;
  if(!triangles_.empty()) {
    Point lo = points_[triangles_[0][0]], hi = lo;
    for(const auto& t : triangles_)
      for(int v : t)
        for(int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], points_[v][k]);
          hi[k] = std::max(hi[k], points_[v][k]);
        }
    diag2 = internal::svg::dot(internal::svg::sub(hi, lo), internal::svg::sub(hi, lo));
  }
  fr.tolerance = style_.depth_tolerance * std::sqrt(diag2) * fr.camera.scale;
  frame_ = std::move(fr);
  frame_valid_ = true;
  return frame_;
}

inline std::vector<Svg_polyline_run> Svg_snapshot::classify_polyline(const std::vector<Point>& points,
                                                                     bool closed) const {
  std::vector<Svg_polyline_run> runs;
  if(points.empty()) return runs;
  const Frame& fr = frame();
  std::vector<Point> proj;
  proj.reserve(points.size() + 1);
  for(const Point& p : points) proj.push_back(fr.camera.project(p));
  if(closed && points.size() > 1) proj.push_back(proj.front());

  // Samples along the projected polyline. Orthographic projection is affine, so interpolating
  // image position and depth linearly equals projecting the interpolated 3D point.
  struct Sample {
    Point s;
    bool vertex;
    bool visible;
  };
  std::vector<Sample> samples;
  const double step = 0.5 / fr.depth.scale();
  samples.push_back({proj[0], true, false});
  for(std::size_t i = 0; i + 1 < proj.size(); ++i) {
    const Point& a = proj[i];
    const Point& b = proj[i + 1];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / step)));
    for(std::size_t k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      const Point s{{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
      samples.push_back({k == n ? b : s, k == n, false});
    }
  }
  for(Sample& s : samples) s.visible = visible_projected(s.s);

  // Short runs take the state of the previous run (of the next one at the start).
  if(style_.min_run_length > 0) {
    std::size_t begin = 0;
    while(begin < samples.size()) {
      std::size_t end = begin;
      double len = 0;
      while(end + 1 < samples.size() && samples[end + 1].visible == samples[begin].visible) {
        len += std::hypot(samples[end + 1].s[0] - samples[end].s[0], samples[end + 1].s[1] - samples[end].s[1]);
        ++end;
      }
      const bool whole = begin == 0 && end + 1 == samples.size();
      if(!whole && len < style_.min_run_length) {
        const bool state = begin > 0 ? samples[begin - 1].visible : samples[end + 1].visible;
        for(std::size_t k = begin; k <= end; ++k) samples[k].visible = state;
        if(begin > 0) {
          // The flipped run merged with the previous one: rescan from the start of that run.
          while(begin > 0 && samples[begin - 1].visible == state) --begin;
          continue;
        }
      }
      begin = end + 1;
    }
  }

  auto xy = [](const Point& p) { return std::array<double, 2>{{p[0], p[1]}}; };
  runs.push_back({samples[0].visible, {xy(samples[0].s)}});
  for(std::size_t i = 1; i < samples.size(); ++i) {
    if(samples[i].visible != runs.back().visible) {
      const std::array<double, 2> mid{{0.5 * (samples[i - 1].s[0] + samples[i].s[0]),
                                       0.5 * (samples[i - 1].s[1] + samples[i].s[1])}};
      runs.back().points.push_back(mid);
      runs.push_back({samples[i].visible, {mid}});
    }
    if(samples[i].vertex) runs.back().points.push_back(xy(samples[i].s));
  }
  // A closed polyline starting inside a run would show that run as two pieces: join them.
  if(closed && runs.size() > 2 && runs.front().visible == runs.back().visible) {
    std::vector<std::array<double, 2>>& tail = runs.back().points;
    tail.insert(tail.end(), runs.front().points.begin() + 1, runs.front().points.end());
    runs.front() = std::move(runs.back());
    runs.pop_back();
    std::rotate(runs.begin(), runs.begin() + 1, runs.end());
  }
  return runs;
}

inline void Svg_snapshot::render_faces(std::string& out) const {
  using namespace internal::svg;
  const Frame& fr = frame();
  Rgb base;
  parse_color(style_.face_color, base);
  Vec3 light = style_.light_direction;
  const double ln = norm(light);
  for(double& c : light) c /= ln;

  struct Face {
    double depth;
    std::size_t t;
    Vec3 normal; // camera space, oriented towards the viewer
  };
  std::vector<Face> drawn;
  drawn.reserve(triangles_.size());
  double area_sum = 0;
  for(std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& tri = triangles_[t];
    Vec3 n = fr.camera.to_camera(cross(sub(points_[tri[1]], points_[tri[0]]), sub(points_[tri[2]], points_[tri[0]])));
    const double nn = norm(n);
    if(nn == 0) continue; // degenerate: covers nothing
    if(n[2] <= 0) {
      if(style_.cull_back_faces) continue;
      for(double& c : n) c = -c; // seen from behind: shade the side we see
    }
    for(double& c : n) c /= nn;
    const Point &a = fr.screen[tri[0]], &b = fr.screen[tri[1]], &c = fr.screen[tri[2]];
    area_sum += 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    drawn.push_back({(a[2] + b[2] + c[2]) / 3.0, t, n});
  }
  // Painter's algorithm: farthest first; the triangle index breaks ties deterministically.
  std::sort(drawn.begin(), drawn.end(), [](const Face& x, const Face& y) {
    return x.depth != y.depth ? x.depth > y.depth : x.t < y.t;
  });

  const bool edges = style_.edges == Svg_edge_mode::always ||
                     (style_.edges == Svg_edge_mode::automatic && !drawn.empty() &&
                      area_sum / static_cast<double>(drawn.size()) >= 24.0);
  // One group sets the stroke once. Without edges each face is stroked in its own fill color
  // (0.5 px) to hide the anti-aliasing seams between adjacent faces.
  out += edges ? "<g stroke=\"" + escape_xml(style_.edge_color) + "\" stroke-width=\"" + fmt(style_.edge_width) +
                     "\" stroke-linejoin=\"round\">\n"
               : std::string("<g stroke-width=\"0.5\" stroke-linejoin=\"round\">\n");

  std::string current_fill;
  bool open = false;
  for(const Face& f : drawn) {
    std::array<int, 3> tri = triangles_[f.t];
    // Start at the lexicographically smallest point: the text then does not depend on which
    // vertex a data structure lists first.
    int first = 0;
    for(int k = 1; k < 3; ++k)
      if(std::make_pair(points_[tri[k]], tri[k]) < std::make_pair(points_[tri[first]], tri[first])) first = k;
    std::rotate(tri.begin(), tri.begin() + first, tri.end());
    long long x[3], y[3];
    for(int k = 0; k < 3; ++k) {
      x[k] = round_to(fr.screen[tri[k]][0], 1);
      y[k] = round_to(fr.screen[tri[k]][1], 1);
    }
    if((x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]) == 0) continue; // no area left

    const double shade = style_.ambient + (1 - style_.ambient) * std::max(0.0, dot(f.normal, light));
    const Rgb& col = face_colors_.empty() ? base : face_colors_[face_of_[f.t]];
    const std::string fill = to_hex(Rgb{static_cast<int>(std::lround(col.r * shade)),
                                        static_cast<int>(std::lround(col.g * shade)),
                                        static_cast<int>(std::lround(col.b * shade))});
    // Consecutive faces of the same color share one element (one subpath each).
    if(!open || fill != current_fill) {
      if(open) out += "\"/>\n";
      out += "<path fill=\"" + fill + (edges ? std::string() : "\" stroke=\"" + fill) + "\" d=\"";
      current_fill = fill;
      open = true;
    }
    out += 'M';
    append_path_number(out, x[0], false);
    append_path_number(out, y[0], true);
    out += 'l';
    append_path_number(out, x[1] - x[0], false);
    append_path_number(out, y[1] - y[0], true);
    append_path_number(out, x[2] - x[1], true);
    append_path_number(out, y[2] - y[1], true);
    out += 'z';
  }
  if(open) out += "\"/>\n";
  out += "</g>\n";
}

inline void Svg_snapshot::render_runs(std::string& out, bool visible) const {
  using namespace internal::svg;
  if(!visible && style_.hidden == Svg_hidden_mode::omitted) return;
  for(const Polyline& pl : polylines_) {
    std::string d;
    for(const Svg_polyline_run& run : classify_polyline(pl.points, pl.closed)) {
      if(run.visible != visible || run.points.size() < 2) continue;
      long long px = 0, py = 0;
      std::size_t emitted = 0;
      for(std::size_t i = 0; i < run.points.size(); ++i) {
        const long long x = round_to(run.points[i][0], 1), y = round_to(run.points[i][1], 1);
        if(emitted > 0 && x == px && y == py) continue; // repeated after rounding
        d += emitted == 0 ? 'M' : (emitted == 1 ? 'L' : ' ');
        append_path_number(d, x, false);
        append_path_number(d, y, true);
        px = x;
        py = y;
        ++emitted;
      }
      if(emitted == 1) d += 'z'; // a run shorter than the rounding: keep it as a dot
    }
    if(d.empty()) continue;
    out += "<path fill=\"none\" stroke=\"" + escape_xml(pl.color) + "\" stroke-width=\"" + fmt(pl.width) +
           "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if(!visible)
      out += " stroke-dasharray=\"" + fmt(std::max(2.0, 2.5 * pl.width)) + " " + fmt(std::max(1.5, 2.0 * pl.width)) +
             "\" opacity=\"" + fmt(style_.hidden_opacity) + "\"";
    out += " d=\"" + d + "\"/>\n";
  }
}

inline void Svg_snapshot::render_markers(std::string& out, bool visible) const {
  using namespace internal::svg;
  if(!visible && style_.hidden == Svg_hidden_mode::omitted) return;
  for(const Marker& m : markers_) {
    const Point s = project(m.p);
    if(visible_projected(s) != visible) continue;
    const std::string color = escape_xml(m.color);
    out += "<circle cx=\"" + fmt(s[0], 1) + "\" cy=\"" + fmt(s[1], 1) + "\" r=\"" + fmt(m.radius) + "\"";
    if(visible) out += " fill=\"" + color + "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
    else
      out += " fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.2\" stroke-dasharray=\"2 1.5\" opacity=\"" +
             fmt(style_.hidden_opacity) + "\"/>\n";
    if(!m.label.empty())
      out += "<text x=\"" + fmt(s[0] + m.radius + 2, 1) + "\" y=\"" + fmt(s[1] - m.radius - 2, 1) +
             "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#000000\" stroke=\"#ffffff\" "
             "stroke-width=\"3\" paint-order=\"stroke\"" +
             (visible ? std::string() : " opacity=\"" + fmt(style_.hidden_opacity) + "\"") + ">" +
             escape_xml(m.label) + "</text>\n";
  }
}

inline void Svg_snapshot::render_title(std::string& out) const {
  if(style_.title.empty()) return;
  out += "<text x=\"" + internal::svg::fmt(0.5 * style_.width, 1) + "\" y=\"" +
         internal::svg::fmt(style_.margin + 18, 1) +
         "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\" fill=\"#000000\">" +
         internal::svg::escape_xml(style_.title) + "</text>\n";
}

inline std::string Svg_snapshot::render() const {
  using namespace internal::svg;
  frame(); // validates the style before anything is written
  std::string out;
  out.reserve(96 * triangles_.size() / 2 + 4096);
  const std::string w = std::to_string(style_.width), h = std::to_string(style_.height);
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  if(!style_.background.empty() && style_.background != "none")
    out += "<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"" + escape_xml(style_.background) + "\"/>\n";
  render_faces(out);
  // Hidden overlays first, so visible ones are drawn over them where they cross.
  render_runs(out, false);
  render_markers(out, false);
  render_runs(out, true);
  render_markers(out, true);
  render_title(out);
  out += "</svg>\n";
  return out;
}

inline void Svg_snapshot::write_file(const std::string& path) const {
  const std::string doc = render(); // may throw: nothing has been created yet
  // A name unique within the process and unlikely to clash across processes; the temporary
  // file stays in the target folder so the final rename does not cross file systems.
  static std::atomic<unsigned long> counter{0};
  const auto stamp = static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
  const std::string tmp = path + ".tmp" + std::to_string(stamp % 1000000007ULL) + "-" + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if(!out)
      throw File_error("Svg_snapshot::write_file: cannot create '" + tmp +
                       "' (does the folder exist and is it writable?)");
    out.write(doc.data(), static_cast<std::streamsize>(doc.size()));
    out.close();
    if(!out) {
      std::remove(tmp.c_str());
      throw File_error("Svg_snapshot::write_file: writing '" + tmp + "' failed (disk full?)");
    }
  }
  bool renamed = std::rename(tmp.c_str(), path.c_str()) == 0;
#ifdef _WIN32
  // Windows refuses to rename over an existing file (POSIX replaces it atomically).
  if(!renamed) {
    std::remove(path.c_str());
    renamed = std::rename(tmp.c_str(), path.c_str()) == 0;
  }
#endif
  if(!renamed) {
    std::remove(tmp.c_str());
    throw File_error("Svg_snapshot::write_file: cannot rename '" + tmp + "' to '" + path + "'");
  }
}

} // namespace IO
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_IO_SVG_SNAPSHOT_H
