#pragma once
/// \file
/// Per-face and whole-mesh measures: areas, normals, centroids, bounding box, area, volume.

#include <cosk/core/types.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace cosk {

/// `#F` area of every triangle.
Eigen::VectorXd face_areas(const Mesh& mesh);

/// `#F x 3` unit normal of every triangle (right-hand rule on its vertex order); zero for a
/// degenerate triangle.
MatX3d face_normals(const Mesh& mesh);

/// `#F x 3` centroid of every triangle.
MatX3d face_centroids(const Mesh& mesh);

/// Axis-aligned bounding box of the vertices.
Eigen::AlignedBox3d bounding_box(const Mesh& mesh);

/// Length of the bounding-box diagonal (0 for an empty mesh).
double bounding_box_diagonal(const Mesh& mesh);

/// Total surface area.
double surface_area(const Mesh& mesh);

/// Parameter t in [0, 1] of the point a + t (b - a) of segment a-b nearest to `p` (0 if a == b).
inline double nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

/// Squared distance from `p` to the segment a-b.
inline double point_segment_distance2(const Vec3& p, const Vec3& a, const Vec3& b) {
  return (p - (a + nearest_on_segment(p, a, b) * (b - a))).squaredNorm();
}

/// Signed enclosed volume (divergence theorem); positive for a closed mesh with outward normals.
double signed_volume(const Mesh& mesh);

}  // namespace cosk
