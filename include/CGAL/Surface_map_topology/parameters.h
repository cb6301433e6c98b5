// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package, in CGAL's style. CGAL's own list of named parameters is
// closed (it lives in CGAL's headers), so the package extends CGAL::Named_function_parameters
// with its own tags: everything here is readable with CGAL::parameters::get_parameter and
// chains like CGAL's parameters, for example
//
//   namespace SMT = CGAL::Surface_map_topology;
//   SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(7).vertex_point_map(vpm));
//
// Any CGAL named parameter pack (CGAL::parameters::vertex_point_map(vpm)) is accepted as well.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_PARAMETERS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_map_topology {

/// Tags of the package's named parameters.
namespace internal_np {
#define CGAL_SMT_PARAMETER_LIST(X)                                                                   \
  X(base_vertex_t, base_vertex)             /* vertex index where the system of loops is rooted */   \
  X(triangulate_t, triangulate)             /* split polygons into triangle fans before computing */ \
  X(time_limit_t, time_limit)               /* seconds */                                            \
  X(relative_gap_t, relative_gap)           /* optimality gap at which a search may stop */          \
  X(progress_t, progress)                   /* print progress to stderr */                           \
  X(length_tolerance_t, length_tolerance)   /* relative length a path may gain (smoothing) */         \
  X(parametrization_weights_t, parametrization_weights) /* Parametrization_weights of a solve */  \
  X(objective_t, objective)                 /* which objective an optimizer uses */                  \
  X(smoothness_weight_t, smoothness_weight) /* weight of a regularizing Laplacian term */            \
  X(smoothness_energy_t, smoothness_energy) /* which regularizing term (Smoothness_energy) */         \
  X(center_fields_t, center_fields)         /* homology inference: transfer z - mean(z) (bool) */  \
  X(period_transfer_t, period_transfer)     /* homology inference: Period_transfer (fields, sample_paths, combined, automatic) */ \
  X(seed_t, seed)                           /* seed of a pseudo-random generator */                  \
  X(metric_t, metric)                       /* path metric of the layout embedding */                \
  X(memory_limit_mb_t, memory_limit_mb)     /* cap on the memory of a search */                      \
  X(node_limit_t, node_limit)               /* cap on the nodes of a search */                       \
  X(threads_t, threads)                     /* number of worker threads */                           \
  X(edge_weights_t, edge_weights)           /* a std::vector<double> of weights per edge */        \
  X(path_model_t, path_model)               /* layout embedding: Path_model of traced paths */
#define CGAL_SMT_DECLARE_TAG(TAG, NAME) enum TAG { NAME };
CGAL_SMT_PARAMETER_LIST(CGAL_SMT_DECLARE_TAG)
#undef CGAL_SMT_DECLARE_TAG
} // namespace internal_np

/// \ingroup PkgSurfaceMapTopologyRef
/// A named parameter pack that offers the package's parameters and the CGAL parameters the
/// package reads, as chainable member functions.
/// \tparam T the value type of the last parameter
/// \tparam Tag the tag of the last parameter
/// \tparam Base the pack of the earlier parameters
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  /// The CGAL parameter pack this pack extends.
  using Cgal_parameters = CGAL::Named_function_parameters<T, Tag, Base>;
  using Cgal_parameters::Cgal_parameters;

#define CGAL_SMT_MEMBER(TAG, NAME)                                                                   \
  template <typename K>                                                                              \
  Named_parameters<K, internal_np::TAG, Named_parameters> NAME(const K& k) const {                   \
    return Named_parameters<K, internal_np::TAG, Named_parameters>(k, *this);                        \
  }
  CGAL_SMT_PARAMETER_LIST(CGAL_SMT_MEMBER)
#undef CGAL_SMT_MEMBER

#define CGAL_SMT_CGAL_MEMBER(TAG, NAME)                                                              \
  template <typename K>                                                                              \
  Named_parameters<K, CGAL::internal_np::TAG, Named_parameters> NAME(const K& k) const {             \
    return Named_parameters<K, CGAL::internal_np::TAG, Named_parameters>(k, *this);                  \
  }
  CGAL_SMT_CGAL_MEMBER(vertex_point_t, vertex_point_map)
  CGAL_SMT_CGAL_MEMBER(vertex_index_t, vertex_index_map)
  CGAL_SMT_CGAL_MEMBER(geom_traits_t, geom_traits)
  CGAL_SMT_CGAL_MEMBER(verbose_t, verbose)
#undef CGAL_SMT_CGAL_MEMBER
};

namespace parameters {

/// The type of the empty parameter pack.
using Default_named_parameters = CGAL::parameters::Default_named_parameters;

/// \ingroup PkgSurfaceMapTopologyRef
/// The empty parameter pack.
/// \return `CGAL::parameters::default_values()`
/// Complexity: constant.
inline CGAL::parameters::Default_named_parameters default_values() { return CGAL::parameters::default_values(); }

#define CGAL_SMT_FREE(TAG, NAME)                                                                     \
  template <typename K>                                                                              \
  Named_parameters<K, internal_np::TAG> NAME(const K& k) {                                           \
    return Named_parameters<K, internal_np::TAG>(k);                                                 \
  }
CGAL_SMT_PARAMETER_LIST(CGAL_SMT_FREE)
#undef CGAL_SMT_FREE

#define CGAL_SMT_CGAL_FREE(TAG, NAME)                                                                \
  template <typename K>                                                                              \
  Named_parameters<K, CGAL::internal_np::TAG> NAME(const K& k) {                                     \
    return Named_parameters<K, CGAL::internal_np::TAG>(k);                                           \
  }
CGAL_SMT_CGAL_FREE(vertex_point_t, vertex_point_map)
CGAL_SMT_CGAL_FREE(vertex_index_t, vertex_index_map)
CGAL_SMT_CGAL_FREE(geom_traits_t, geom_traits)
CGAL_SMT_CGAL_FREE(verbose_t, verbose)
#undef CGAL_SMT_CGAL_FREE

} // namespace parameters

namespace internal {

/// Reads a package parameter with a default, from any CGAL named parameter pack.
template <typename Tag, typename NamedParameters, typename Default>
Default parameter_or(const NamedParameters& np, Tag tag, const Default& d) {
  return static_cast<Default>(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), d));
}

} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_PARAMETERS_H
