// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Typed errors of the package. User input never aborts the process: functions throw one of
// these, naming what is wrong (file and line, vertex or edge index, expected vs found).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_EXCEPTIONS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Base class of all errors thrown by the package.
class Error : public std::runtime_error {
public:
  /// An error with the given message.
  /// \param what the message
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The input violates a precondition that can be checked (wrong topology, wrong sizes,
/// indices out of range, non-finite coordinates...).
class Invalid_input : public Error {
public:
  /// An error with the given message.
  /// \param what the message, naming the offending element
  explicit Invalid_input(const std::string& what) : Error(what) {}
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A mesh violates the topological preconditions of an algorithm (closed, manifold,
/// connected, triangulated).
class Invalid_mesh : public Invalid_input {
public:
  /// An error with the given message.
  /// \param what the message, naming the vertex, edge or face concerned
  explicit Invalid_mesh(const std::string& what) : Invalid_input(what) {}
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A file could not be read: missing, truncated or malformed. The message names the file
/// and, where it applies, the line.
class File_error : public Invalid_input {
public:
  /// An error with the given message.
  /// \param what the message, naming the file (and line)
  explicit File_error(const std::string& what) : Invalid_input(what) {}
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A numerical computation failed (for example a factorization of a singular system).
class Numerical_error : public Error {
public:
  /// An error with the given message.
  /// \param what the message
  explicit Numerical_error(const std::string& what) : Error(what) {}
};

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_EXCEPTIONS_H
