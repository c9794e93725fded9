// Co-segmentation accuracy of the whole pipeline on labelled families (issue 6 "Done when").
// Synthetic quadrupeds and humanoids (generator labels) and Princeton Plier (labelled-PSB labels).
// The paper-level goals (>= 0.95 synthetic, >= 0.809 Plier) are NOT yet met (see
// bench/ACCURACY.md); they stay here as DISABLED_ tests (run them with
// --gtest_also_run_disabled_tests) while the live tests guard what holds today.

#include "support/test_data.h"

#include <cosk/cosk.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace cosk;

struct Scored {
  double accuracy = 0.0;  // Eq. 8, one matching for the family
  double baseline = 0.0;  // every face one label
  double purity = 0.0;    // of the family clustering's edge clusters (before pruning and graph
                          // cut): the area share of each cluster's majority true part, summed
};

// Area-weighted purity of the family's edge clusters, every input face counted with the cluster
// of its skeleton edge (feature transform); faces without truth (< 0) are left out. `scored[k]`
// holds the truth and face areas of `result.shapes[k]`.
double cluster_purity(const FamilyResult& result, const std::vector<LabelledShape>& scored) {
  std::map<std::pair<int, int>, double> area_of;  // (cluster, true part) -> area
  for (size_t k = 0; k < result.shapes.size(); ++k) {
    const ShapeOutcome& shape = result.shapes[k];
    const Eigen::VectorXd& area = scored[k].face_area;
    const double total = area.sum();
    for (Eigen::Index f = 0; f < shape.input_face.size(); ++f) {
      const int g = shape.input_face(f);
      if (g < 0 || scored[k].truth(f) < 0) continue;
      const int cluster = shape.cluster_labels(shape.skeleton->face_to_edge(g));
      area_of[{cluster, scored[k].truth(f)}] += area(f) / total;  // every shape weighs the same
    }
  }
  std::map<int, double> majority;
  double all = 0.0;
  for (const auto& [key, a] : area_of) {
    majority[key.first] = std::max(majority[key.first], a);
    all += a;
  }
  double pure = 0.0;
  for (const auto& [cluster, a] : majority) pure += a;
  return all > 0 ? pure / all : 0.0;
}

// Runs the pipeline on `files` and scores its labels.seg-order labels against `truth` (input
// face order, family-consistent ids).
Scored run_and_score(const std::vector<fs::path>& files, const std::vector<Eigen::VectorXi>& truth,
                     int parts, const PipelineParams& base = {}) {
  PipelineParams params = base;
  params.parts = parts;
  params.seed = 1;
  const FamilyResult result = run_family_sequential(files, params);
  EXPECT_TRUE(result.failures.empty());
  std::vector<LabelledShape> predicted, one_label;
  for (const ShapeOutcome& shape : result.shapes) {
    size_t i = 0;
    while (i < files.size() && files[i].stem().string() != shape.name) ++i;
    EXPECT_LT(i, files.size());
    const Mesh input = read_mesh(files[i]);
    Eigen::VectorXi labels(shape.input_face.size());
    for (Eigen::Index f = 0; f < labels.size(); ++f)
      labels(f) = shape.segmentation->face_label(shape.input_face(f));
    const Eigen::VectorXd area = face_areas(input);
    predicted.push_back({.name = shape.name, .predicted = labels, .truth = truth[i], .face_area = area});
    one_label.push_back({.name = shape.name,
                         .predicted = Eigen::VectorXi::Zero(labels.size()),
                         .truth = truth[i],
                         .face_area = area});
  }
  return {family_accuracy(predicted).accuracy, family_accuracy(one_label).accuracy,
          cluster_purity(result, predicted)};
}

Scored synthetic(SynthFamily which, int count, const PipelineParams& base = {},
                 double variation = 1.0, std::uint64_t seed = 3) {
  const fs::path dir = cosk::test::scratch_dir();
  std::vector<fs::path> files;
  std::vector<Eigen::VectorXi> truth;
  for (const SynthShape& s :
       synth_family({.family = which, .count = count, .seed = seed, .variation = variation})) {
    // seed and variation in the name: families of several share the scratch folder
    std::string stem = std::to_string(seed);
    stem.append("_").append(std::to_string(std::lround(100 * variation)));
    stem.append("_").append(s.name);
    files.push_back(dir / (stem + ".off"));
    write_off(files.back(), s.mesh);
    truth.push_back(s.face_label);
  }
  return run_and_score(files, truth, static_cast<int>(synth_part_names(which).size()), base);
}

