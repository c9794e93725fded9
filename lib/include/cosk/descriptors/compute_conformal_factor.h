#pragma once
/// \file
/// Conformal factor: how much a conformal flattening of the Gaussian curvature stretches the
/// surface, per face.

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// Parameters of `compute_conformal_factor`.
struct ConformalFactorParams {
  double clamp_cotangent = 1e5;  ///< cotangent weights clamped to [-c, c] (dimensionless)
  std::string name = {};         ///< shape name used in error messages
};

/// Conformal factor (Ben-Chen & Gotsman 2008), raw and dimensionless.
///
/// Solves the discrete Poisson problem `-L phi = K_target - K`, where `L` is the cotangent
/// Laplacian (`cotangent_laplacian`, negative semi-definite), `K` the Gaussian curvature as angle
/// defect per vertex and `K_target` the total curvature `sum K = 2 pi chi` distributed in
/// proportion to the vertex areas: `phi` is the log-scale of the conformal map that makes the
/// curvature uniform. One vertex is pinned and the system factorised with
/// Eigen::SimplicialLDLT; `phi` is then shifted to area-weighted mean zero. Cotangent weights
/// and angle defects are invariant under rigid motion and uniform scaling, so is the result.
/// Per face: the mean of its three vertices' `phi`. Tips and protrusions (curvature above the
/// average) get low values, saddles and flat regions high ones.
///
/// \param mesh closed, connected triangle mesh (`validate_mesh` output)
/// \return `#F` conformal factor per face (dimensionless, area-weighted mean about 0)
/// \throws InvalidInput on an empty mesh or indices out of range
/// \throws SolverError when the factorisation fails (e.g. a disconnected mesh)
Eigen::VectorXd compute_conformal_factor(const Mesh& mesh,
                                         const ConformalFactorParams& params = {});

}  // namespace cosk
