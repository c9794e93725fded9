#include "synth/detail/part_model.h"

#include <cosk/mesh/topology.h>
#include <cosk/synth/implicit.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosk::synth_detail {

Primitive capsule(const Vec3& a, const Vec3& b, double ra, double rb, int part) {
  Primitive p;
  p.kind = Primitive::Kind::capsule;
  p.a = a;
  p.b = b;
  p.ra = ra;
  p.rb = rb;
  p.part = part;
  return p;
}

Primitive ellipsoid(const Vec3& centre, const Vec3& radii, const Eigen::Matrix3d& frame,
                    int part) {
  Primitive p;
  p.kind = Primitive::Kind::ellipsoid;
  p.a = centre;
  p.radii = radii;
  p.frame = frame;
  p.part = part;
  return p;
}

double distance(const Primitive& prim, const Vec3& p) {
  if (prim.kind == Primitive::Kind::capsule)
    return implicit::tapered_capsule(p, prim.a, prim.b, prim.ra, prim.rb);
  const Vec3 local = prim.frame.transpose() * (p - prim.a);
  return implicit::ellipsoid(local, Vec3::Zero(), prim.radii);
}

double PartModel::operator()(const Vec3& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Primitive& prim : primitives) {
    const double di = distance(prim, p);
    d = std::isinf(d) ? di : implicit::smooth_union(d, di, blend);
  }
  return d;
}

int PartModel::part_at(const Vec3& p) const {
  int part = 0;
  double best = std::numeric_limits<double>::infinity();
  for (const Primitive& prim : primitives) {
    const double d = distance(prim, p);
    if (d < best) {
      best = d;
      part = prim.part;
    }
  }
  return part;
}

Eigen::AlignedBox3d PartModel::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Primitive& prim : primitives) {
    if (prim.kind == Primitive::Kind::capsule) {
      const double r = std::max(prim.ra, prim.rb);
      box.extend(Vec3(prim.a.array() - r));
      box.extend(Vec3(prim.a.array() + r));
      box.extend(Vec3(prim.b.array() - r));
      box.extend(Vec3(prim.b.array() + r));
    } else {
      // Half extent of a rotated ellipsoid along world axis i: |row i of frame * diag(radii)|.
      const Vec3 half = (prim.frame * prim.radii.asDiagonal()).rowwise().norm();
      box.extend(Vec3(prim.a - half));
      box.extend(Vec3(prim.a + half));
    }
  }
  return box.isEmpty() ? box : Eigen::AlignedBox3d(box.min().array() - blend,
                                                   box.max().array() + blend);
}

double PartModel::min_radius() const {
  double r = std::numeric_limits<double>::infinity();
  for (const Primitive& prim : primitives)
    r = std::min(r, prim.kind == Primitive::Kind::capsule ? std::min(prim.ra, prim.rb)
                                                          : prim.radii.minCoeff());
  return r;
}

namespace {

// Forward-difference gradient at `p`, where the value `fp` is already known.
Vec3 gradient(const PartModel& model, const Vec3& p, double fp, double eps) {
  Vec3 g;
  for (int i = 0; i < 3; ++i) {
    Vec3 q = p;
    q[i] += eps;
    g[i] = (model(q) - fp) / eps;
  }
  return g;
}

}  // namespace

Mesh smooth_on_surface(const Mesh& mesh, const PartModel& model, int iterations, double h) {
  Mesh current = mesh;
  if (iterations <= 0 || mesh.F.rows() == 0) return current;
  const std::vector<std::vector<int>> neighbours = vertex_adjacency(mesh);
  const double eps = 0.1 * h;
  for (int it = 0; it < iterations; ++it) {
    // Area-weighted vertex normals of the current surface.
    MatX3d normal = MatX3d::Zero(current.V.rows(), 3);
    for (Eigen::Index f = 0; f < current.F.rows(); ++f) {
      const Vec3 p0 = current.V.row(current.F(f, 0)), p1 = current.V.row(current.F(f, 1)),
                 p2 = current.V.row(current.F(f, 2));
      const Vec3 n = (p1 - p0).cross(p2 - p0);
      for (int c = 0; c < 3; ++c) normal.row(current.F(f, c)) += n.transpose();
    }
    Mesh next = current;
    for (Eigen::Index v = 0; v < current.V.rows(); ++v) {
      const auto& ring = neighbours[static_cast<size_t>(v)];
      if (ring.empty()) continue;
      Vec3 centroid = Vec3::Zero();
      for (int w : ring) centroid += current.V.row(w).transpose();
      centroid /= static_cast<double>(ring.size());
      const Vec3 p = current.V.row(v).transpose();
      Vec3 n = normal.row(v).transpose();
      if (n.norm() > 0) n.normalize();
      Vec3 move = 0.5 * (centroid - p);
      move -= move.dot(n) * n;
      Vec3 q = p + move;
      {  // one Newton step: the tangential move leaves q within O(h^2) of the surface
        const double fq = model(q);
        const Vec3 g = gradient(model, q, fq, eps);
        const double g2 = g.squaredNorm();
        const Vec3 delta = g2 > 1e-12 ? Vec3(fq / g2 * g) : Vec3::Zero();
        if (delta.norm() <= h) q -= delta;  // else far off the surface: keep the tangential move
      }
      next.V.row(v) = q.transpose();
    }
    // A triangle that would flip or collapse keeps its three vertices where they were; repeat
    // until no triangle is bad (reverting every vertex restores the valid input, so this ends).
    auto raw_normal = [](const Mesh& m, Eigen::Index f) {
      const Vec3 p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
      return Vec3((p1 - p0).cross(p2 - p0));
    };
    for (bool changed = true; changed;) {
      changed = false;
      for (Eigen::Index f = 0; f < next.F.rows(); ++f) {
        const Vec3 before = raw_normal(current, f), after = raw_normal(next, f);
        if (after.norm() > 1e-12 * h * h && before.dot(after) > 0) continue;
        for (int c = 0; c < 3; ++c) {
          const int v = next.F(f, c);
          if (next.V.row(v) != current.V.row(v)) {
            next.V.row(v) = current.V.row(v);
            changed = true;
          }
        }
      }
    }
    current = std::move(next);
  }
  return current;
}

}  // namespace cosk::synth_detail
