#include <cosk/mesh/input_face_map.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <map>

namespace cosk {

namespace {

using Key = std::array<double, 9>;

// Exact vertex positions of a face, sorted, so any rotation or flip of it gives the same key.
Key face_key(const Mesh& mesh, Eigen::Index f) {
  std::array<std::array<double, 3>, 3> corners;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) corners[static_cast<size_t>(c)][static_cast<size_t>(k)] = mesh.V(mesh.F(f, c), k);
  std::sort(corners.begin(), corners.end());
  Key key;
  for (size_t i = 0; i < 9; ++i) key[i] = corners[i / 3][i % 3];
  return key;
}

struct CentroidCloud {
  const MatX3d& points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points.rows()); }
  double kdtree_get_pt(size_t i, size_t d) const {
    return points(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

}  // namespace

Eigen::VectorXi input_face_map(const Mesh& input, const Mesh& validated) {
  if (validated.F.rows() == 0) throw InvalidInput("input_face_map: validated mesh has no faces");
  std::map<Key, int> face_of_key;
  for (Eigen::Index f = 0; f < validated.F.rows(); ++f)
    face_of_key.emplace(face_key(validated, f), static_cast<int>(f));

  const MatX3d centroids = face_centroids(validated);
  CentroidCloud cloud{centroids};
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CentroidCloud>,
                                                   CentroidCloud, 3>;
  std::unique_ptr<Tree> tree;  // built only if some input face has no exact match

  Eigen::VectorXi map(input.F.rows());
  for (Eigen::Index f = 0; f < input.F.rows(); ++f) {
    if (auto it = face_of_key.find(face_key(input, f)); it != face_of_key.end()) {
      map(f) = it->second;
      continue;
    }
    if (!tree) {
      tree = std::make_unique<Tree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    }
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 3; ++k) c += input.V.row(input.F(f, k)).transpose() / 3.0;
    unsigned int nearest = 0;
    double distance = 0;
    tree->knnSearch(c.data(), 1, &nearest, &distance);
    map(f) = static_cast<int>(nearest);
  }
  return map;
}

}  // namespace cosk
