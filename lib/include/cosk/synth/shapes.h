#pragma once
/// \file
/// Simple closed test shapes with known skeletons: a sphere, a capsule (path skeleton, 2 leaves),
/// a tripod (one branch node, 3 leaves), a torus (one cycle). Used as fixtures by tests,
/// examples and benchmarks.

#include <cosk/core/types.h>

namespace cosk {

/// Icosphere: an icosahedron subdivided `subdivisions` times, projected on the sphere
/// (20 * 4^s faces).
Mesh make_icosphere(int subdivisions = 3, double radius = 1.0, const Vec3& centre = Vec3::Zero());

/// A capsule along x: segment from (-half_length,0,0) to (half_length,0,0), given radius.
/// `cell_size` sets the polygonisation resolution (smaller: more faces).
Mesh make_capsule(double half_length = 1.0, double radius = 0.3, double cell_size = 0.05);

/// Three capsules of the given length and radius joined smoothly at the origin, 120 degrees
/// apart in the xy plane.
Mesh make_tripod(double arm_length = 1.0, double radius = 0.22, double cell_size = 0.05);

/// A torus around z: major radius R, minor radius r (genus 1).
Mesh make_torus(double major_radius = 1.0, double minor_radius = 0.3, double cell_size = 0.05);

}  // namespace cosk
