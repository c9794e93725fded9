#include <cosk/segment/benchmark_metrics.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <utility>

namespace cosk {
namespace {

/// Segment ids renumbered densely (ascending by id).
Eigen::VectorXi dense(const Eigen::VectorXi& labels, int& count) {
  std::map<int, int> index;
  for (Eigen::Index i = 0; i < labels.size(); ++i) index.emplace(labels(i), 0);
  int next = 0;
  for (auto& [id, k] : index) k = next++;
  count = next;
  Eigen::VectorXi out(labels.size());
  for (Eigen::Index i = 0; i < labels.size(); ++i) out(i) = index[labels(i)];
  return out;
}

/// Area-weighted region scores of A (the segmentation) against B (a reference).
struct RegionScores {
  double rm, rf, rand, gce, lce;
};

RegionScores region_scores(const Eigen::VectorXi& a_raw, const Eigen::VectorXi& b_raw,
                           const Eigen::VectorXd& w) {
  int na = 0, nb = 0;
  const Eigen::VectorXi a = dense(a_raw, na), b = dense(b_raw, nb);
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(na, nb);
  double self = 0.0;
  for (Eigen::Index f = 0; f < a.size(); ++f) {
    n(a(f), b(f)) += w(f);
    self += w(f) * w(f);
  }
  const Eigen::VectorXd ra = n.rowwise().sum(), cb = n.colwise().sum().transpose();
  const double total = ra.sum();

  RegionScores s{};
  // Directional Hamming: D_H(A => B) = sum_j |B_j \ A_best(j)|.
  double dab = 0.0, dba = 0.0;
  for (int j = 0; j < nb; ++j) dab += cb(j) - n.col(j).maxCoeff();
  for (int i = 0; i < na; ++i) dba += ra(i) - n.row(i).maxCoeff();
  s.rm = dab / total;
  s.rf = dba / total;
  // Rand: weighted pairs of distinct faces grouped together in exactly one of A, B.
  const double pairs = total * total - self;
  const double disagree = ra.squaredNorm() + cb.squaredNorm() - 2.0 * n.squaredNorm();
  s.rand = pairs > 0 ? std::clamp(disagree / pairs, 0.0, 1.0) : 0.0;
  // Consistency errors: E(A,B,f) = |A(f) \ B(f)| / |A(f)|.
  double eab = 0.0, eba = 0.0, local = 0.0;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      const double nij = n(i, j);
      if (nij <= 0) continue;
      const double e1 = (ra(i) - nij) / ra(i), e2 = (cb(j) - nij) / cb(j);
      eab += nij * e1;
      eba += nij * e2;
      local += nij * std::min(e1, e2);
    }
  s.gce = std::min(eab, eba) / total;
  s.lce = local / total;
  return s;
}

/// The mesh's vertex graph and its undirected mesh edges.
struct EdgeGraph {
  EdgeTopology topo;
  Eigen::VectorXd length;                                   ///< `#Ed`
  std::vector<std::vector<std::pair<int, double>>> adjacent;  ///< `#V`
};

EdgeGraph edge_graph(const Mesh& mesh) {
  EdgeGraph g{edge_topology(mesh), {}, {}};
  const Eigen::Index ne = g.topo.edges.rows();
  g.length.resize(ne);
  g.adjacent.resize(static_cast<size_t>(mesh.V.rows()));
  for (Eigen::Index e = 0; e < ne; ++e) {
    const int u = g.topo.edges(e, 0), v = g.topo.edges(e, 1);
    g.length(e) = (mesh.V.row(u) - mesh.V.row(v)).norm();
    g.adjacent[static_cast<size_t>(u)].emplace_back(v, g.length(e));
    g.adjacent[static_cast<size_t>(v)].emplace_back(u, g.length(e));
  }
  return g;
}

/// `#Ed` true where the edge separates faces of different segments.
std::vector<bool> cut_edges(const EdgeGraph& g, const Eigen::VectorXi& label) {
  std::vector<bool> cut(g.topo.faces.size(), false);
  for (size_t e = 0; e < g.topo.faces.size(); ++e) {
    const auto& fs = g.topo.faces[e];
    for (size_t k = 1; k < fs.size(); ++k)
      if (label(fs[k]) != label(fs[0])) cut[e] = true;
  }
  return cut;
}

/// Multi-source Dijkstra from the end points of the cut edges: `#V` distance along mesh edges.
Eigen::VectorXd distance_to_cut(const EdgeGraph& g, const std::vector<bool>& cut) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd d = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(g.adjacent.size()), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (size_t e = 0; e < cut.size(); ++e)
    if (cut[e])
      for (int c = 0; c < 2; ++c) {
        const int v = g.topo.edges(static_cast<Eigen::Index>(e), c);
        if (d(v) > 0) {
          d(v) = 0;
          queue.emplace(0.0, v);
        }
      }
  while (!queue.empty()) {
    const auto [dv, v] = queue.top();
    queue.pop();
    if (dv > d(v)) continue;
    for (const auto& [u, len] : g.adjacent[static_cast<size_t>(v)])
      if (dv + len < d(u)) {
        d(u) = dv + len;
        queue.emplace(d(u), u);
      }
  }
  return d;
}

