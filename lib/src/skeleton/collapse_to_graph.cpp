#include <cosk/skeleton/collapse_to_graph.h>

#include <cosk/core/errors.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace cosk {
namespace {

using Quadric = Eigen::Matrix4d;

/// One queued half-edge collapse `from -> to`, valid while `from` keeps its out-stamp (its
/// quadric and edge lengths) and `to` its in-stamp (its quadric).
struct Candidate {
  double cost;
  int from, to;
  std::uint32_t stamp_from, stamp_to;
};

/// Min-heap order: lowest cost first, ties by (from, to): never by address.
struct Later {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.cost != b.cost) return a.cost > b.cost;
    if (a.from != b.from) return a.from > b.from;
    return a.to > b.to;
  }
};

int find_root(std::vector<int>& parent, int v) {
  int root = v;
  while (parent[root] != root) root = parent[root];
  while (parent[v] != root) {
    const int next = parent[v];
    parent[v] = root;
    v = next;
  }
  return root;
}

void check_input(const Mesh& mesh, const std::string& name) {
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  if (nv == 0 || nf == 0)
    throw InvalidInput(with_context(name, "collapse_to_graph: empty mesh"));
  if (!mesh.V.allFinite())
    throw InvalidInput(with_context(name, "collapse_to_graph: non-finite vertex positions"));
  std::vector<int> parent(static_cast<size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(static_cast<size_t>(nv), 0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= nv)
        throw InvalidInput(with_context(name, "collapse_to_graph: face " + std::to_string(f) +
                                                  " has vertex index " + std::to_string(v) +
                                                  " out of range [0, " + std::to_string(nv) + ")"));
      used[static_cast<size_t>(v)] = 1;
    }
    const int a = find_root(parent, mesh.F(f, 0));
    for (int c = 1; c < 3; ++c) {
      const int b = find_root(parent, mesh.F(f, c));
      if (a != b) parent[static_cast<size_t>(b)] = a;
    }
  }
  int unused = 0, roots = 0;
  for (Eigen::Index v = 0; v < nv; ++v) {
    if (!used[static_cast<size_t>(v)]) ++unused;
    else if (find_root(parent, static_cast<int>(v)) == v) ++roots;
  }
  if (unused > 0)
    throw InvalidInput(with_context(
        name, "collapse_to_graph: " + std::to_string(unused) + " vertices belong to no face"));
  if (roots != 1)
    throw InvalidInput(with_context(name, "collapse_to_graph: mesh has " + std::to_string(roots) +
                                              " connected components, expected 1"));
}

