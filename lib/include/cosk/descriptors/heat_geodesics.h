#pragma once
/// \file
/// Geodesic distances by the heat method (Crane, Weischedel & Wardetzky, "Geodesics in Heat",
/// ACM TOG 2013) with both linear systems factored once and reused for any number of sources.

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <memory>
#include <span>
#include <string>

namespace cosk {

namespace detail {
struct HeatGeodesicData;  // factorisations and operators; defined in the source
}

/// Parameters of `precompute_heat_geodesics`.
struct HeatParams {
  double time_factor = 2.0;  ///< m in t = m h^2, h the mean edge length (dimensionless). Crane
                             ///< §3.2 suggests 1; on our irregular marching-tetrahedra meshes
                             ///< 2 halves the (always negative) bias: capsule 1.8 % -> 0.9 %,
                             ///< icosphere(5) 0.65 % -> 0.53 % mean relative error
  std::string name = {};     ///< shape name used in error messages (may be empty)
};

/// The prefactored heat method for one mesh: an immutable value. Copies share the same
/// factorisations; solving with it from several threads at once is safe.
class HeatGeodesicSolver {
 public:
  HeatGeodesicSolver() = default;
  /// Number of mesh vertices the solver was built for (0 for a default-constructed solver).
  Eigen::Index vertex_count() const;
  /// Time step t of the heat flow (squared length units).
  double time_step() const;
  /// Mean edge length h of the mesh (length units).
  double mean_edge_length() const;

  /// Internal: the shared state (used by `heat_geodesic_distance`).
  const detail::HeatGeodesicData* data() const { return data_.get(); }

 private:
  friend HeatGeodesicSolver precompute_heat_geodesics(const Mesh& mesh, const HeatParams& params);
  std::shared_ptr<const detail::HeatGeodesicData> data_;
};

/// Factors (M - t L) and L (one vertex pinned) of the cotangent Laplacian L and lumped mass M,
/// and builds the per-face gradient and the integrated divergence operators (Crane et al. 2013,
/// Alg. 1; closed meshes need no boundary condition).
/// \param mesh a closed or open triangle mesh, one connected component, every vertex used,
///        `#V x 3` / `#F x 3`
/// \return the solver value, reusable for any source set
/// \throws InvalidInput on an empty mesh, indices out of range, non-finite coordinates, unused
///         vertices, more than one connected component, or a non-positive time factor
/// \throws SolverError when a factorisation fails
HeatGeodesicSolver precompute_heat_geodesics(const Mesh& mesh, const HeatParams& params = {});

/// Approximate geodesic distance from a set of source vertices (Crane et al. 2013): heat flow
/// for time t, normalised negative gradient, Poisson solve.
/// \param solver from `precompute_heat_geodesics`
/// \param source_vertices one or more vertex indices in [0, #V) (duplicates allowed)
/// \return `#V` distance in the mesh's length units, shifted so the sources are 0 and clamped
///         at 0 (no negative values)
/// \throws InvalidInput for an empty solver, no sources, or an index out of range
/// \throws SolverError when a solve produces non-finite values
Eigen::VectorXd heat_geodesic_distance(const HeatGeodesicSolver& solver,
                                       std::span<const int> source_vertices);

}  // namespace cosk