/// Length-weighted mean over the cut edges of `cut` of the distance field `d` (mean of the two
/// end points); infinite parts (other components) are skipped.
double directional_cut_discrepancy(const EdgeGraph& g, const std::vector<bool>& cut,
                                   const Eigen::VectorXd& d) {
  double sum = 0.0, weight = 0.0;
  for (size_t e = 0; e < cut.size(); ++e) {
    if (!cut[e]) continue;
    const auto ei = static_cast<Eigen::Index>(e);
    const double de = 0.5 * (d(g.topo.edges(ei, 0)) + d(g.topo.edges(ei, 1)));
    if (!std::isfinite(de)) continue;
    sum += g.length(ei) * de;
    weight += g.length(ei);
  }
  return weight > 0 ? sum / weight : 0.0;
}

}  // namespace

BenchmarkScores benchmark_metrics(const Mesh& mesh, const Eigen::VectorXi& segmentation,
                                  const std::vector<Eigen::VectorXi>& references,
                                  const BenchmarkParams& params) {
  const Eigen::Index nf = mesh.F.rows();
  if (nf == 0) throw InvalidInput("benchmark metrics: empty mesh");
  if (references.empty()) throw InvalidInput("benchmark metrics: no reference segmentation");
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
    throw InvalidInput("benchmark metrics: face refers to a missing vertex");
  if (segmentation.size() != nf)
    throw InvalidInput("benchmark metrics: " + std::to_string(segmentation.size()) +
                       " labels for " + std::to_string(nf) + " faces");
  for (size_t r = 0; r < references.size(); ++r)
    if (references[r].size() != nf)
      throw InvalidInput("benchmark metrics: reference " + std::to_string(r) + " has " +
                         std::to_string(references[r].size()) + " labels for " +
                         std::to_string(nf) + " faces");

  const Eigen::VectorXd area = face_areas(mesh);
  const Eigen::VectorXd w = params.area_weighted && area.sum() > 0
                                ? Eigen::VectorXd(area)
                                : Eigen::VectorXd(Eigen::VectorXd::Ones(nf));

  // Average radius: area-weighted mean distance of face centroids to the surface centroid.
  const MatX3d centroid = face_centroids(mesh);
  const double total_area = area.sum();
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
  if (total_area > 0) {
    for (Eigen::Index f = 0; f < nf; ++f) centre += area(f) * centroid.row(f).transpose();
    centre /= total_area;
    for (Eigen::Index f = 0; f < nf; ++f)
      radius += area(f) * (centroid.row(f).transpose() - centre).norm();
    radius /= total_area;
  }

  const EdgeGraph graph = edge_graph(mesh);
  const std::vector<bool> own_cut = cut_edges(graph, segmentation);
  const bool own_has_cut = std::find(own_cut.begin(), own_cut.end(), true) != own_cut.end();
  const Eigen::VectorXd own_distance =
      own_has_cut ? distance_to_cut(graph, own_cut) : Eigen::VectorXd();

  BenchmarkScores scores;
  double cd_sum = 0.0;
  for (const Eigen::VectorXi& ref : references) {
    const RegionScores s = region_scores(segmentation, ref, w);
    scores.hamming_rm += s.rm;
    scores.hamming_rf += s.rf;
    scores.rand_index += s.rand;
    scores.gce += s.gce;
    scores.lce += s.lce;

    const std::vector<bool> ref_cut = cut_edges(graph, ref);
    const bool ref_has_cut = std::find(ref_cut.begin(), ref_cut.end(), true) != ref_cut.end();
    if (!own_has_cut && !ref_has_cut) {
      ++scores.cut_references;
    } else if (own_has_cut && ref_has_cut && radius > 0) {
      const double ab =
          directional_cut_discrepancy(graph, own_cut, distance_to_cut(graph, ref_cut));
      const double ba = directional_cut_discrepancy(graph, ref_cut, own_distance);
      cd_sum += (ab + ba) / radius;
      ++scores.cut_references;
    }
  }
  const auto n = static_cast<double>(references.size());
  scores.references = static_cast<int>(references.size());
  scores.hamming_rm /= n;
  scores.hamming_rf /= n;
  scores.hamming = 0.5 * (scores.hamming_rm + scores.hamming_rf);
  scores.rand_index /= n;
  scores.gce /= n;
  scores.lce /= n;
  scores.cut_discrepancy = scores.cut_references > 0
                               ? cd_sum / scores.cut_references
                               : std::numeric_limits<double>::quiet_NaN();
  return scores;
}

}  // namespace cosk
