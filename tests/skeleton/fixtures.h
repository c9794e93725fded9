#pragma once
// Procedural "contracted" meshes for testing the connectivity surgery on its own: the fixture
// shapes with every vertex pulled toward the shape's known axis, as a contraction flow would.

#include <cosk/core/types.h>
#include <cosk/synth/shapes.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cosk::test {

/// Moves every vertex to `axis(p) + factor * (p - axis(p))`.
template <class Axis>
Mesh squash(const Mesh& mesh, double factor, Axis axis) {
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const Vec3 p = mesh.V.row(v).transpose();
    const Vec3 c = axis(p);
    out.V.row(v) = (c + factor * (p - c)).transpose();
  }
  return out;
}

inline Vec3 nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return a + t * d;
}

/// The capsule of `make_capsule(half_length, ...)` squashed onto its axis segment.
inline Mesh contracted_capsule(const Mesh& capsule, double half_length, double factor = 1e-3) {
  return squash(capsule, factor, [&](const Vec3& p) {
    return nearest_on_segment(p, Vec3(-half_length, 0, 0), Vec3(half_length, 0, 0));
  });
}

/// The tripod of `make_tripod(arm_length, ...)` squashed onto its three arm segments.
inline Mesh contracted_tripod(const Mesh& tripod, double arm_length, double factor = 1e-3) {
  return squash(tripod, factor, [&](const Vec3& p) {
    Vec3 best = Vec3::Zero();
    double best_d = INFINITY;
    for (int k = 0; k < 3; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 3.0;
      const Vec3 q = nearest_on_segment(p, Vec3::Zero(),
                                        arm_length * Vec3(std::cos(a), std::sin(a), 0));
      if ((q - p).norm() < best_d) best_d = (q - p).norm(), best = q;
    }
    return best;
  });
}

/// The torus of `make_torus(major_radius, ...)` squashed onto its core circle.
inline Mesh contracted_torus(const Mesh& torus, double major_radius, double factor = 1e-3) {
  return squash(torus, factor, [&](const Vec3& p) {
    const double r = std::hypot(p.x(), p.y());
    return Vec3(major_radius * p.x() / r, major_radius * p.y() / r, 0);
  });
}

}  // namespace cosk::test
