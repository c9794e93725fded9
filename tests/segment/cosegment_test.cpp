#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/segment/cosegment.h>
#include <cosk/segment/evaluate_segmentation.h>
#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>
#include <cosk/synth/synth_family.h>
#include <cosk/mesh/topology.h>

#include <Eigen/Eigenvalues>
#include <oneapi/tbb/global_control.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdio>
#include <random>

using namespace cosk;

namespace {

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ab).norm();
}

/// Hand-made feature transform: every face to the skeleton edge nearest its centroid.
Eigen::VectorXi nearest_edges(const Mesh& mesh, const Skeleton& s) {
  const MatX3d c = face_centroids(mesh);
  Eigen::VectorXi out(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    double best = 1e300;
    for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
      const double d = segment_distance(c.row(f).transpose(), s.nodes.row(s.edges(e, 0)).transpose(),
                                        s.nodes.row(s.edges(e, 1)).transpose());
      if (d < best) {
        best = d;
        out(f) = static_cast<int>(e);
      }
    }
  }
  return out;
}

double arm_angle(int k) { return 2.0 * std::numbers::pi * k / 3.0 + std::numbers::pi / 2.0; }

/// The tripod's co-skeleton: a centre node and 4 edges per arm, arm k labelled k.
CoSkeleton tripod_coskeleton(const Mesh& mesh, double arm_length) {
  CoSkeleton cs;
  const int per_arm = 4;
  cs.skeleton.nodes.resize(1 + 3 * per_arm, 3);
  cs.skeleton.nodes.row(0).setZero();
  cs.skeleton.edges.resize(3 * per_arm, 2);
  cs.edge_label.resize(3 * per_arm);
  for (int k = 0; k < 3; ++k)
    for (int i = 1; i <= per_arm; ++i) {
      const int node = 1 + k * per_arm + (i - 1);
      const double t = arm_length * i / per_arm;
      cs.skeleton.nodes.row(node) << t * std::cos(arm_angle(k)), t * std::sin(arm_angle(k)), 0.0;
      const int e = k * per_arm + (i - 1);
      cs.skeleton.edges.row(e) << (i == 1 ? 0 : node - 1), node;
      cs.edge_label(e) = k;
    }
  cs.skeleton.face_to_edge = nearest_edges(mesh, cs.skeleton);
  return cs;
}

/// Ground truth of the tripod: the arm whose direction is closest to the face centroid's.
Eigen::VectorXi tripod_truth(const Mesh& mesh) {
  const MatX3d c = face_centroids(mesh);
  Eigen::VectorXi truth(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    int best = 0;
    double best_dot = -2;
    for (int k = 0; k < 3; ++k) {
      const double d = c(f, 0) * std::cos(arm_angle(k)) + c(f, 1) * std::sin(arm_angle(k));
      if (d > best_dot) {
        best_dot = d;
        best = k;
      }
    }
    truth(f) = best;
  }
  return truth;
}

}  // namespace

TEST(Cosegment, GivesEachTripodArmItsLabel) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const CoSkeleton cs = tripod_coskeleton(tripod, 1.0);
  const Segmentation seg = cosegment(tripod, cs, 3);
  ASSERT_EQ(seg.face_label.size(), tripod.F.rows());
  const Eigen::VectorXi truth = tripod_truth(tripod);
  const MatX3d c = face_centroids(tripod);
  // Away from the junction every face carries its arm's label (no permutation allowed: the
  // labels come from the co-skeleton).
  int far = 0, right = 0;
  for (Eigen::Index f = 0; f < tripod.F.rows(); ++f) {
    ASSERT_GE(seg.face_label(f), 0);
    ASSERT_LT(seg.face_label(f), 3);
    if (c.row(f).head<2>().norm() < 0.4) continue;
    ++far;
    right += seg.face_label(f) == truth(f) ? 1 : 0;
  }
  EXPECT_EQ(right, far);
  // At the smooth three-way junction the angular "truth" is arbitrary; the cut may hand the
  // junction to one arm. Overall, at least 90 % of the area agrees.
  const double acc =
      segmentation_accuracy({.predicted = seg.face_label, .truth = truth,
                             .face_area = face_areas(tripod)});
  EXPECT_GT(acc, 0.9);
}

TEST(Cosegment, CleansANoisyFeatureTransform) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  CoSkeleton noisy = tripod_coskeleton(tripod, 1.0);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> edge(0, static_cast<int>(noisy.skeleton.edges.rows()) - 1);
  std::bernoulli_distribution flip(0.15);
  for (Eigen::Index f = 0; f < tripod.F.rows(); ++f)
    if (flip(rng)) noisy.skeleton.face_to_edge(f) = edge(rng);
  Eigen::VectorXi raw(tripod.F.rows());
  for (Eigen::Index f = 0; f < tripod.F.rows(); ++f)
    raw(f) = noisy.edge_label(noisy.skeleton.face_to_edge(f));
  const Eigen::VectorXi truth = tripod_truth(tripod);
  const Eigen::VectorXd area = face_areas(tripod);
  const double raw_acc = segmentation_accuracy({.predicted = raw, .truth = truth, .face_area = area});
  const Segmentation seg = cosegment(tripod, noisy, 3, {.own_label_weight = 2.0});
  const double acc =
      segmentation_accuracy({.predicted = seg.face_label, .truth = truth, .face_area = area});
  EXPECT_LT(raw_acc, 0.93);
  EXPECT_GT(acc, 0.97);
}