struct PlierData {
  std::vector<fs::path> files;
  std::vector<Eigen::VectorXi> truth;
};

std::optional<PlierData> plier(int count) {
  std::vector<int> ids;
  for (int id = 201; id < 201 + count; ++id) ids.push_back(id);
  const auto meshes = cosk::test::psb_meshes("Plier", ids);
  const auto data = cosk::test::shared_data_dir();
  if (!meshes || !data || !fs::exists(*data / "labels" / "Plier")) return std::nullopt;
  PlierData out;
  std::map<std::string, int> names;  // label name -> family id: files list names in any order
  for (const fs::path& file : *meshes) {
    const int faces = static_cast<int>(read_mesh(file).F.rows());
    const FaceLabels fl = read_face_labels(
        *data / "labels" / "Plier" / (file.stem().string() + "_labels.txt"), {.face_count = faces});
    Eigen::VectorXi t = fl.face_label;
    for (Eigen::Index f = 0; f < t.size(); ++f)
      if (t(f) >= 0)
        t(f) = names.emplace(fl.names[static_cast<size_t>(t(f))], static_cast<int>(names.size()))
                   .first->second;
    out.files.push_back(file);
    out.truth.push_back(t);
  }
  return out;
}

TEST(FamilyAccuracy, SyntheticQuadrupedsBeatOneLabelBaseline) {
  const Scored s = synthetic(SynthFamily::quadruped, 4);
  EXPECT_GT(s.accuracy, s.baseline + 0.1) << "accuracy " << s.accuracy << ", baseline " << s.baseline;
}

TEST(FamilyAccuracy, SyntheticHumanoidsBeatOneLabelBaseline) {
  const Scored s = synthetic(SynthFamily::humanoid, 4);
  EXPECT_GT(s.accuracy, s.baseline + 0.1) << "accuracy " << s.accuracy << ", baseline " << s.baseline;
}

// The Gaussian refinement of the clusters (refine_clusters) is on by default because it lifts
// the families whose parts are elongated clouds in descriptor space (limbs); 4 shapes, seed 3:
// quadrupeds and humanoids both gain (humanoids 0.735 -> 0.774).
TEST(FamilyAccuracy, GaussianRefinementRaisesSyntheticAccuracy) {
  PipelineParams plain;
  plain.cluster.refine = false;
  for (const SynthFamily which : {SynthFamily::quadruped, SynthFamily::humanoid}) {
    const double refined = synthetic(which, 4).accuracy, without = synthetic(which, 4, plain).accuracy;
    EXPECT_GT(refined, without + 0.03) << to_string(which) << ": " << refined << " vs " << without;
  }
}

// Issue 5's test "on a synthetic quadruped family the clusters match the true parts" with what
// holds today: measured purity 0.821 on these 4 shapes (0.840 without the pooled covariances,
// 0.791 before the ground contacts and the tip covariate; a single cluster would have the
// largest part's share, about 0.41).
TEST(FamilyAccuracy, SyntheticQuadrupedClustersAreMostlyPure) {
  const double purity = synthetic(SynthFamily::quadruped, 4).purity;
  EXPECT_GE(purity, 0.8) << "purity " << purity;
}

// Issue 5's goal, not met: purity >= 0.9 (measured 0.821). Even four identical copies of the
// family's mean quadruped (variation 0) reach only 0.854 (0.857 without the pooled covariances,
// 0.843 before the contacts and the tip covariate): the shortfall is in how the descriptors
// group one shape's edges (head and tail in one cluster, the legs in three), not in the shapes'
// differences.
TEST(FamilyAccuracy, DISABLED_SyntheticQuadrupedClustersAreNinetyPercentPure) {
  const double varied = synthetic(SynthFamily::quadruped, 4).purity;
  const double mean_shape = synthetic(SynthFamily::quadruped, 4, {}, 0.0).purity;
  EXPECT_GE(varied, 0.9);
  EXPECT_GE(mean_shape, 0.9) << "four copies of the mean quadruped: purity " << mean_shape;
}

