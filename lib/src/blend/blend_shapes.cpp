#include <cosk/blend/blend_shapes.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/segment/match_labels.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>

namespace cosk {
namespace {

/// A connected piece of a part: its skeleton edges, placement frame and faces.
struct Piece {
  std::vector<int> edges;
  Vec3 attach = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // unit
  double extent = 1.0;
  std::vector<int> faces;
};

int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x) {
    parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    x = parent[static_cast<size_t>(x)];
  }
  return x;
}

void check_member(const BlendSource& s) {
  const Skeleton& k = s.coskeleton.skeleton;
  const std::string ctx = s.name.empty() ? std::string("blend_shapes") : s.name;
  if (s.mesh.F.rows() == 0) throw InvalidInput(with_context(ctx, "mesh has no faces"));
  if (s.mesh.F.minCoeff() < 0 || s.mesh.F.maxCoeff() >= s.mesh.V.rows())
    throw InvalidInput(with_context(ctx, "face index out of range"));
  if (s.face_label.size() != s.mesh.F.rows())
    throw InvalidInput(with_context(ctx, std::to_string(s.face_label.size()) +
                                             " face labels for " +
                                             std::to_string(s.mesh.F.rows()) + " faces"));
  if (s.face_label.minCoeff() < 0) throw InvalidInput(with_context(ctx, "negative face label"));
  if (k.edges.rows() == 0) throw InvalidInput(with_context(ctx, "co-skeleton has no edges"));
  if (k.edges.minCoeff() < 0 || k.edges.maxCoeff() >= k.nodes.rows())
    throw InvalidInput(with_context(ctx, "skeleton edge refers to a missing node"));
  if (s.coskeleton.edge_label.size() != k.edges.rows())
    throw InvalidInput(with_context(ctx, "edge_label size differs from the edge count"));
  if (s.coskeleton.edge_label.minCoeff() < 0)
    throw InvalidInput(with_context(ctx, "negative edge label"));
  if (!s.mesh.V.allFinite() || !k.nodes.allFinite())
    throw InvalidInput(with_context(ctx, "non-finite vertex or node position"));
}

bool has_label(const BlendSource& s, int label) {
  return (s.coskeleton.edge_label.array() == label).any() && (s.face_label.array() == label).any();
}