TEST(Cosegment, CutsAtTheConcaveNeck) {
  // Two spheres blended into a dumbbell along x, with the neck at x = 0. The skeleton changes
  // label at x = 0.25, off the neck; the cut must move to the neck, where it is cheap.
  const double r = 0.5;
  const Mesh dumbbell = polygonize(
      [&](const Vec3& p) {
        return implicit::smooth_union(implicit::sphere(p, Vec3(-0.45, 0, 0), r),
                                      implicit::sphere(p, Vec3(0.45, 0, 0), r), 0.1);
      },
      Eigen::AlignedBox3d(Vec3(-1.1, -0.6, -0.6), Vec3(1.1, 0.6, 0.6)), {.cell_size = 0.05});
  CoSkeleton cs;
  cs.skeleton.nodes.resize(3, 3);
  cs.skeleton.nodes << -0.8, 0, 0, 0.25, 0, 0, 0.8, 0, 0;
  cs.skeleton.edges.resize(2, 2);
  cs.skeleton.edges << 0, 1, 1, 2;
  cs.edge_label.resize(2);
  cs.edge_label << 0, 1;
  cs.skeleton.face_to_edge = nearest_edges(dumbbell, cs.skeleton);
  const MatX3d c = face_centroids(dumbbell);
  const Eigen::VectorXd area = face_areas(dumbbell);
  const auto wrong_fraction = [&](const Eigen::VectorXi& label) {
    double wrong = 0;
    for (Eigen::Index f = 0; f < dumbbell.F.rows(); ++f)
      wrong += label(f) == (c(f, 0) < 0 ? 0 : 1) ? 0 : area(f);
    return wrong / area.sum();
  };
  Eigen::VectorXi raw(dumbbell.F.rows());
  for (Eigen::Index f = 0; f < raw.size(); ++f) raw(f) = cs.edge_label(cs.skeleton.face_to_edge(f));
  // Faces between the neck and x = 0.25 are labelled 0 by the skeleton: more than 5 % of the
  // area. After the cut, less than 3 % disagrees with the neck.
  EXPECT_GT(wrong_fraction(raw), 0.05);
  const Segmentation seg = cosegment(dumbbell, cs, 2);
  EXPECT_LT(wrong_fraction(seg.face_label), 0.03);
}

TEST(Cosegment, NeverUsesLabelsAbsentFromTheCoSkeleton) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.08);
  CoSkeleton cs = tripod_coskeleton(tripod, 1.0);
  for (Eigen::Index e = 0; e < cs.edge_label.size(); ++e) cs.edge_label(e) = cs.edge_label(e) == 1 ? 4 : cs.edge_label(e);
  const Segmentation seg = cosegment(tripod, cs, 5);
  for (Eigen::Index f = 0; f < seg.face_label.size(); ++f)
    EXPECT_TRUE(seg.face_label(f) == 0 || seg.face_label(f) == 2 || seg.face_label(f) == 4);
  EXPECT_GT((seg.face_label.array() == 4).count(), tripod.F.rows() / 5);
}

TEST(Cosegment, IsDeterministic) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.08);
  const CoSkeleton cs = tripod_coskeleton(tripod, 1.0);
  EXPECT_EQ(cosegment(tripod, cs, 3).face_label, cosegment(tripod, cs, 3).face_label);
}

TEST(Cosegment, RejectsInconsistentInput) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.1);
  const CoSkeleton good = tripod_coskeleton(tripod, 1.0);
  CoSkeleton bad = good;
  bad.skeleton.face_to_edge.resize(3);
  EXPECT_THROW(cosegment(tripod, bad, 3), InvalidInput);
  bad = good;
  bad.edge_label(0) = 3;
  EXPECT_THROW(cosegment(tripod, bad, 3), InvalidInput);
  bad = good;
  bad.skeleton.face_to_edge(0) = 99;
  EXPECT_THROW(cosegment(tripod, bad, 3), InvalidInput);
  EXPECT_THROW(cosegment(tripod, good, 0), InvalidInput);
  EXPECT_THROW(cosegment(Mesh{}, good, 3), InvalidInput);
  EXPECT_THROW(cosegment(tripod, good, 3, {.smoothness = -1}), InvalidInput);
}

