#pragma once
// The shared, immutable state of a HeatGeodesicSolver.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace cosk::detail {

struct HeatGeodesicData {
  using SpMat = Eigen::SparseMatrix<double>;
  Eigen::Index nv = 0;
  double t = 0.0;                   // heat time step (length^2)
  double h = 0.0;                   // mean edge length
  std::string name;                 // shape name for messages
  SpMat gradient;                   // 3#F x #V: rows 3f..3f+2 the gradient on face f
  SpMat divergence;                 // #V x 3#F: integrated divergence, -G^T A
  Eigen::SimplicialLDLT<SpMat> heat;     // (M - t L), #V x #V
  Eigen::SimplicialLDLT<SpMat> poisson;  // -L with vertex `pinned` removed, (#V-1) x (#V-1)
  int pinned = 0;                   // the vertex held at 0 in the Poisson solve
};

}  // namespace cosk::detail