/// The pieces of part `label` of a shape, ordered by their lowest edge.
std::vector<Piece> pieces_of(const BlendSource& s, int label) {
  const Skeleton& k = s.coskeleton.skeleton;
  const auto ne = static_cast<int>(k.edges.rows());
  const auto nn = static_cast<int>(k.nodes.rows());
  std::vector<int> parent(static_cast<size_t>(nn));
  std::iota(parent.begin(), parent.end(), 0);
  for (int e = 0; e < ne; ++e)
    if (s.coskeleton.edge_label(e) == label) {
      const int a = find_root(parent, k.edges(e, 0)), b = find_root(parent, k.edges(e, 1));
      if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
  std::vector<Piece> pieces;
  std::vector<int> piece_of_root(static_cast<size_t>(nn), -1);
  for (int e = 0; e < ne; ++e) {
    if (s.coskeleton.edge_label(e) != label) continue;
    const int root = find_root(parent, k.edges(e, 0));
    int& p = piece_of_root[static_cast<size_t>(root)];
    if (p < 0) {
      p = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    pieces[static_cast<size_t>(p)].edges.push_back(e);
  }

  // Nodes touching other labels, and the centroid of the other labels' nodes.
  std::vector<bool> touches_other(static_cast<size_t>(nn), false);
  Vec3 other_centre = Vec3::Zero();
  int other_count = 0;
  for (int e = 0; e < ne; ++e)
    if (s.coskeleton.edge_label(e) != label)
      for (int c = 0; c < 2; ++c) {
        touches_other[static_cast<size_t>(k.edges(e, c))] = true;
        other_centre += k.nodes.row(k.edges(e, c)).transpose();
        ++other_count;
      }
  if (other_count > 0) other_centre /= other_count;

  for (Piece& piece : pieces) {
    std::set<int> nodes;
    Vec3 centroid = Vec3::Zero();
    double length = 0.0;
    for (int e : piece.edges) {
      const Vec3 a = k.nodes.row(k.edges(e, 0)).transpose(), b = k.nodes.row(k.edges(e, 1)).transpose();
      nodes.insert(k.edges(e, 0));
      nodes.insert(k.edges(e, 1));
      centroid += (a - b).norm() * 0.5 * (a + b);
      length += (a - b).norm();
    }
    if (length > 0) {
      centroid /= length;
    } else {
      centroid.setZero();
      for (int n : nodes) centroid += k.nodes.row(n).transpose();
      centroid /= static_cast<double>(nodes.size());
    }
    int attached = 0;
    Vec3 attach = Vec3::Zero();
    for (int n : nodes)
      if (touches_other[static_cast<size_t>(n)]) {
        attach += k.nodes.row(n).transpose();
        ++attached;
      }
    if (attached > 0) {
      attach /= attached;
    } else if (other_count > 0) {
      double best = std::numeric_limits<double>::infinity();
      for (int n : nodes) {
        const double d = (k.nodes.row(n).transpose() - other_centre).norm();
        if (d < best) {
          best = d;
          attach = k.nodes.row(n).transpose();
        }
      }
    } else {
      attach = centroid;
    }
    piece.attach = attach;
    double extent = 0.0;
    Vec3 farthest = attach;
    for (int n : nodes) {
      const double d = (k.nodes.row(n).transpose() - attach).norm();
      if (d > extent) {
        extent = d;
        farthest = k.nodes.row(n).transpose();
      }
    }
    piece.extent = extent > 0 ? extent : 1.0;
    Vec3 dir = centroid - attach;
    if (dir.norm() < 1e-9 * piece.extent) dir = farthest - attach;
    piece.direction = dir.norm() > 0 ? Vec3(dir.normalized()) : Vec3(Vec3::UnitX());
  }

  // Faces of the part go to the piece with the nearest edge.
  const MatX3d centroid = face_centroids(s.mesh);
  for (Eigen::Index f = 0; f < s.mesh.F.rows(); ++f) {
    if (s.face_label(f) != label || pieces.empty()) continue;
    const Vec3 c = centroid.row(f).transpose();
    double best = std::numeric_limits<double>::infinity();
    size_t best_piece = 0;
    for (size_t p = 0; p < pieces.size(); ++p)
      for (int e : pieces[p].edges) {
        const double d = std::sqrt(point_segment_distance2(c, k.nodes.row(k.edges(e, 0)).transpose(),
                                                k.nodes.row(k.edges(e, 1)).transpose()));
        if (d < best) {
          best = d;
          best_piece = p;
        }
      }
    pieces[best_piece].faces.push_back(static_cast<int>(f));
  }
  return pieces;
}

/// Appends the faces `faces` of `mesh`, each vertex mapped by `place`, to `out`.
template <class Place>
void append_faces(const Mesh& mesh, const std::vector<int>& faces, const Place& place,
                  std::vector<Vec3>& vertices, std::vector<Eigen::Vector3i>& triangles) {
  std::vector<int> index(static_cast<size_t>(mesh.V.rows()), -1);
  for (int f : faces) {
    Eigen::Vector3i t;
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      int& slot = index[static_cast<size_t>(v)];
      if (slot < 0) {
        slot = static_cast<int>(vertices.size());
        vertices.push_back(place(Vec3(mesh.V.row(v).transpose())));
      }
      t(c) = slot;
    }
    triangles.push_back(t);
  }
}

std::uint64_t draw(std::mt19937_64& rng, std::uint64_t n) { return rng() % n; }

}  // namespace

