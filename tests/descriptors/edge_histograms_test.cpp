#include <cosk/core/errors.h>
#include <cosk/descriptors/edge_histograms.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

using namespace cosk;

namespace {
// Capsule with a hand-made 3-edge "skeleton": faces split by x into two edges, edge 2 unused.
struct Fixture {
  Mesh mesh = make_capsule(1.0, 0.3, 0.08);
  Skeleton skeleton;
  FaceDescriptors descriptors;
  Fixture() {
    skeleton.nodes.resize(4, 3);
    skeleton.nodes << -1, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0;
    skeleton.edges.resize(3, 2);
    skeleton.edges << 0, 1, 1, 2, 2, 3;
    const MatX3d c = face_centroids(mesh);
    skeleton.face_to_edge.resize(mesh.F.rows());
    descriptors.values.resize(mesh.F.rows(), descriptor_count);
    const double xmax = c.col(0).cwiseAbs().maxCoeff();
    for (Eigen::Index f = 0; f < c.rows(); ++f) {
      skeleton.face_to_edge(f) = c(f, 0) < 0 ? 0 : 1;
      const double u = 0.5 + 0.5 * c(f, 0) / xmax;  // in [0, 1]
      descriptors.values.row(f) << u, 1.0 - u, 0.25, 1.0, 0.0;
    }
  }
};
}  // namespace

TEST(EdgeHistograms, EveryBlockSumsToOneAndEmptyEdgesAreFlagged) {
  const Fixture fx;
  const EdgeHistograms h = edge_histograms(fx.mesh, fx.skeleton, fx.descriptors);
  ASSERT_EQ(h.bins, 50);
  ASSERT_EQ(h.H.rows(), 3);
  ASSERT_EQ(h.H.cols(), 5 * 50);
  EXPECT_EQ(h.empty, (std::vector<bool>{false, false, true}));
  for (int e = 0; e < 2; ++e)
    for (int k = 0; k < descriptor_count; ++k)
      EXPECT_NEAR(h.H.block(e, k * 50, 1, 50).sum(), 1.0, 1e-12);
  EXPECT_EQ(h.H.row(2).cwiseAbs().sum(), 0.0);
  EXPECT_GE(h.H.minCoeff(), 0.0);
}

// What the clustering's automatic covariate looks at: the skeleton's loops.
TEST(EdgeHistograms, CountTheSkeletonsCycles) {
  Fixture fx;
  EXPECT_EQ(edge_histograms(fx.mesh, fx.skeleton, fx.descriptors).skeleton_cycles, 0);  // a path
  fx.skeleton.edges.conservativeResize(4, 2);
  fx.skeleton.edges.row(3) << 3, 0;  // close it into a loop
  EXPECT_EQ(edge_histograms(fx.mesh, fx.skeleton, fx.descriptors).skeleton_cycles, 1);
}

TEST(EdgeHistograms, ValuesLandInTheirBinsAndOneInTheLast) {
  const Fixture fx;
  const EdgeHistograms h = edge_histograms(fx.mesh, fx.skeleton, fx.descriptors, {.bins = 20});
  // sc = 0.25 everywhere: bin 5; agd = 1: last bin; gb = 0: first bin.
  for (int e = 0; e < 2; ++e) {
    EXPECT_NEAR(h.H(e, 2 * 20 + 5), 1.0, 1e-12);
    EXPECT_NEAR(h.H(e, 3 * 20 + 19), 1.0, 1e-12);
    EXPECT_NEAR(h.H(e, 4 * 20 + 0), 1.0, 1e-12);
  }
  // sdf = position along x: edge 0 (x < 0) only in the lower half of the bins.
  EXPECT_NEAR(h.H.block(0, 0, 1, 10).sum(), 1.0, 1e-12);
  EXPECT_NEAR(h.H.block(1, 10, 1, 10).sum(), 1.0, 1e-12);
}

TEST(EdgeHistograms, WeightsFacesByArea) {
  Fixture fx;
  const Eigen::VectorXd area = face_areas(fx.mesh);
  // Give faces of edge 0 sdf 0.1 or 0.9 by parity: the histogram holds their area shares.
  double low = 0, total = 0;
  for (Eigen::Index f = 0; f < fx.mesh.F.rows(); ++f)
    if (fx.skeleton.face_to_edge(f) == 0) {
      fx.descriptors.values(f, 0) = f % 2 ? 0.1 : 0.9;
      total += area(f);
      if (f % 2) low += area(f);
    }
  const EdgeHistograms h = edge_histograms(fx.mesh, fx.skeleton, fx.descriptors, {.bins = 10});
  EXPECT_NEAR(h.H(0, 1), low / total, 1e-12);
  EXPECT_NEAR(h.H(0, 9), 1.0 - low / total, 1e-12);
}

TEST(EdgeHistograms, BadInputThrowsInvalidInput) {
  Fixture fx;
  Skeleton unmapped = fx.skeleton;
  unmapped.face_to_edge.resize(0);
  EXPECT_THROW(edge_histograms(fx.mesh, unmapped, fx.descriptors), InvalidInput);
  Skeleton wrong = fx.skeleton;
  wrong.face_to_edge(0) = 7;
  EXPECT_THROW(edge_histograms(fx.mesh, wrong, fx.descriptors), InvalidInput);
  FaceDescriptors out_of_range = fx.descriptors;
  out_of_range.values(3, 1) = 1.5;
  EXPECT_THROW(edge_histograms(fx.mesh, fx.skeleton, out_of_range), InvalidInput);
  out_of_range.values(3, 1) = std::nan("");
  EXPECT_THROW(edge_histograms(fx.mesh, fx.skeleton, out_of_range), InvalidInput);
  EXPECT_THROW(edge_histograms(fx.mesh, fx.skeleton, fx.descriptors, {.bins = 0}), InvalidInput);
}

TEST(EdgeHistograms, BranchContextMixesInTheWholeBranchHistogram) {
  // Edges 0 and 1 of the fixture are one branch (node 1 has degree 2): with full context both
  // carry the histogram of all faces; with half, the mean of their own and that one.
  const Fixture fx;
  const EdgeHistograms own = edge_histograms(fx.mesh, fx.skeleton, fx.descriptors);
  const EdgeHistograms full =
      edge_histograms(fx.mesh, fx.skeleton, fx.descriptors, {.branch_context = 1.0});
  const EdgeHistograms half =
      edge_histograms(fx.mesh, fx.skeleton, fx.descriptors, {.branch_context = 0.5});
  EXPECT_LT((full.H.row(0) - full.H.row(1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((own.H.row(0) - own.H.row(1)).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((half.H.row(0) - 0.5 * (own.H.row(0) + full.H.row(0))).cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k < descriptor_count; ++k)
    EXPECT_NEAR(half.H.block(0, k * 50, 1, 50).sum(), 1.0, 1e-12);
  EXPECT_EQ(full.empty, own.empty);
  EXPECT_TRUE(full.H.row(2).isZero());
  EXPECT_THROW(edge_histograms(fx.mesh, fx.skeleton, fx.descriptors, {.branch_context = 1.5}),
               InvalidInput);
}
