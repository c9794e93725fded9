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

/// Whether rows x = rhs has a solution over Z2 (rows: bitsets over `vars` unknowns).
bool solvable_mod2(std::vector<std::vector<std::uint64_t>>& rows, std::vector<char>& rhs, int vars) {
  size_t rank = 0;
  for (int col = 0; col < vars && rank < rows.size(); ++col) {
    const size_t word = static_cast<size_t>(col) / 64;
    const std::uint64_t bit = std::uint64_t{1} << (col % 64);
    size_t pivot = rank;
    while (pivot < rows.size() && !(rows[pivot][word] & bit)) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[pivot], rows[rank]);
    std::swap(rhs[pivot], rhs[rank]);
    for (size_t r = 0; r < rows.size(); ++r)
      if (r != rank && (rows[r][word] & bit)) {
        for (size_t w = 0; w < rows[r].size(); ++w) rows[r][w] ^= rows[rank][w];
        rhs[r] ^= rhs[rank];
      }
    ++rank;
  }
  for (size_t r = rank; r < rows.size(); ++r)
    if (rhs[r]) return false;
  return true;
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
        for (int o : {t[(c + 1) % 3], t[(c + 2) % 3]})
          if (o != t[c]) adj_[t[c]].push_back(o);  // a degenerate face joins no vertex to itself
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
    genus_ = closed_surface_genus();
    handle_budget_ = genus_;
    face_seen_.assign(faces_.size(), 0);
    face_group_.assign(faces_.size(), 0);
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
    // First pass: never close a cycle of finished (face-less) skeleton edges, and never lose more
    // 1-cycles than the surface has handles (see handle_loops_killed). Then passes that keep only
    // the handle budget, each after removing faces that block every collapse in a way that keeps
    // the cycles (remove_stuck_faces); a last pass without guard clears whatever is left.
    const bool budget = handle_budget_ >= 0;
    if (params_.protect_cycles) {
      collapse_pass(/*protect=*/true, budget);
      if (budget)
        while (faces_left()) {
          collapse_pass(/*protect=*/false, budget);
          if (!faces_left() || !remove_stuck_faces()) break;
        }
    }
    if (faces_left()) collapse_pass(/*protect=*/false, /*budget=*/false);
  }

  /// Collapses the cheapest allowed half-edge until none is left.
  void collapse_pass(bool protect, bool budget) {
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
      if (budget) {
        const int handles = handle_loops_killed(c.from, c.to);
        if (handles > handle_budget_) continue;
        handle_budget_ -= handles;
      }
      collapse(c.from, c.to);
    }
  }

  /// When every collapse is refused (e.g. four mutually joined vertices with one face left, where
  /// contracting any edge of the face closes a loop that bounds nothing), removes faces without
  /// changing the 1-cycles: first every face with an edge no other face shares, together with
  /// that edge (an elementary collapse: same homotopy type), repeatedly; else one face whose
  /// boundary still bounds the other faces (it lies on a closed 2-cycle: only that 2-cycle goes).
  /// Returns whether anything was removed.
  bool remove_stuck_faces() {
    bool removed = false;
    for (bool again = true; again;) {
      again = false;
      for (size_t f = 0; f < faces_.size(); ++f) {
        if (!face_alive_[f]) continue;
        const auto t = faces_[f];
        for (int c = 0; c < 3; ++c) {
          const int u = t[c], v = t[(c + 1) % 3];
          if (faces_on_edge(u, v) != 1) continue;
          kill_face(static_cast<int>(f));
          erase_sorted(adj_[u], v);
          erase_sorted(adj_[v], u);
          again = removed = true;
          break;
        }
      }
    }
    if (removed) return true;
    for (size_t f = 0; f < faces_.size(); ++f) {
      if (!face_alive_[f]) continue;
      const auto t = faces_[f];
      kill_face(static_cast<int>(f));
      if (chain_bounds({edge(t[0], t[1]), edge(t[1], t[2]), edge(t[0], t[2])})) return true;
      revive_face(static_cast<int>(f));
    }
    return false;
  }

  int faces_on_edge(int u, int v) const {
    int count = 0;
    for (int f : vfaces_[u]) count += contains(faces_[f], v) ? 1 : 0;
    return count;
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
    bool closes = false;
    for_each_common_neighbour(i, j, [&](int k) {
      closes = !has_face(i, k) && !has_face(j, k);
      return closes;  // stop at the first one
    });
    return closes;
  }

  /// Calls `visit(k)` for every common neighbour k of i and j in ascending order, until it
  /// returns true (the neighbour lists are sorted: one merge-like walk).
  template <class Visit>
  void for_each_common_neighbour(int i, int j, Visit&& visit) const {
    const auto& a = adj_[i];
    const auto& b = adj_[j];
    size_t p = 0, q = 0;
    while (p < a.size() && q < b.size()) {
      if (a[p] < b[q]) ++p;
      else if (b[q] < a[p]) ++q;
      else {
        if (visit(a[p])) return;
        ++p, ++q;
      }
    }
  }

  /// The genus of the input when it is a closed surface (every edge in exactly two faces), else -1.
  int closed_surface_genus() const {
    long vertices = 0, edges = 0, faces = 0;
    for (int v = 0; v < nv_; ++v) {
      vertices += vfaces_[v].empty() ? 0 : 1;
      for (int w : adj_[v]) {
        if (w < v) continue;
        int shared = 0;
        for (int f : vfaces_[v]) shared += contains(faces_[f], w) ? 1 : 0;
        if (shared != 2) return -1;
        ++edges;
      }
    }
    for (char alive : face_alive_) faces += alive;
    const long chi = vertices - edges + faces;
    return chi <= 2 && chi % 2 == 0 ? static_cast<int>((2 - chi) / 2) : -1;
  }

  static bool contains(const std::array<int, 3>& t, int v) {
    return t[0] == v || t[1] == v || t[2] == v;
  }

  /// By how much collapsing i -> j lowers the rank of the complex's first homology (mod 2): the
  /// collapse contracts each loop i-j-k through a common neighbour k without a face ijk, and the
  /// rank drops by the dimension of their span modulo boundaries. On a closed surface of genus g
  /// the rank is 2g; the g cycles around the tubes must go, the g along the handles are the
  /// skeleton's cycles, so at most g may be lost in all (`handle_budget_`). A loop that bounds
  /// (pinches off a part of the surface) loses nothing.
  int handle_loops_killed(int i, int j) {
    if (genus_ == 0) return 0;  // the first homology is 0 and cannot grow: nothing to lose
    std::vector<int>& ks = loop_tips_;  // tips k of the loops i-j-k without a face ijk
    ks.clear();
    for_each_common_neighbour(i, j, [&](int k) {
      bool face_ijk = false;
      for (int f : vfaces_[i]) face_ijk = face_ijk || (contains(faces_[f], j) && contains(faces_[f], k));
      if (!face_ijk) ks.push_back(k);
      return false;
    });
    const int loops = static_cast<int>(ks.size());
    if (loops == 0) return 0;
    // Each loop alone first: if all bound, so do their sums (boundaries form a subspace).
    int alone = 0;
    for (int k : ks) {
      alone += chain_bounds({edge(i, j), edge(j, k), edge(i, k)}) ? 0 : 1;
      if (alone > 0 && handle_budget_ == 0) return alone;  // any loss is refused: stop here
    }
    if (alone <= 1 || loops > 4) return alone;  // exact when at most one does not bound; else
                                                // (rare, > 4 loops) never an underestimate
    // The sums of loops that bound form a subspace: 2^bounding - 1 non-empty masks.
    int bounding_masks = 0;
    for (unsigned mask = 1; mask < (1u << loops); ++mask) {
      Chain chain;
      for (int l = 0; l < loops; ++l)
        if (mask >> l & 1u)
          for (const Edge& e : {edge(i, j), edge(j, ks[l]), edge(i, ks[l])}) toggle_edge(chain, e);
      bounding_masks += chain_bounds(chain) ? 1 : 0;
    }
    int bounding = 0;
    while ((1 << (bounding + 1)) <= bounding_masks + 1) ++bounding;
    return loops - bounding;
  }

  using Edge = std::pair<int, int>;  // smaller vertex first
  using Chain = std::vector<Edge>;    // a 1-chain mod 2: its edges with coefficient 1

  static Edge edge(int u, int v) { return {std::min(u, v), std::max(u, v)}; }

  static void toggle_edge(Chain& chain, const Edge& e) {
    const auto it = std::find(chain.begin(), chain.end(), e);
    if (it == chain.end()) chain.push_back(e);
    else chain.erase(it);
  }

  static bool in_chain(const Chain& chain, int u, int v) {
    return std::find(chain.begin(), chain.end(), edge(u, v)) != chain.end();
  }

  /// Bit x set when face t contains chain edge x.
  static std::uint32_t chain_edges_of(const std::array<int, 3>& t, const Chain& chain) {
    std::uint32_t bits = 0;
    for (size_t x = 0; x < chain.size(); ++x)
      if (contains(t, chain[x].first) && contains(t, chain[x].second)) bits |= std::uint32_t{1} << x;
    return bits;
  }

  /// True when the cycle `chain` (a few edges) bounds a set of live faces (mod 2), i.e.
  /// contracting it changes no 1-cycle. The faces on chain edges seed one breadth-first search
  /// each across every other edge; searches that meet form one group, so every other edge has all
  /// its faces inside one group. The groups whose search has ended are tested first (a pinched-off
  /// part is small and usually the answer); only if they do not bound is the last one searched to
  /// the end.
  bool chain_bounds(const Chain& chain) {
    if (chain.empty()) return true;
    for (const Edge& e : chain)
      if (!has_face(e.first, e.second)) return false;  // no face holds it: it bounds nothing
    std::vector<int>& side = side_faces_;
    side.clear();
    for (const Edge& e : chain)
      for (int f : vfaces_[e.first])
        if (contains(faces_[f], e.second) && std::find(side.begin(), side.end(), f) == side.end())
          side.push_back(f);
    const int groups = static_cast<int>(side.size());
    std::vector<int>& group_parent = group_parent_;
    std::vector<int>& pending = group_pending_;  // faces queued per group (at its root)
    group_parent.resize(static_cast<size_t>(groups));
    std::iota(group_parent.begin(), group_parent.end(), 0);
    pending.assign(static_cast<size_t>(groups), 1);
    ++seen_stamp_;
    std::vector<std::pair<int, int>>& queue = bfs_queue_;  // (face, group it was reached from)
    queue.clear();
    for (int g = 0; g < groups; ++g) {
      face_seen_[side[g]] = seen_stamp_;
      face_group_[side[g]] = g;
      queue.push_back({side[g], g});
    }
    int growing = groups;  // groups with faces still queued
    size_t head = 0;
    auto search = [&](bool to_the_end) {
      for (; head < queue.size() && (to_the_end || growing > 1); ++head) {
        const int f = queue[head].first;
        const int root = find_root(group_parent, queue[head].second);
        const auto t = faces_[f];
        for (int c = 0; c < 3; ++c) {
          const int u = t[c], v = t[(c + 1) % 3];
          if (in_chain(chain, u, v)) continue;  // never cross a chain edge
          for (int g : vfaces_[u]) {
            if (!contains(faces_[g], v)) continue;
            if (face_seen_[g] != seen_stamp_) {
              face_seen_[g] = seen_stamp_;
              face_group_[g] = root;
              queue.push_back({g, root});
              ++pending[root];
              continue;
            }
            const int other = find_root(group_parent, face_group_[g]);
            if (other == root) continue;
            const int before = (pending[root] > 0) + (pending[other] > 0);  // two searches met
            group_parent[other] = root;
            pending[root] += pending[other];
            pending[other] = 0;
            growing -= before - (pending[root] > 0);
          }
        }
        if (--pending[root] == 0) --growing;
      }
    };
    search(false);
    std::vector<int>& faces = group_faces_;
    faces.clear();
    for (const auto& [f, label] : queue)
      if (pending[find_root(group_parent, label)] == 0) faces.push_back(f);
    if (faces_bound_chain(faces, chain)) return true;
    if (growing == 0) return false;
    search(true);
    faces.clear();
    for (const auto& entry : queue) faces.push_back(entry.first);
    return faces_bound_chain(faces, chain);
  }

  /// Whether some subset S of `faces` (closed: every face on a non-chain edge of theirs is among
  /// them) has boundary exactly `chain`: S meets every other edge an even number of times and
  /// each chain edge an odd number. Faces on an edge that no other face of the set shares cannot
  /// be in S and are peeled; the rest splits into patches joined across edges with exactly two
  /// faces (a patch is all in S or all out); the edges with three or more faces and the loop
  /// edges then give a small linear system over Z2 in one unknown per patch.
  bool faces_bound_chain(const std::vector<int>& faces, const Chain& chain) {
    const int n = static_cast<int>(faces.size());
    if (n == 0) return false;
    // Non-loop edges as (key, local face), grouped by key.
    std::vector<std::pair<std::uint64_t, int>>& entries = edge_entries_;
    entries.clear();
    std::vector<std::uint32_t>& chain_bits = local_chain_bits_;
    chain_bits.assign(static_cast<size_t>(n), 0);
    for (int a = 0; a < n; ++a) {
      const auto& t = faces_[faces[a]];
      chain_bits[a] = chain_edges_of(t, chain);
      for (int c = 0; c < 3; ++c) {
        const int u = std::min(t[c], t[(c + 1) % 3]), v = std::max(t[c], t[(c + 1) % 3]);
        if (in_chain(chain, u, v)) continue;
        entries.push_back({static_cast<std::uint64_t>(u) << 32 | static_cast<std::uint32_t>(v), a});
      }
    }
    std::sort(entries.begin(), entries.end());
    // edge_start[e] .. edge_start[e + 1]: the entries of edge e; face_edges: each face's edges.
    std::vector<int>& edge_start = edge_start_;
    edge_start.clear();
    std::vector<std::array<int, 3>>& face_edges = local_face_edges_;
    face_edges.assign(static_cast<size_t>(n), {-1, -1, -1});
    for (size_t x = 0; x < entries.size(); ++x) {
      if (x == 0 || entries[x].first != entries[x - 1].first) edge_start.push_back(static_cast<int>(x));
      auto& fe = face_edges[entries[x].second];
      for (int& slot : fe)
        if (slot < 0) {
          slot = static_cast<int>(edge_start.size()) - 1;
          break;
        }
    }
    const int edges = static_cast<int>(edge_start.size());
    edge_start.push_back(static_cast<int>(entries.size()));
    // Peel faces that sit alone on an edge.
    std::vector<int>& count = edge_count_;
    count.resize(static_cast<size_t>(edges));
    std::vector<char>& removed = local_removed_;
    removed.assign(static_cast<size_t>(n), 0);
    std::vector<int>& lonely = lonely_edges_;
    lonely.clear();
    for (int e = 0; e < edges; ++e) {
      count[e] = edge_start[e + 1] - edge_start[e];
      if (count[e] == 1) lonely.push_back(e);
    }
    while (!lonely.empty()) {
      const int e = lonely.back();
      lonely.pop_back();
      if (count[e] != 1) continue;
      for (int x = edge_start[e]; x < edge_start[e + 1]; ++x) {
        const int a = entries[x].second;
        if (removed[a]) continue;
        removed[a] = 1;
        for (int other : face_edges[a])
          if (other >= 0 && --count[other] == 1) lonely.push_back(other);
      }
    }
    // Patches across two-face edges.
    std::vector<int>& patch = local_patch_;
    patch.resize(static_cast<size_t>(n));
    std::iota(patch.begin(), patch.end(), 0);
    for (int e = 0; e < edges; ++e) {
      if (count[e] != 2) continue;
      int first = -1;
      for (int x = edge_start[e]; x < edge_start[e + 1]; ++x) {
        const int a = entries[x].second;
        if (removed[a]) continue;
        if (first < 0) first = a;
        else patch[find_root(patch, a)] = find_root(patch, first);
      }
    }
    std::vector<int>& var = local_var_;
    var.assign(static_cast<size_t>(n), -1);
    int vars = 0;
    for (int a = 0; a < n; ++a)
      if (!removed[a] && find_root(patch, a) == a) var[a] = vars++;
    if (vars == 0) return false;
    const size_t words = (static_cast<size_t>(vars) + 63) / 64;
    std::vector<std::vector<std::uint64_t>> rows;
    std::vector<char> rhs;
    std::vector<std::uint64_t> row(words);
    auto toggle = [&](int a) {
      const int v = var[find_root(patch, a)];
      row[static_cast<size_t>(v) / 64] ^= std::uint64_t{1} << (v % 64);
    };
    auto add_row = [&](char value) {
      if (value || std::any_of(row.begin(), row.end(), [](std::uint64_t w) { return w != 0; })) {
        rows.push_back(row);
        rhs.push_back(value);
      }
    };
    for (int e = 0; e < edges; ++e) {
      if (count[e] < 3) continue;
      std::fill(row.begin(), row.end(), 0);
      for (int x = edge_start[e]; x < edge_start[e + 1]; ++x)
        if (!removed[entries[x].second]) toggle(entries[x].second);
      add_row(0);
    }
    for (size_t e = 0; e < chain.size(); ++e) {
      std::fill(row.begin(), row.end(), 0);
      for (int a = 0; a < n; ++a)
        if (!removed[a] && (chain_bits[a] >> e & 1u)) toggle(a);
      add_row(1);
    }
    return solvable_mod2(rows, rhs, vars);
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

  void revive_face(int f) {
    face_alive_[f] = 1;
    for (int v : faces_[f]) vfaces_[v].push_back(f);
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
  int genus_ = -1;                          // of the input when a closed surface, else -1
  int handle_budget_ = -1;                  // 1-cycles that may still be lost (see run)
  // Scratch space of chain_bounds / faces_bound_chain, kept to avoid reallocation.
  std::vector<std::uint64_t> face_seen_;  // stamped marks: 64 bits never wrap
  std::uint64_t seen_stamp_ = 0;
  std::vector<int> face_group_;
  std::vector<std::pair<int, int>> bfs_queue_;
  std::vector<int> side_faces_, group_parent_, group_pending_, group_faces_;
  std::vector<std::pair<std::uint64_t, int>> edge_entries_;
  std::vector<std::uint32_t> local_chain_bits_;
  std::vector<int> loop_tips_;
  std::vector<int> edge_start_, edge_count_, lonely_edges_, local_patch_, local_var_;
  std::vector<std::array<int, 3>> local_face_edges_;
  std::vector<char> local_removed_;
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
