#pragma once
/// \file
/// Discrete Laplace-Beltrami operators on triangle meshes (Pinkall & Polthier 1993; Meyer et al.
/// 2003), shared by the skeletonisers, the conformal factor and the heat-method geodesics.

#include <cosk/core/types.h>

#include <Eigen/SparseCore>

namespace cosk {

/// `#V x #V` cotangent Laplacian, libigl's sign convention: L(i,j) = (cot a_ij + cot b_ij) / 2
/// for an edge ij, L(i,i) = -sum_j L(i,j); symmetric, negative semi-definite.
/// \param clamp_cotangent cotangents are clamped to [-clamp, clamp] so near-degenerate
///        triangles (as appear during contraction flows) do not produce huge weights.
Eigen::SparseMatrix<double> cotangent_laplacian(const Mesh& mesh, double clamp_cotangent = 1e5);

/// `#V x #V` diagonal lumped mass matrix: one third of the area of the incident triangles per
/// vertex (barycentric cells).
Eigen::SparseMatrix<double> mass_matrix(const Mesh& mesh);

/// `#V` barycentric vertex areas (the diagonal of `mass_matrix`).
Eigen::VectorXd vertex_areas(const Mesh& mesh);

}  // namespace cosk
