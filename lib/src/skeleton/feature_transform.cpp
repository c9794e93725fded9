#include <cosk/skeleton/feature_transform.h>

#include <cosk/core/errors.h>
#include <cosk/core/parallel_for.h>
#include <cosk/mesh/measures.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace cosk {
Skeleton feature_transform(const Mesh& mesh, const Skeleton& skeleton) {
  const auto nv = mesh.V.rows();
  const auto nn = static_cast<int>(skeleton.nodes.rows());
  const auto ne = static_cast<int>(skeleton.edges.rows());
  if (ne == 0) throw InvalidInput("feature_transform: the skeleton has no edge");
  if (skeleton.vertex_to_node.size() != nv)
    throw InvalidInput("feature_transform: vertex_to_node has " +
                       std::to_string(skeleton.vertex_to_node.size()) + " entries for " +
                       std::to_string(nv) + " vertices");
  for (Eigen::Index v = 0; v < nv; ++v)
    if (skeleton.vertex_to_node(v) < 0 || skeleton.vertex_to_node(v) >= nn)
      throw InvalidInput("feature_transform: vertex_to_node(" + std::to_string(v) + ") = " +
                         std::to_string(skeleton.vertex_to_node(v)) + " out of range");
  std::vector<std::vector<int>> incident(static_cast<size_t>(nn));
  for (int e = 0; e < ne; ++e) {
    const int a = skeleton.edges(e, 0), b = skeleton.edges(e, 1);
    if (a < 0 || b < 0 || a >= nn || b >= nn || a == b)
      throw InvalidInput("feature_transform: edge " + std::to_string(e) + " is invalid");
    incident[a].push_back(e);
    incident[b].push_back(e);
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= nv)
        throw InvalidInput("feature_transform: face " + std::to_string(f) +
                           " has a vertex index out of range");

  Skeleton out = skeleton;
  out.face_to_edge.resize(mesh.F.rows());
  std::vector<char> orphan(static_cast<size_t>(mesh.F.rows()), 0);
  // Each face is decided alone: the result does not depend on the thread count.
  cosk::parallel_for(Eigen::Index{0}, mesh.F.rows(), [&](Eigen::Index f) {
    const Vec3 centroid =
        (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))).transpose() /
        3.0;
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 3; ++c)
      for (int e : incident[skeleton.vertex_to_node(mesh.F(f, c))]) {
        const double d = point_segment_distance2(centroid, skeleton.nodes.row(skeleton.edges(e, 0)).transpose(),
                                                 skeleton.nodes.row(skeleton.edges(e, 1)).transpose());
        if (d < best_d || (d == best_d && e < best)) best_d = d, best = e;
      }
    if (best < 0) {  // NaN distances or nodes without edges
      orphan[static_cast<size_t>(f)] = 1;
      best = 0;
    }
    out.face_to_edge(f) = best;
  });
  const auto bad = std::find(orphan.begin(), orphan.end(), 1);
  if (bad != orphan.end())
    throw InvalidInput("feature_transform: face " + std::to_string(bad - orphan.begin()) +
                       " has no skeleton edge at the nodes of its vertices");
  return out;
}

}  // namespace cosk
