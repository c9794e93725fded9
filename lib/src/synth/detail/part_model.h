#pragma once
// A shape as a smooth union of part-tagged primitives: the implicit function, the part of a
// point, a bounding box, and the smoothing post-pass of a polygonised surface (never installed).

#include <cosk/core/types.h>

#include <Eigen/Geometry>

#include <vector>

namespace cosk::synth_detail {

/// One primitive of a part model.
struct Primitive {
  enum class Kind { capsule, ellipsoid } kind = Kind::capsule;
  Vec3 a = Vec3::Zero();         ///< capsule: first end; ellipsoid: centre
  Vec3 b = Vec3::Zero();         ///< capsule: second end
  double ra = 0.1, rb = 0.1;     ///< capsule radii at a and b
  Vec3 radii = Vec3::Ones();     ///< ellipsoid radii along its local axes
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  ///< ellipsoid local axes (columns)
  int part = 0;                  ///< ground-truth part label
};

Primitive capsule(const Vec3& a, const Vec3& b, double ra, double rb, int part);
Primitive ellipsoid(const Vec3& centre, const Vec3& radii, const Eigen::Matrix3d& frame,
                    int part);

/// A smooth union of primitives.
struct PartModel {
  std::vector<Primitive> primitives;
  double blend = 0.05;  ///< smooth-union radius, model units

  /// Signed distance (approximate) of the union; negative inside.
  double operator()(const Vec3& p) const;
  /// Part of the primitive nearest to `p` (smallest signed distance).
  int part_at(const Vec3& p) const;
  /// Box holding every primitive.
  Eigen::AlignedBox3d bounds() const;
  /// Thinnest radius of any primitive.
  double min_radius() const;
};

/// Distance of `p` to one primitive.
double distance(const Primitive& prim, const Vec3& p);

/// Moves every vertex `iterations` times halfway to the centroid of its neighbours within the
/// tangent plane, then projects it back onto the zero set of `model` (one Newton step with a
/// forward-difference gradient of step h / 10). Connectivity is unchanged, so the mesh stays closed
/// and manifold; a vertex move that would flip or collapse a triangle is undone.
Mesh smooth_on_surface(const Mesh& mesh, const PartModel& model, int iterations, double h);

}  // namespace cosk::synth_detail