/// The simplicial complex being collapsed: sorted vertex adjacency, incident faces, quadrics.
class Collapser {
 public:
  Collapser(const Mesh& mesh, const CollapseParams& params)
      : params_(params),
        nv_(static_cast<int>(mesh.V.rows())),
        pos_(static_cast<size_t>(nv_)),
        adj_(static_cast<size_t>(nv_)),
        vfaces_(static_cast<size_t>(nv_)),
        faces_(static_cast<size_t>(mesh.F.rows())),
        face_alive_(static_cast<size_t>(mesh.F.rows()), 1),
        quadric_(static_cast<size_t>(nv_), Quadric::Zero()),
        parent_(static_cast<size_t>(nv_)),
        alive_(static_cast<size_t>(nv_), 1),
        out_stamp_(static_cast<size_t>(nv_), 0),
        in_stamp_(static_cast<size_t>(nv_), 0),
        mark_(static_cast<size_t>(nv_), 0) {
    for (int v = 0; v < nv_; ++v) pos_[v] = mesh.V.row(v).transpose();
    std::iota(parent_.begin(), parent_.end(), 0);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      const std::array<int, 3> t = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
      faces_[f] = t;
      for (int c = 0; c < 3; ++c) {
        vfaces_[t[c]].push_back(static_cast<int>(f));
        adj_[t[c]].push_back(t[(c + 1) % 3]);
        adj_[t[c]].push_back(t[(c + 2) % 3]);
      }
    }
    for (auto& n : adj_) {
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
    }
    // Degenerate input faces (repeated vertex) carry no area: drop them up front.
    for (size_t f = 0; f < faces_.size(); ++f) {
      const auto& t = faces_[f];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) kill_face(static_cast<int>(f));
    }
    // Each vertex's quadric: the lines of its incident edges.
    for (int i = 0; i < nv_; ++i)
      for (int j : adj_[i])
        if (i < j) {
          const Quadric q = line_quadric(i, j);
          quadric_[i] += q;
          quadric_[j] += q;
        }
  }

  void run() {
    // First pass: never close a cycle of finished (face-less) skeleton edges; such a loop went
    // around a handle. A second pass without that guard clears any faces the first one left.
    for (const bool protect : {params_.protect_cycles, false}) {
      if (!protect && !faces_left()) break;
      heap_.clear();
      for (int i = 0; i < nv_; ++i)
        if (alive_[i])
          for (int j : adj_[i]) push(i, j);
      while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), Later{});
        const Candidate c = heap_.back();
        heap_.pop_back();
        if (!alive_[c.from] || !alive_[c.to]) continue;
        if (out_stamp_[c.from] != c.stamp_from || in_stamp_[c.to] != c.stamp_to) continue;
        if (!adjacent(c.from, c.to) || !has_face(c.from, c.to)) continue;
        if (protect && closes_skeleton_cycle(c.from, c.to)) continue;
        collapse(c.from, c.to);
      }
      if (!protect) break;
    }
  }

  bool faces_left() const {
    return std::any_of(face_alive_.begin(), face_alive_.end(), [](char a) { return a != 0; });
  }

  Skeleton result() {
    Skeleton s;
    std::vector<int> node_of(static_cast<size_t>(nv_), -1);
    int n = 0;
    for (int v = 0; v < nv_; ++v)
      if (alive_[v]) node_of[v] = n++;
    s.nodes.resize(n, 3);
    for (int v = 0; v < nv_; ++v)
      if (alive_[v]) s.nodes.row(node_of[v]) = pos_[v].transpose();
    std::vector<std::array<int, 2>> edges;
    for (int v = 0; v < nv_; ++v)
      if (alive_[v])
        for (int w : adj_[v])
          if (w > v) edges.push_back({node_of[v], node_of[w]});
    s.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
    for (size_t e = 0; e < edges.size(); ++e) {
      s.edges(static_cast<Eigen::Index>(e), 0) = edges[e][0];
      s.edges(static_cast<Eigen::Index>(e), 1) = edges[e][1];
    }
    s.vertex_to_node.resize(nv_);
    for (int v = 0; v < nv_; ++v) s.vertex_to_node(v) = node_of[find_root(parent_, v)];
    return s;
  }

 private:
  Quadric line_quadric(int i, int j) const {
    const Vec3 d = pos_[j] - pos_[i];
    const double len = d.norm();
    if (!(len > 0)) return Quadric::Zero();
    const Vec3 a = d / len;
    const Vec3 b = a.cross(pos_[i]);
    // K p = a x p - a x v_i: its norm is the distance of p to the line through v_i along a.
    Eigen::Matrix<double, 3, 4> K;
    K << 0, -a.z(), a.y(), -b.x(),  //
        a.z(), 0, -a.x(), -b.y(),   //
        -a.y(), a.x(), 0, -b.z();
    return K.transpose() * K;
  }

  double cost(int i, int j) const {
    const Eigen::Vector4d p(pos_[j].x(), pos_[j].y(), pos_[j].z(), 1.0);
    const double shape = std::max(0.0, p.dot((quadric_[i] + quadric_[j]) * p));
    double around = 0;
    for (int k : adj_[i]) around += (pos_[i] - pos_[k]).norm();
    const double sampling = (pos_[i] - pos_[j]).norm() * around;
    return params_.shape_weight * shape + params_.sampling_weight * sampling;
  }

  void push(int i, int j) {
    if (!has_face(i, j)) return;
    heap_.push_back({cost(i, j), i, j, out_stamp_[i], in_stamp_[j]});
    std::push_heap(heap_.begin(), heap_.end(), Later{});
  }

  /// True when i and j share a neighbour k joined to both by face-less edges: merging i into j
  /// would then close the loop i-j-k of finished skeleton edges and lose a cycle.
  bool closes_skeleton_cycle(int i, int j) const {
    const auto& a = adj_[i];
    const auto& b = adj_[j];
    size_t p = 0, q = 0;
    while (p < a.size() && q < b.size()) {
      if (a[p] < b[q]) ++p;
      else if (b[q] < a[p]) ++q;
      else {
        const int k = a[p];
        if (!has_face(i, k) && !has_face(j, k)) return true;
        ++p, ++q;
      }
    }
    return false;
  }

  bool adjacent(int i, int j) const {
    return std::binary_search(adj_[i].begin(), adj_[i].end(), j);
  }

  bool has_face(int i, int j) const {
    const auto& fi = vfaces_[i].size() <= vfaces_[j].size() ? vfaces_[i] : vfaces_[j];
    const int other = vfaces_[i].size() <= vfaces_[j].size() ? j : i;
    for (int f : fi) {
      const auto& t = faces_[f];
      if (t[0] == other || t[1] == other || t[2] == other) return true;
    }
    return false;
  }

  static void erase_value(std::vector<int>& list, int value) {
    const auto it = std::find(list.begin(), list.end(), value);
    if (it != list.end()) list.erase(it);
  }

  static void erase_sorted(std::vector<int>& list, int value) {
    const auto it = std::lower_bound(list.begin(), list.end(), value);
    if (it != list.end() && *it == value) list.erase(it);
  }

  static void insert_sorted(std::vector<int>& list, int value) {
    const auto it = std::lower_bound(list.begin(), list.end(), value);
    if (it == list.end() || *it != value) list.insert(it, value);
  }

  void kill_face(int f) {
    if (!face_alive_[f]) return;
    face_alive_[f] = 0;
    const auto t = faces_[f];
    for (int c = 0; c < 3; ++c) erase_value(vfaces_[t[c]], f);
  }

  static bool same_triangle(std::array<int, 3> a, std::array<int, 3> b) {
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    return a == b;
  }

  /// Half-edge collapse i -> j: i disappears, its faces and edges move to j.
  void collapse(int i, int j) {
    const std::vector<int> old_faces = vfaces_[i];
    for (int f : old_faces) {
      if (!face_alive_[f]) continue;
      auto& t = faces_[f];
      if (t[0] == j || t[1] == j || t[2] == j) {
        kill_face(f);
        continue;
      }
      std::array<int, 3> moved = t;
      for (int& v : moved)
        if (v == i) v = j;
      bool duplicate = false;
      for (int g : vfaces_[j])
        if (same_triangle(faces_[g], moved)) {
          duplicate = true;
          break;
        }
      if (duplicate) {
        kill_face(f);
      } else {
        erase_value(vfaces_[i], f);
        t = moved;
        vfaces_[j].push_back(f);
      }
    }
    vfaces_[i].clear();

    const std::vector<int> old_neighbours = adj_[i];
    for (int k : old_neighbours) {
      if (k == j) continue;
      erase_sorted(adj_[k], i);
      insert_sorted(adj_[k], j);
      insert_sorted(adj_[j], k);
    }
    erase_sorted(adj_[j], i);
    adj_[i].clear();
    quadric_[j] += quadric_[i];
    parent_[i] = j;
    alive_[i] = 0;

    // Costs out of j and out of i's old neighbours changed (edges, and j's quadric); costs into
    // j changed (its quadric). Costs into the other neighbours did not.
    std::vector<int> changed = {j};
    for (int k : old_neighbours)
      if (k != j) changed.push_back(k);
    ++in_stamp_[j];
    for (int s : changed) {
      ++out_stamp_[s];
      mark_[s] = 1;
    }
    for (int s : changed)
      for (int m : adj_[s]) push(s, m);
    for (int m : adj_[j])
      if (!mark_[m]) push(m, j);
    for (int s : changed) mark_[s] = 0;
  }

  const CollapseParams& params_;
  int nv_;
  std::vector<Vec3> pos_;
  std::vector<std::vector<int>> adj_;     // sorted neighbours
  std::vector<std::vector<int>> vfaces_;  // incident live faces
  std::vector<std::array<int, 3>> faces_;
  std::vector<char> face_alive_;
  std::vector<Quadric> quadric_;
  std::vector<int> parent_;
  std::vector<char> alive_;
  std::vector<std::uint32_t> out_stamp_;
  std::vector<std::uint32_t> in_stamp_;
  std::vector<char> mark_;
  std::vector<Candidate> heap_;
};

}  // namespace

Skeleton collapse_to_graph(const Mesh& contracted, const CollapseParams& params) {
  check_input(contracted, params.name);
  if (!(params.shape_weight >= 0) || !(params.sampling_weight >= 0) ||
      params.shape_weight + params.sampling_weight <= 0)
    throw InvalidInput(with_context(params.name, "collapse_to_graph: weights must be >= 0 and "
                                                 "not both zero"));
  Collapser collapser(contracted, params);
  collapser.run();
  if (collapser.faces_left())
    throw SolverError(with_context(params.name, "collapse_to_graph: faces left after surgery"));
  return collapser.result();
}

}  // namespace cosk
