#pragma once
/// \file
/// Signed-distance primitives and smooth unions for building shapes procedurally
/// (negative inside, positive outside; units are those of the coordinates).

#include <cosk/core/types.h>
#include <cosk/mesh/measures.h>

#include <algorithm>
#include <cmath>

namespace cosk::implicit {

/// Distance to a sphere of centre `c` and radius `r`.
inline double sphere(const Vec3& p, const Vec3& c, double r) { return (p - c).norm() - r; }

/// Distance to a capsule: the segment a-b thickened by radius `r`.
inline double capsule(const Vec3& p, const Vec3& a, const Vec3& b, double r) {
  return std::sqrt(point_segment_distance2(p, a, b)) - r;
}

/// Distance to a cone-capsule: the segment a-b with radius varying linearly from ra to rb
/// (an approximation of the exact distance, exact when ra == rb).
inline double tapered_capsule(const Vec3& p, const Vec3& a, const Vec3& b, double ra, double rb) {
  const double t = nearest_on_segment(p, a, b);
  return (p - (a + t * (b - a))).norm() - (ra + t * (rb - ra));
}

/// Distance to a torus around the z axis through `c`: major radius R, minor radius r.
inline double torus(const Vec3& p, const Vec3& c, double R, double r) {
  const Vec3 q = p - c;
  const double ring = std::hypot(q.x(), q.y()) - R;
  return std::hypot(ring, q.z()) - r;
}

/// Distance to an axis-aligned ellipsoid (approximate, Quilez's bound), radii `r`.
inline double ellipsoid(const Vec3& p, const Vec3& c, const Vec3& r) {
  const Vec3 q = (p - c).cwiseQuotient(r);
  const double k0 = q.norm();
  const double k1 = (p - c).cwiseQuotient(r.cwiseProduct(r)).norm();
  return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -r.minCoeff();
}

/// Polynomial smooth minimum (smooth union) with blend radius `k` (k = 0: plain min).
inline double smooth_union(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + (a - b) * h - k * h * (1.0 - h);
}

}  // namespace cosk::implicit
