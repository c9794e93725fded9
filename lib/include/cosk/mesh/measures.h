#pragma once
/// \file
/// Per-face and whole-mesh measures: areas, normals, centroids, bounding box, area, volume.

#include <cosk/core/types.h>

#include <Eigen/Geometry>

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

/// Signed enclosed volume (divergence theorem); positive for a closed mesh with outward normals.
double signed_volume(const Mesh& mesh);

}  // namespace cosk