namespace {

/// A coarse co-skeleton of a labelled shape: one segment along the principal axis of every
/// connected same-label patch (its end points at the extreme projections of the patch's face
/// centroids), labelled with the patch's label; faces go to the nearest segment.
CoSkeleton part_axis_coskeleton(const Mesh& mesh, const Eigen::VectorXi& label) {
  const auto adjacent = face_adjacency(mesh);
  const MatX3d c = face_centroids(mesh);
  const Eigen::Index nf = mesh.F.rows();
  Eigen::VectorXi patch = Eigen::VectorXi::Constant(nf, -1);
  std::vector<std::vector<int>> patches;
  for (Eigen::Index seed = 0; seed < nf; ++seed) {
    if (patch(seed) >= 0) continue;
    patches.emplace_back();
    std::vector<int> stack = {static_cast<int>(seed)};
    patch(seed) = static_cast<int>(patches.size()) - 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      patches.back().push_back(f);
      for (int g : adjacent[static_cast<size_t>(f)])
        if (patch(g) < 0 && label(g) == label(f)) {
          patch(g) = patch(f);
          stack.push_back(g);
        }
    }
  }
  CoSkeleton cs;
  std::vector<Vec3> nodes;
  std::vector<int> labels;
  for (const auto& faces : patches) {
    if (faces.size() < 20) continue;  // slivers
    Vec3 mean = Vec3::Zero();
    for (int f : faces) mean += c.row(f).transpose();
    mean /= static_cast<double>(faces.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int f : faces) cov += (c.row(f).transpose() - mean) * (c.row(f) - mean.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Vec3 axis = eig.eigenvectors().col(2);
    double lo = 1e300, hi = -1e300;
    for (int f : faces) {
      const double t = (c.row(f).transpose() - mean).dot(axis);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    nodes.push_back(mean + 0.8 * lo * axis);
    nodes.push_back(mean + 0.8 * hi * axis);
    labels.push_back(label(faces.front()));
  }
  const auto ne = static_cast<Eigen::Index>(labels.size());
  cs.skeleton.nodes.resize(2 * ne, 3);
  cs.skeleton.edges.resize(ne, 2);
  cs.edge_label.resize(ne);
  for (Eigen::Index e = 0; e < ne; ++e) {
    cs.skeleton.nodes.row(2 * e) = nodes[static_cast<size_t>(2 * e)].transpose();
    cs.skeleton.nodes.row(2 * e + 1) = nodes[static_cast<size_t>(2 * e + 1)].transpose();
    cs.skeleton.edges.row(e) << static_cast<int>(2 * e), static_cast<int>(2 * e + 1);
    cs.edge_label(e) = labels[static_cast<size_t>(e)];
  }
  cs.skeleton.face_to_edge = nearest_edges(mesh, cs.skeleton);
  return cs;
}

}  // namespace

TEST(Cosegment, RecoversSyntheticFamilyPartsFromCoarsePartAxes) {
  for (const SynthFamily family : {SynthFamily::quadruped, SynthFamily::humanoid}) {
    const std::vector<SynthShape> shapes = synth_family({.family = family, .count = 2, .seed = 5});
    for (const SynthShape& s : shapes) {
      const CoSkeleton cs = part_axis_coskeleton(s.mesh, s.face_label);
      const int parts = static_cast<int>(s.part_names.size());
      const Eigen::VectorXd area = face_areas(s.mesh);
      Eigen::VectorXi raw(s.mesh.F.rows());
      for (Eigen::Index f = 0; f < raw.size(); ++f) raw(f) = cs.edge_label(cs.skeleton.face_to_edge(f));
      const Segmentation seg = cosegment(s.mesh, cs, parts, {.name = s.name});
      // Labels come from the co-skeleton, so no matching: count exact agreement.
      double raw_ok = 0, ok = 0;
      for (Eigen::Index f = 0; f < raw.size(); ++f) {
        raw_ok += raw(f) == s.face_label(f) ? area(f) : 0.0;
        ok += seg.face_label(f) == s.face_label(f) ? area(f) : 0.0;
      }
      std::printf("%s: nearest-axis %.3f  cosegment %.3f\n", s.name.c_str(), raw_ok / area.sum(),
                  ok / area.sum());
      // The graph cut moves the crude nearest-axis boundaries to the creases between parts.
      EXPECT_GT(ok / area.sum(), 0.92) << s.name;
      EXPECT_GT(ok, raw_ok + 0.02 * area.sum()) << s.name;
    }
  }
}

TEST(Cosegment, IsIndependentOfTheThreadCount) {
  const std::vector<SynthShape> shapes =
      synth_family({.family = SynthFamily::quadruped, .count = 1, .seed = 9});
  const CoSkeleton cs = part_axis_coskeleton(shapes[0].mesh, shapes[0].face_label);
  const int parts = static_cast<int>(shapes[0].part_names.size());
  Eigen::VectorXi one, two;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = cosegment(shapes[0].mesh, cs, parts).face_label;
  }
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = cosegment(shapes[0].mesh, cs, parts).face_label;
  }
  EXPECT_EQ(one, two);
}
