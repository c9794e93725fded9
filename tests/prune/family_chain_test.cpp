// The stage chain after the family barrier on a planted family: cluster_family labels the
// edges of star skeletons (arm = part), prune_semantic cleans them, prune_skeleton compacts.
#include <cosk/family/cluster_family.h>
#include <cosk/prune/prune_semantic.h>
#include <cosk/prune/prune_skeleton.h>

#include "family/planted_histograms.h"
#include "prune/skeleton_fixtures.h"

#include <gtest/gtest.h>

using namespace cosk;

namespace {

// Errors of `labels` against arm parts after the best renaming found by majority vote.
int errors(const std::vector<Eigen::VectorXi>& labels, const test::PlantedFamily& fam) {
  std::vector<int> pred, truth;
  for (size_t s = 0; s < labels.size(); ++s)
    for (Eigen::Index e = 0; e < labels[s].size(); ++e) {
      pred.push_back(labels[s](e));
      truth.push_back(fam.truth[s][static_cast<size_t>(e)]);
    }
  const double purity = test::purity(pred, truth, 4, 4);
  return static_cast<int>(std::lround((1.0 - purity) * static_cast<double>(pred.size())));
}

}  // namespace

TEST(PruneSemantic, ReducesClusteringErrorsOnAPlantedFamilyAndPruningKeepsTopology) {
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 6, .edges_per_shape = 80, .parts = 4, .jitter = 0.12, .seed = 21});
  const Skeleton star = test::star(4, 20);  // arm a = edges 20a .. 20a+19 = planted part a
  const FamilyClustering fc = cluster_family(fam.shapes, {.parts = 4});
  std::vector<Eigen::VectorXi> cleaned;
  for (const Eigen::VectorXi& l : fc.edge_labels) cleaned.push_back(prune_semantic(star, l));
  const int before = errors(fc.edge_labels, fam), after = errors(cleaned, fam);
  RecordProperty("errors_before", before);
  RecordProperty("errors_after", after);
  EXPECT_GT(before, 0) << "the fixture should leave some clustering noise";
  EXPECT_LT(2 * after, before);  // measured: 17 errors of 480 before, 3 after
  for (const Eigen::VectorXi& l : cleaned) {
    const CoSkeleton co = prune_skeleton(star, l);
    const auto d = test::degrees(co.skeleton);
    EXPECT_EQ(std::count(d.begin(), d.end(), 1), 4);
    EXPECT_EQ(std::count(d.begin(), d.end(), 4), 1);
    EXPECT_LT(co.skeleton.nodes.rows(), star.nodes.rows() / 2);
  }
}
