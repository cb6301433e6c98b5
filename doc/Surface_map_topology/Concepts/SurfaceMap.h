// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Concept of the input maps of the homology inference (thesis 5.1, 5.4.5).

/*!
\ingroup PkgSurfaceMapTopologyConcepts
\cgalConcept

A `SurfaceMap` is an approximate map from a surface mesh A to a surface mesh B, known only by
its action on vertex fields: it transfers complex fields on the vertices of A (one column per
field, one row per vertex in A's vertex index order) to complex fields on the vertices of B.
The homology inference (thesis 5.4.5) applies it to the periodic potentials z^j = exp(2 pi i
phi^j) of A's harmonic cohomology basis (see `encode_periodic()`) and decodes the result on B
(`decode_periodic()`).

The map need not be continuous, injective or complete: sampled maps (vertex-to-point,
vertex-to-vertex, landmarks, closest-point projections) are extended to all of B by harmonic
least-squares interpolation (fit terms plus a weighted cotangent-Laplacian smoothness term);
functional maps transfer fields through their eigenbases. Models report the moduli of the
transferred values: where |z~| is small the phase, and hence the decoded cocycle, is
unreliable.

A transfer is linear in the fields and deterministic: the same map and fields give bitwise the
same result, whatever the mesh type the map was built from (the models work on the package's
own indexed copy of B).

\cgalHasModel `CGAL::Surface_map_topology::Vertex_to_point_map`
\cgalHasModel `CGAL::Surface_map_topology::Landmark_map`
\cgalHasModel `CGAL::Surface_map_topology::Functional_map`
\cgalHasModel `CGAL::Surface_map_topology::Closest_point_map`

\sa `CGAL::Surface_map_topology::IO::read_vertex_to_point_map()`,
`CGAL::Surface_map_topology::IO::read_landmark_map()`,
`CGAL::Surface_map_topology::IO::read_functional_map()`
*/
class SurfaceMap {
public:
  /// \name Sizes
  /// @{

  /// Number of vertices of A: the row count of the fields `transfer()` accepts.
  /// \return |V_A|
  std::size_t number_of_source_vertices() const;

  /// Number of vertices of B: the row count of the fields `transfer()` returns.
  /// \return |V_B|
  std::size_t number_of_target_vertices() const;

  /// A one-line description for logs and tool output, for example
  /// "vertex-to-point map (11482 -> 11472 vertices, 8449 mapped)".
  /// \return the description
  std::string description() const;

  /// @}

  /// \name Transfer
  /// @{

  /// Transfers the fields `z_on_a` (`number_of_source_vertices()` rows, any number of
  /// columns) to B and returns them (`number_of_target_vertices()` rows, as many columns).
  /// The values are not normalized. Throws `CGAL::Surface_map_topology::Invalid_input` when
  /// the row count is wrong, the fields are not finite or the map cannot transfer anything
  /// (for example, no vertex is mapped).
  /// \param z_on_a the fields on A, one row per vertex of A, one column per field
  /// \return the fields on B, one row per vertex of B, one column per field
  CGAL::Surface_map_topology::Periodic_fields transfer(const CGAL::Surface_map_topology::Periodic_fields& z_on_a) const;

  /// Same as above, and fills `stats` with what the transfer did: sample counts, target
  /// vertices no sample reaches, the moduli of the result (minimum, mean, maximum, and the
  /// number of weak vertices below the threshold of `Interpolation_options::weak_modulus`),
  /// the fit residual and timings.
  /// \param z_on_a the fields on A, one row per vertex of A, one column per field
  /// \param stats overwritten with the statistics of this transfer
  /// \return the fields on B, one row per vertex of B, one column per field
  CGAL::Surface_map_topology::Periodic_fields transfer(const CGAL::Surface_map_topology::Periodic_fields& z_on_a,
                                                       CGAL::Surface_map_topology::Transfer_statistics& stats) const;

  /// @}
};
