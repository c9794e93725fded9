#pragma once
/// \file
/// Polygonisation of an implicit surface by marching tetrahedra on a regular grid.

#include <cosk/core/types.h>

#include <Eigen/Geometry>

#include <functional>

namespace cosk {

/// Implicit function: negative inside, positive outside.
using ImplicitFunction = std::function<double(const Vec3&)>;

struct PolygonizeParams {
  double cell_size = 0.05;       ///< grid spacing, in coordinate units
  double min_edge_fraction = 0.05;  ///< crossings are kept at least this fraction of a grid edge
                                    ///< away from its ends so no triangle degenerates
};

/// Polygonises the zero level set of `f` inside `bounds` (the box is padded by two cells so a
/// surface strictly inside it is closed). Each cube is split into six tetrahedra around its main
/// diagonal (a conforming Kuhn subdivision), so the result is a closed, 2-manifold triangle mesh
/// with outward orientation, vertices welded along grid edges. Deterministic.
/// \throws InvalidInput when `cell_size` is not positive or the grid would exceed 2^27 points.
Mesh polygonize(const ImplicitFunction& f, const Eigen::AlignedBox3d& bounds,
                const PolygonizeParams& params = {});

}  // namespace cosk
