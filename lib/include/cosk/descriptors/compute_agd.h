#pragma once
/// \file
/// Average geodesic distance per face (Hilaga, Shinagawa, Kohmura & Kunii, "Topology matching
/// for fully automatic similarity estimation of 3D shapes", SIGGRAPH 2001).

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// Parameters of `compute_agd`.
struct AgdParams {
  int sample_count = 64;     ///< farthest-point source vertices (count); more is more exact
  double time_factor = 2.0;  ///< heat-method m in t = m h^2 (dimensionless)
  std::string name = {};     ///< shape name used in error messages (may be empty)
};

/// Average geodesic distance from every face to the rest of the surface, estimated from a
/// deterministic farthest-point sample of source vertices (edge-graph FPS seeded at the vertex
/// nearest the surface centroid). Each source carries the area of its FPS (Voronoi) cell; per
/// vertex AGD = sum_s a_s d_s(v) / sum_s a_s with heat-method distances d_s; per face the mean
/// of its three vertices. Distances are divided by sqrt(surface area), so the result is
/// invariant to uniform scaling and rigid motion (up to sampling ties); sources are solved in
/// parallel, the result is identical at any thread count.
/// \param mesh closed triangle mesh, one connected component, `#V x 3` / `#F x 3`
/// \return `#F` raw AGD (un-normalised to [0,1]; in units of sqrt(area))
/// \throws InvalidInput on a bad mesh (see `precompute_heat_geodesics`) or sample_count < 1
/// \throws SolverError when the heat method fails
Eigen::VectorXd compute_agd(const Mesh& mesh, const AgdParams& params = {});

}  // namespace cosk
