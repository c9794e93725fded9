#include <cosk/synth/shapes.h>

#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

namespace cosk {

Mesh make_icosphere(int subdivisions, double radius, const Vec3& centre) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> V = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> F = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& v : V) v.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = midpoint.find(key); it != midpoint.end()) return it->second;
      V.push_back((V[static_cast<size_t>(a)] + V[static_cast<size_t>(b)]).normalized());
      return midpoint[key] = static_cast<int>(V.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(F.size() * 4);
    for (const auto& f : F) {
      const int a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.insert(next.end(), {{f[0], a, c}, {f[1], b, a}, {f[2], c, b}, {a, b, c}});
    }
    F = std::move(next);
  }
  Mesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (size_t i = 0; i < V.size(); ++i)
    mesh.V.row(static_cast<Eigen::Index>(i)) = (centre + radius * V[i]).transpose();
  mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t i = 0; i < F.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = F[i].transpose();
  return mesh;
}

Mesh make_capsule(double half_length, double radius, double cell_size) {
  const Vec3 a(-half_length, 0, 0), b(half_length, 0, 0);
  const Eigen::AlignedBox3d box(Vec3(-half_length - radius, -radius, -radius),
                                Vec3(half_length + radius, radius, radius));
  return polygonize([&](const Vec3& p) { return implicit::capsule(p, a, b, radius); }, box,
                    {.cell_size = cell_size});
}

Mesh make_tripod(double arm_length, double radius, double cell_size) {
  std::vector<Vec3> tips;
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 3.0 + std::numbers::pi / 2.0;
    tips.emplace_back(arm_length * std::cos(angle), arm_length * std::sin(angle), 0.0);
  }
  const double reach = arm_length + radius;
  const Eigen::AlignedBox3d box(Vec3(-reach, -reach, -radius), Vec3(reach, reach, radius));
  const double blend = 0.5 * radius;
  return polygonize(
      [&](const Vec3& p) {
        double d = implicit::capsule(p, Vec3::Zero(), tips[0], radius);
        for (int k = 1; k < 3; ++k)
          d = implicit::smooth_union(d, implicit::capsule(p, Vec3::Zero(), tips[k], radius), blend);
        return d;
      },
      box, {.cell_size = cell_size});
}

Mesh make_torus(double major_radius, double minor_radius, double cell_size) {
  const double reach = major_radius + minor_radius;
  const Eigen::AlignedBox3d box(Vec3(-reach, -reach, -minor_radius),
                                Vec3(reach, reach, minor_radius));
  return polygonize(
      [&](const Vec3& p) { return implicit::torus(p, Vec3::Zero(), major_radius, minor_radius); },
      box, {.cell_size = cell_size});
}

}  // namespace cosk
