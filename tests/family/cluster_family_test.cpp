#include <cosk/core/errors.h>
#include <cosk/family/cluster_family.h>

#include "family/planted_histograms.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <set>

using namespace cosk;

namespace {

double family_purity(const FamilyClustering& fc, const test::PlantedFamily& fam, int parts) {
  std::vector<int> pred, truth;
  for (size_t s = 0; s < fam.shapes.size(); ++s)
    for (Eigen::Index e = 0; e < fc.edge_labels[s].size(); ++e) {
      pred.push_back(fc.edge_labels[s](e));
      truth.push_back(fam.truth[s][static_cast<size_t>(e)]);
    }
  return test::purity(pred, truth, fc.parts, parts);
}

}  // namespace

TEST(ClusterFamily, PlantedPartsAreRecoveredWithHighPurity) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 12, .edges_per_shape = 50, .parts = 4, .jitter = 0.04, .noise_descriptor = 1});
  // planted histograms are well separated: Eq. 1's linear kernel (see aasc_test.cpp)
  const FamilyClustering fc =
      cluster_family(fam.shapes, {.parts = 4, .kernel = AffinityKernel::paper_linear});
  EXPECT_EQ(fc.parts, 4);
  EXPECT_FALSE(fc.parts_suggested);
  ASSERT_EQ(fc.edge_labels.size(), fam.shapes.size());
  EXPECT_GE(family_purity(fc, fam, 4), 0.9);
  EXPECT_EQ(fc.embedding.rows(), 12 * 50);
  EXPECT_EQ(fc.embedding.cols(), 4);
  for (const auto& l : fc.edge_labels) {
    EXPECT_GE(l.minCoeff(), 0);
    EXPECT_LT(l.maxCoeff(), 4);
  }
}

TEST(ClusterFamily, EmptyEdgesAreLabelledMinusOne) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 6, .edges_per_shape = 40, .parts = 3, .empty_fraction = 0.1});
  const FamilyClustering fc = cluster_family(fam.shapes, {.parts = 3});
  int empties = 0;
  for (size_t s = 0; s < fam.shapes.size(); ++s)
    for (Eigen::Index e = 0; e < fc.edge_labels[s].size(); ++e) {
      const bool empty = fam.shapes[s].empty[static_cast<size_t>(e)];
      empties += empty ? 1 : 0;
      EXPECT_EQ(fc.edge_labels[s](e) == -1, empty);
    }
  EXPECT_GT(empties, 0);
  EXPECT_GE(family_purity(fc, fam, 3), 0.9);
}

TEST(ClusterFamily, SuggestsThePlantedNumberOfPartsFromTheEigengap) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 8, .edges_per_shape = 50, .parts = 5});
  const FamilyClustering fc = cluster_family(fam.shapes, {.kernel = AffinityKernel::paper_linear});
  EXPECT_TRUE(fc.parts_suggested);
  EXPECT_EQ(fc.parts, 5);
  EXPECT_GE(family_purity(fc, fam, 5), 0.9);
}

TEST(ClusterFamily, IdenticalAcrossRunsAndThreadCounts) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 8, .edges_per_shape = 40, .parts = 4, .jitter = 0.06, .noise_descriptor = 3});
  for (const int dense_max_rows : {3000, 0}) {  // dense and kNN-sparse affinities
    FamilyClustering one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = cluster_family(fam.shapes, {.parts = 4, .dense_max_rows = dense_max_rows});
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = cluster_family(fam.shapes, {.parts = 4, .dense_max_rows = dense_max_rows});
    }
    EXPECT_EQ(one.alpha, two.alpha);
    EXPECT_EQ(one.edge_labels, two.edge_labels);
    EXPECT_EQ(one.embedding, two.embedding);
  }
}

TEST(ClusterFamily, RejectsInconsistentInput) {
  test::PlantedFamily fam = test::make_planted_family({.shapes = 3, .edges_per_shape = 10});
  EXPECT_THROW(cluster_family({}), InvalidInput);
  EXPECT_THROW(cluster_family(fam.shapes, {.parts = 31}), InvalidInput);
  fam.shapes[1].empty.pop_back();
  EXPECT_THROW(cluster_family(fam.shapes, {.parts = 3}), InvalidInput);
  fam = test::make_planted_family({.shapes = 3, .edges_per_shape = 10});
  fam.shapes[2].bins = 40;
  EXPECT_THROW(cluster_family(fam.shapes, {.parts = 3}), InvalidInput);
}

TEST(ClusterFamily, KnnSparsifiedAffinitiesRecoverThePartsToo) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 12, .edges_per_shape = 50, .parts = 4, .jitter = 0.04, .noise_descriptor = 1});
  const FamilyClustering dense =
      cluster_family(fam.shapes, {.parts = 4, .kernel = AffinityKernel::paper_linear});
  const FamilyClustering sparse = cluster_family(
      fam.shapes,
      {.parts = 4, .dense_max_rows = 0, .neighbours = 30, .kernel = AffinityKernel::paper_linear});
  EXPECT_GE(family_purity(sparse, fam, 4), 0.9);
  // both partitions agree up to renaming on almost every edge
  std::vector<int> a, b;
  for (size_t s = 0; s < fam.shapes.size(); ++s)
    for (Eigen::Index e = 0; e < dense.edge_labels[s].size(); ++e) {
      a.push_back(dense.edge_labels[s](e));
      b.push_back(sparse.edge_labels[s](e));
    }
  EXPECT_GE(test::purity(a, b, 4, 4), 0.95);
}