// The ground contacts (GB) and the tip-distance covariate of the refinement are defaults
// because together they model a limb: all its feet in the base, its descriptors' drift from tip
// to torso in the cluster mean (bench/ACCURACY.md; 6 shapes, 4 seeds: quadrupeds 78.1 -> 84.9 %,
// humanoids 84.9 -> 93.6 %). Here 4 shapes, seeds 3 and 9, with the pooled covariances on both
// sides, measured: quadrupeds 0.598 -> 0.844 and 0.608 -> 0.783, humanoids 0.855 -> 0.913 and
// 0.635 -> 0.957 (mean gain 0.200).
TEST(FamilyAccuracy, ContactsAndTipCovariateRaiseSyntheticAccuracy) {
  PipelineParams before;  // the defaults until 2026-12-22
  before.descriptors.gb.contact_band = 0.0;
  before.cluster.refine_covariate = RefineCovariate::none;
  double gain = 0.0;
  for (const std::uint64_t seed : {3, 9})
    for (const SynthFamily which : {SynthFamily::quadruped, SynthFamily::humanoid})
      gain += (synthetic(which, 4, {}, 1.0, seed).accuracy -
               synthetic(which, 4, before, 1.0, seed).accuracy) / 4.0;
  EXPECT_GT(gain, 0.05);
}

// Goal of issue 6, not met yet (these 4 shapes: quadrupeds 0.844, humanoids 0.913; 6 shapes, 4 seeds:
// quadrupeds 82.6-86.1 %, humanoids 93.2-97.9 %).
TEST(FamilyAccuracy, DISABLED_SyntheticFamiliesReachNinetyFivePercent) {
  EXPECT_GE(synthetic(SynthFamily::quadruped, 4).accuracy, 0.95);
  EXPECT_GE(synthetic(SynthFamily::humanoid, 4).accuracy, 0.95);
}

// The scale-free kernel is the default because it beats Eq. 1 as written (see compute_affinities.h).
TEST(FamilyAccuracy, SquaredKernelBeatsPaperLinearOnPlier) {
  const auto data = plier(8);
  COSK_SKIP_WITHOUT(data, "Princeton Plier meshes and labels");
  // the kernel acts in the spectral step: compare it without the Gaussian refinement after it
  PipelineParams squared_only, linear;
  squared_only.cluster.refine = linear.cluster.refine = false;
  linear.cluster.kernel = AffinityKernel::paper_linear;
  const Scored squared = run_and_score(data->files, data->truth, 3, squared_only);
  const Scored paper = run_and_score(data->files, data->truth, 3, linear);
  EXPECT_GT(squared.accuracy, paper.accuracy);
}

// Regression guard for the whole pipeline on real data: measured 0.920 (one label 0.586).
TEST(FamilyAccuracy, PlierBeatsOneLabelBaseline) {
  const auto data = plier(20);
  COSK_SKIP_WITHOUT(data, "Princeton Plier meshes and labels");
  const Scored s = run_and_score(data->files, data->truth, 3);
  EXPECT_GE(s.accuracy, 0.65);
  EXPECT_GT(s.accuracy, s.baseline + 0.05) << "baseline " << s.baseline;
}

// Plier's parts are whole skeleton branches (handles, jaws, the joint): describing every edge by
// its branch (HistogramParams::branch_context = 1, `cosk run --branch-context 1`) clusters them
// above the paper's figure (measured 0.892). Not the default: it hurts families whose parts are
// not whole branches (COSEG chairs -12 points, bench/ACCURACY.md).
TEST(FamilyAccuracy, PlierWithWholeBranchContextReachesPaperAccuracy) {
  const auto data = plier(20);
  COSK_SKIP_WITHOUT(data, "Princeton Plier meshes and labels");
  PipelineParams branch;
  branch.histograms.branch_context = 1.0;
  EXPECT_GE(run_and_score(data->files, data->truth, 3, branch).accuracy, 0.809);
}

// Goal of issue 6 with the paper's per-edge histograms and the defaults (paper Table 1: 80.9 %):
// measured 0.920 on the 20 shapes (0.858 without the ground contacts and the tip covariate).
TEST(FamilyAccuracy, PlierReachesPaperAccuracy) {
  const auto data = plier(20);
  COSK_SKIP_WITHOUT(data, "Princeton Plier meshes and labels");
  EXPECT_GE(run_and_score(data->files, data->truth, 3).accuracy, 0.809);
}

}  // namespace
