#include <cosk/descriptors/compute_geodesic_to_base.h>

#include "descriptors/detail/geodesic_sampling.h"

#include <cosk/core/errors.h>
#include <cosk/descriptors/heat_geodesics.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

namespace cosk::detail {

namespace {

// Vertices whose value lies within the lowest `fraction` of the value range (at least the
// minimum itself).
std::vector<int> lowest_fraction(const Eigen::VectorXd& value, double fraction) {
  const double lo = value.minCoeff(), hi = value.maxCoeff();
  const double cut = lo + fraction * (hi - lo);
  std::vector<int> chosen;
  for (Eigen::Index v = 0; v < value.size(); ++v)
    if (value(v) <= cut) chosen.push_back(static_cast<int>(v));
  return chosen;
}

/// Ground contacts: the minima of `height` over the surface (found by a sweep from the lowest
/// vertex up, merging sublevel components; a component dies when it meets an older one) whose
/// persistence is at least `min_persistence` and whose height is at most `highest`; for each,
/// the vertices connected to it at heights up to its own + `depth`.
std::vector<int> ground_contacts(const Mesh& mesh, const Eigen::VectorXd& height, double highest,
                                 double min_persistence, double depth) {
  const int n = static_cast<int>(height.size());
  const std::vector<std::vector<int>> neighbours = vertex_adjacency(mesh);
  std::vector<int> order(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) order[static_cast<size_t>(v)] = v;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return height(a) < height(b); });
  std::vector<int> parent(static_cast<size_t>(n), -1), root_min(static_cast<size_t>(n), -1);
  const auto find = [&](int v) {
    while (parent[static_cast<size_t>(v)] != v) {
      parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
      v = parent[static_cast<size_t>(v)];
    }
    return v;
  };
  std::vector<int> contacts;  // minima that stood out before dying (or never died)
  for (const int v : order) {
    parent[static_cast<size_t>(v)] = v;
    root_min[static_cast<size_t>(v)] = v;
    for (const int u : neighbours[static_cast<size_t>(v)]) {
      if (parent[static_cast<size_t>(u)] < 0) continue;  // not swept yet
      int a = find(u), b = find(v);
      if (a == b) continue;
      // the component with the higher minimum dies here (ties: the later vertex)
      const int ma = root_min[static_cast<size_t>(a)], mb = root_min[static_cast<size_t>(b)];
      const bool a_older = height(ma) < height(mb) || (height(ma) == height(mb) && ma < mb);
      if (!a_older) std::swap(a, b);
      const int young = root_min[static_cast<size_t>(b)];
      if (height(v) - height(young) >= min_persistence && height(young) <= highest)
        contacts.push_back(young);
      parent[static_cast<size_t>(b)] = a;
    }
  }
  if (n > 0) contacts.push_back(order.front());  // the lowest vertex never dies
  std::vector<char> in_base(static_cast<size_t>(n), 0);
  std::vector<int> stack;
  for (const int m : contacts) {  // flood each contact's own lowest `depth`
    const double cut = height(m) + depth;
    stack.assign(1, m);
    in_base[static_cast<size_t>(m)] = 1;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (const int u : neighbours[static_cast<size_t>(v)]) {
        if (in_base[static_cast<size_t>(u)] || height(u) > cut) continue;
        in_base[static_cast<size_t>(u)] = 1;
        stack.push_back(u);
      }
    }
  }
  std::vector<int> out;
  for (int v = 0; v < n; ++v)
    if (in_base[static_cast<size_t>(v)]) out.push_back(v);
  return out;
}

}  // namespace

void check_geodesic_to_base_params(const GeodesicToBaseParams& params) {
  const std::string& name = params.name;
  if (!(params.base_fraction >= 0.0 && params.base_fraction <= 1.0))
    throw InvalidInput(with_context(name, "GB base_fraction must lie in [0, 1]"));
  if (params.centre_sample_count < 1)
    throw InvalidInput(with_context(name, "GB centre_sample_count must be at least 1"));
  if (!(params.contact_band >= 0.0 && params.contact_band <= 1.0))
    throw InvalidInput(with_context(name, "GB contact_band must lie in [0, 1]"));
  if (!params.axis.allFinite() || !(params.axis.norm() > 0.0))
    throw InvalidInput(with_context(name, "GB axis must be a non-zero finite vector"));
}

std::vector<int> base_vertices(const Mesh& mesh, const GeodesicToBaseParams& params,
                               const Eigen::VectorXd& agd_per_vertex) {
  if (params.mode == BaseMode::lowest_along_axis) {
    const Eigen::VectorXd height = mesh.V * params.axis.normalized();
    std::vector<int> base = lowest_fraction(height, params.base_fraction);
    if (params.contact_band > 0.0 && height.size() > 0) {
      const double lo = height.minCoeff(), extent = height.maxCoeff() - lo;
      const std::vector<int> contacts =
          ground_contacts(mesh, height, lo + params.contact_band * extent,
                          params.base_fraction * extent, params.base_fraction * extent);
      std::vector<int> both;
      std::set_union(base.begin(), base.end(), contacts.begin(), contacts.end(), std::back_inserter(both));
      base = std::move(both);
    }
    return base;
  }
  return lowest_fraction(agd_per_vertex, params.base_fraction);
}

}  // namespace cosk::detail

namespace cosk {

Eigen::VectorXd compute_geodesic_to_base(const Mesh& mesh, const GeodesicToBaseParams& params) {
  detail::check_geodesic_to_base_params(params);
  const HeatGeodesicSolver solver =
      precompute_heat_geodesics(mesh, {.time_factor = params.time_factor, .name = params.name});
  Eigen::VectorXd agd;
  if (params.mode == BaseMode::geodesic_centre) {
    const detail::FarthestPointSample sample =
        detail::farthest_point_sample(mesh, params.centre_sample_count);
    agd = detail::weighted_row_mean(detail::distances_from_each(solver, sample.sources),
                                    sample.cell_area);
  }
  const Eigen::VectorXd gb =
      heat_geodesic_distance(solver, detail::base_vertices(mesh, params, agd));
  return detail::vertex_to_face_mean(mesh, gb) / std::sqrt(surface_area(mesh));
}

}  // namespace cosk