BlendResult blend_shapes(const std::vector<BlendSource>& family, const BlendParams& params) {
  const auto n = static_cast<int>(family.size());
  if (n < 2) throw InvalidInput("blend_shapes: need at least two shapes, got " + std::to_string(n));
  for (const BlendSource& s : family) check_member(s);
  if (params.base < -1 || params.base >= n)
    throw InvalidInput("blend_shapes: base " + std::to_string(params.base) + " outside [0, " +
                       std::to_string(n) + ")");

  std::mt19937_64 rng(params.seed);
  BlendResult result;
  result.base = params.base >= 0 ? params.base : static_cast<int>(draw(rng, static_cast<std::uint64_t>(n)));
  const BlendSource& base = family[static_cast<size_t>(result.base)];
  result.base_name = base.name;

  // Labels of the base, and those another member can supply.
  std::set<int> base_labels;
  for (Eigen::Index e = 0; e < base.coskeleton.edge_label.size(); ++e)
    if (has_label(base, base.coskeleton.edge_label(e))) base_labels.insert(base.coskeleton.edge_label(e));
  const auto donors_of = [&](int label) {
    std::vector<int> donors;
    for (int i = 0; i < n; ++i)
      if (i != result.base && has_label(family[static_cast<size_t>(i)], label)) donors.push_back(i);
    return donors;
  };
  std::vector<int> labels = params.labels;
  if (labels.empty()) {
    if (params.replace_parts < 1 || params.replace_parts + 1 > static_cast<int>(base_labels.size()))
      throw InvalidInput(with_context(base.name, "blend_shapes: cannot replace " +
                                                     std::to_string(params.replace_parts) +
                                                     " of " + std::to_string(base_labels.size()) +
                                                     " parts and keep one"));
    std::vector<int> candidates;
    for (int l : base_labels)
      if (!donors_of(l).empty()) candidates.push_back(l);
    for (size_t i = candidates.size(); i > 1; --i)
      std::swap(candidates[i - 1], candidates[draw(rng, i)]);
    if (static_cast<int>(candidates.size()) < params.replace_parts)
      throw InvalidInput(with_context(base.name, "blend_shapes: only " +
                                                     std::to_string(candidates.size()) +
                                                     " parts have a donor"));
    labels.assign(candidates.begin(), candidates.begin() + params.replace_parts);
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  for (int l : labels) {
    if (!base_labels.count(l))
      throw InvalidInput(with_context(base.name, "blend_shapes: base has no part " + std::to_string(l)));
    if (donors_of(l).empty())
      throw InvalidInput(with_context(base.name, "blend_shapes: no other shape has part " +
                                                     std::to_string(l)));
  }
  result.replaced_labels = labels;

  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> face_label, face_source;
  {
    std::vector<int> kept;
    for (Eigen::Index f = 0; f < base.mesh.F.rows(); ++f)
      if (!std::binary_search(labels.begin(), labels.end(), base.face_label(f)))
        kept.push_back(static_cast<int>(f));
    append_faces(base.mesh, kept, [](const Vec3& p) { return p; }, vertices, triangles);
    for (int f : kept) {
      face_label.push_back(base.face_label(f));
      face_source.push_back(result.base);
    }
  }

  for (int label : labels) {
    const std::vector<int> donors = donors_of(label);
    const int donor = donors[draw(rng, donors.size())];
    const BlendSource& d = family[static_cast<size_t>(donor)];
    const std::vector<Piece> to_replace = pieces_of(base, label);
    const std::vector<Piece> supply = pieces_of(d, label);
    Eigen::MatrixXd cosine(static_cast<Eigen::Index>(to_replace.size()),
                           static_cast<Eigen::Index>(supply.size()));
    for (size_t b = 0; b < to_replace.size(); ++b)
      for (size_t s = 0; s < supply.size(); ++s)
        cosine(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(s)) =
            to_replace[b].direction.dot(supply[s].direction);
    const LabelMatching matching = match_labels(cosine);
    for (size_t b = 0; b < to_replace.size(); ++b) {
      int s = matching.row_to_col[b];
      if (s < 0) cosine.row(static_cast<Eigen::Index>(b)).maxCoeff(&s);
      const Piece& target = to_replace[b];
      const Piece& source = supply[static_cast<size_t>(s)];
      BlendedPart part;
      part.label = label;
      part.donor = donor;
      part.donor_name = d.name;
      part.donor_component = s;
      part.base_component = static_cast<int>(b);
      part.scale = target.extent / source.extent;
      const Eigen::Matrix3d rotation =
          Eigen::Quaterniond::FromTwoVectors(source.direction, target.direction).toRotationMatrix();
      Eigen::Affine3d t = Eigen::Translation3d(target.attach) * Eigen::Scaling(part.scale) *
                          Eigen::Affine3d(rotation) * Eigen::Translation3d(-source.attach);
      part.transform = t.matrix();
      part.faces = static_cast<int>(source.faces.size());
      append_faces(d.mesh, source.faces, [&](const Vec3& p) { return Vec3(t * p); }, vertices,
                   triangles);
      for (size_t k = 0; k < source.faces.size(); ++k) {
        face_label.push_back(label);
        face_source.push_back(donor);
      }
      result.parts.push_back(part);
    }
  }

  result.mesh.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t v = 0; v < vertices.size(); ++v)
    result.mesh.V.row(static_cast<Eigen::Index>(v)) = vertices[v].transpose();
  result.mesh.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
    result.mesh.F.row(static_cast<Eigen::Index>(f)) = triangles[f].transpose();
  result.face_label = Eigen::Map<const Eigen::VectorXi>(face_label.data(),
                                                        static_cast<Eigen::Index>(face_label.size()));
  result.face_source = Eigen::Map<const Eigen::VectorXi>(
      face_source.data(), static_cast<Eigen::Index>(face_source.size()));
  return result;
}

}  // namespace cosk
