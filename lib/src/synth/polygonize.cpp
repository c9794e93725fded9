#include <cosk/synth/polygonize.h>

#include <cosk/core/errors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace cosk {

namespace {

// The six tetrahedra of the Kuhn subdivision of a cube, as corner indices (corner bit 0 = x,
// bit 1 = y, bit 2 = z). All share the main diagonal 0-7, so neighbouring cubes agree on faces.
constexpr std::array<std::array<int, 4>, 6> kTets = {{{0, 1, 3, 7},
                                                      {0, 3, 2, 7},
                                                      {0, 2, 6, 7},
                                                      {0, 6, 4, 7},
                                                      {0, 4, 5, 7},
                                                      {0, 5, 1, 7}}};

}  // namespace

Mesh polygonize(const ImplicitFunction& f, const Eigen::AlignedBox3d& bounds,
                const PolygonizeParams& params) {
  if (!(params.cell_size > 0)) throw InvalidInput("polygonize: cell_size must be positive");
  const double h = params.cell_size;
  const Vec3 lo = bounds.min() - Vec3::Constant(2 * h);
  const Vec3 extent = bounds.max() + Vec3::Constant(2 * h) - lo;
  const Eigen::Vector3i n = (extent / h).array().ceil().cast<int>().max(1);
  const Eigen::Vector3i np = n + Eigen::Vector3i::Ones();
  if (static_cast<double>(np.x()) * np.y() * np.z() > double(1 << 27))
    throw InvalidInput("polygonize: grid too large, increase cell_size");

  auto point_index = [&](int x, int y, int z) -> long long {
    return (static_cast<long long>(z) * np.y() + y) * np.x() + x;
  };
  auto position = [&](int x, int y, int z) { return Vec3(lo + h * Vec3(x, y, z)); };

  // Sample the function once per grid point; exact zeros are nudged outside so every crossing
  // lies strictly inside a grid edge.
  std::vector<double> value(static_cast<size_t>(np.x()) * np.y() * np.z());
  for (int z = 0; z < np.z(); ++z)
    for (int y = 0; y < np.y(); ++y)
      for (int x = 0; x < np.x(); ++x) {
        double v = f(position(x, y, z));
        if (!std::isfinite(v)) v = 1.0;
        value[static_cast<size_t>(point_index(x, y, z))] = v == 0.0 ? 1e-12 : v;
      }

  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> faces;
  std::unordered_map<long long, int> vertex_on_edge;  // key: lo_point * total + hi_point
  const long long total = static_cast<long long>(value.size());
  const double t_min = params.min_edge_fraction, t_max = 1.0 - params.min_edge_fraction;

  auto crossing = [&](long long a, long long b, const Vec3& pa, const Vec3& pb) {
    const long long key = std::min(a, b) * total + std::max(a, b);
    if (auto it = vertex_on_edge.find(key); it != vertex_on_edge.end()) return it->second;
    const double va = value[static_cast<size_t>(a)], vb = value[static_cast<size_t>(b)];
    // Interpolate from the lower-indexed end so the welded vertex is the same from either side.
    const bool a_first = a < b;
    const double v0 = a_first ? va : vb, v1 = a_first ? vb : va;
    const Vec3& p0 = a_first ? pa : pb;
    const Vec3& p1 = a_first ? pb : pa;
    const double t = std::clamp(v0 / (v0 - v1), t_min, t_max);
    vertices.push_back(p0 + t * (p1 - p0));
    const int id = static_cast<int>(vertices.size()) - 1;
    vertex_on_edge.emplace(key, id);
    return id;
  };

  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        std::array<long long, 8> idx;
        std::array<Vec3, 8> pos;
        for (int c = 0; c < 8; ++c) {
          const int cx = x + (c & 1), cy = y + ((c >> 1) & 1), cz = z + ((c >> 2) & 1);
          idx[static_cast<size_t>(c)] = point_index(cx, cy, cz);
          pos[static_cast<size_t>(c)] = position(cx, cy, cz);
        }
        for (const auto& tet : kTets) {
          std::array<int, 4> inside{}, outside{};
          int ni = 0, no = 0;
          for (int c : tet)
            (value[static_cast<size_t>(idx[static_cast<size_t>(c)])] < 0 ? inside[ni++]
                                                                          : outside[no++]) = c;
          if (ni == 0 || no == 0) continue;
          auto cross = [&](int a, int b) {
            return crossing(idx[static_cast<size_t>(a)], idx[static_cast<size_t>(b)],
                            pos[static_cast<size_t>(a)], pos[static_cast<size_t>(b)]);
          };
          // Outward direction: from the inside corners' centroid to the outside corners'.
          Vec3 outward = Vec3::Zero();
          for (int k = 0; k < no; ++k) outward += pos[static_cast<size_t>(outside[k])] / no;
          for (int k = 0; k < ni; ++k) outward -= pos[static_cast<size_t>(inside[k])] / ni;
          auto emit = [&](int a, int b, int c) {
            const Vec3 n = (vertices[static_cast<size_t>(b)] - vertices[static_cast<size_t>(a)])
                               .cross(vertices[static_cast<size_t>(c)] -
                                      vertices[static_cast<size_t>(a)]);
            if (n.dot(outward) < 0) std::swap(b, c);
            faces.emplace_back(a, b, c);
          };
          if (ni == 1) {
            const int i = inside[0];
            emit(cross(i, outside[0]), cross(i, outside[1]), cross(i, outside[2]));
          } else if (no == 1) {
            const int o = outside[0];
            emit(cross(inside[0], o), cross(inside[1], o), cross(inside[2], o));
          } else {
            // Two inside, two outside: a quad split into two triangles.
            const int a = cross(inside[0], outside[0]), b = cross(inside[0], outside[1]);
            const int c = cross(inside[1], outside[1]), d = cross(inside[1], outside[0]);
            emit(a, b, c);
            emit(a, c, d);
          }
        }
      }

  Mesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t v = 0; v < vertices.size(); ++v)
    mesh.V.row(static_cast<Eigen::Index>(v)) = vertices[v].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    mesh.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return mesh;
}

}  // namespace cosk
