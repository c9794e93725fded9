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
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> F;  // #F x 3 the mesh's faces
  // #F x 9: gradients of the hat functions of corners 0, 1, 2 on each face (zero if degenerate)
  Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor> grad_basis;
  Eigen::VectorXd face_area;        // #F
  Eigen::SimplicialLDLT<SpMat> heat;     // (M - t L), #V x #V
  Eigen::SimplicialLDLT<SpMat> poisson;  // -L with vertex `pinned` removed, (#V-1) x (#V-1)
  int pinned = 0;                   // the vertex held at 0 in the Poisson solve
};

}  // namespace cosk::detail