TEST(ClusterFamily, OverClusteringMergesBackToCPartsWithEveryLinkage) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 8, .edges_per_shape = 40, .parts = 3, .jitter = 0.04, .noise_descriptor = 1});
  for (MergeLinkage linkage : {MergeLinkage::average, MergeLinkage::normalised, MergeLinkage::single}) {
    const FamilyClustering fc = cluster_family(
        fam.shapes,
        {.parts = 3, .kernel = AffinityKernel::paper_linear, .overcluster = 2.0, .linkage = linkage});
    EXPECT_EQ(fc.parts, 3);
    std::set<int> used;
    for (const auto& l : fc.edge_labels)
      for (Eigen::Index e = 0; e < l.size(); ++e) used.insert(l(e));
    EXPECT_EQ(used, (std::set<int>{0, 1, 2}));
    EXPECT_GE(family_purity(fc, fam, 3), 0.9) << static_cast<int>(linkage);
    EXPECT_EQ(fc.embedding.cols(), 3);
  }
  const FamilyClustering sparse = cluster_family(  // kNN-sparse affinities merge the same way
      fam.shapes, {.parts = 3, .dense_max_rows = 0, .kernel = AffinityKernel::paper_linear,
                   .overcluster = 2.0, .linkage = MergeLinkage::single});
  EXPECT_GE(family_purity(sparse, fam, 3), 0.9);
}

// The tip-distance covariate needs the histograms' tip distances (`edge_histograms` fills them;
// hand-made histograms may not have them): a clear error, not a silent plain refinement.
TEST(ClusterFamily, TipDistanceCovariateNeedsTipDistances) {
  test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 4, .edges_per_shape = 30, .parts = 3, .empty_fraction = 0.1});
  const ClusterParams tip{.parts = 3, .refine_covariate = RefineCovariate::tip_distance};
  EXPECT_THROW(cluster_family(fam.shapes, tip), InvalidInput);
  // edges without faces take no part: their (here non-finite) tip distance is never read
  for (EdgeHistograms& h : fam.shapes) {
    h.tip_distance = Eigen::VectorXd::LinSpaced(h.H.rows(), 0.0, 1.0);
    for (Eigen::Index e = 0; e < h.H.rows(); ++e)
      if (h.empty[static_cast<size_t>(e)]) h.tip_distance(e) = std::nan("");
  }
  const FamilyClustering fc = cluster_family(fam.shapes, tip);
  EXPECT_EQ(fc.parts, 3);
  EXPECT_TRUE(fc.tip_covariate);
  EXPECT_GE(family_purity(fc, fam, 3), 0.9);
}

// The default covariate is automatic: the tip distance for families of tree skeletons (up to a
// quarter of them with a loop), plain Gaussians when loops are common (chair frames), when a
// skeleton's cycle count is unknown, or when some histograms carry no tip distances (hand-made
// ones), and never an error for the latter.
TEST(ClusterFamily, AutomaticCovariateFollowsTheSkeletonsLoops) {
  test::PlantedFamily fam = test::make_planted_family({.shapes = 8, .edges_per_shape = 30, .parts = 3});
  const ClusterParams automatic{.parts = 3};
  ClusterParams tip = automatic, plain = automatic;
  tip.refine_covariate = RefineCovariate::tip_distance;
  plain.refine_covariate = RefineCovariate::none;
  ASSERT_EQ(automatic.refine_covariate, RefineCovariate::automatic);
  EXPECT_FALSE(cluster_family(fam.shapes, automatic).tip_covariate);  // no tip distances
  for (EdgeHistograms& h : fam.shapes) {
    // a trend along the tip distance that differs by part, so the two models can disagree
    h.tip_distance = Eigen::VectorXd::LinSpaced(h.H.rows(), 0.0, 1.0);
    h.skeleton_cycles = 0;
  }
  fam.shapes[3].tip_distance.resize(0);
  EXPECT_FALSE(cluster_family(fam.shapes, automatic).tip_covariate);  // one shape without them
  fam.shapes[3].tip_distance = Eigen::VectorXd::LinSpaced(fam.shapes[3].H.rows(), 0.0, 1.0);
  const FamilyClustering trees = cluster_family(fam.shapes, automatic);
  EXPECT_TRUE(trees.tip_covariate);
  EXPECT_EQ(trees.edge_labels, cluster_family(fam.shapes, tip).edge_labels);
  fam.shapes[0].skeleton_cycles = fam.shapes[1].skeleton_cycles = 1;
  EXPECT_TRUE(cluster_family(fam.shapes, automatic).tip_covariate);  // 2 of 8: spurious loops
  fam.shapes[2].skeleton_cycles = -1;  // unknown counts as a loop: 3 of 8
  const FamilyClustering loops = cluster_family(fam.shapes, automatic);
  EXPECT_FALSE(loops.tip_covariate);
  EXPECT_EQ(loops.edge_labels, cluster_family(fam.shapes, plain).edge_labels);
  EXPECT_GE(family_purity(loops, fam, 3), 0.9);
  fam.shapes[4].tip_distance.resize(5);  // present but of the wrong length: an error
  EXPECT_THROW(cluster_family(fam.shapes, automatic), InvalidInput);
  ClusterParams bad = automatic;
  bad.tip_covariate_max_cyclic_share = 1.5;
  EXPECT_THROW(cluster_family(fam.shapes, bad), InvalidInput);
}
