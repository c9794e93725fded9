#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>
#include <cosk/synth/synth_family.h>

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <set>

using namespace cosk;

namespace cosk {
// Test names and failure messages show the family by name.
void PrintTo(SynthFamily family, std::ostream* os) { *os << to_string(family); }
}  // namespace cosk

namespace {

std::vector<SynthShape> family(SynthFamily f, int count, std::uint64_t seed = 1) {
  return synth_family({.family = f, .count = count, .seed = seed});
}

// Mean of a coordinate over the faces carrying `label`.
double mean_coordinate(const SynthShape& s, int label, int axis) {
  const MatX3d c = face_centroids(s.mesh);
  double sum = 0;
  int n = 0;
  for (Eigen::Index f = 0; f < c.rows(); ++f)
    if (s.face_label(f) == label) {
      sum += c(f, axis);
      ++n;
    }
  return n ? sum / n : std::nan("");
}

// Mean over faces of the smallest interior angle, in degrees.
double mean_min_angle(const Mesh& m) {
  double sum = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    double smallest = 180;
    for (int c = 0; c < 3; ++c) {
      const Vec3 a = m.V.row(m.F(f, c)), b = m.V.row(m.F(f, (c + 1) % 3)),
                 d = m.V.row(m.F(f, (c + 2) % 3));
      const double cosine = std::clamp((b - a).normalized().dot((d - a).normalized()), -1.0, 1.0);
      smallest = std::min(smallest, std::acos(cosine) * 180 / std::numbers::pi);
    }
    sum += smallest;
  }
  return sum / static_cast<double>(m.F.rows());
}

class SynthFamilyEach : public ::testing::TestWithParam<SynthFamily> {};

}  // namespace

TEST_P(SynthFamilyEach, MembersAreClosedOrientedGenusZeroSingleComponents) {
  for (const SynthShape& s : family(GetParam(), 2)) {
    SCOPED_TRACE(s.name);
    const EdgeTopology topo = edge_topology(s.mesh);
    for (const auto& faces : topo.faces) ASSERT_EQ(faces.size(), 2u);
    EXPECT_EQ(component_count(s.mesh), 1);
    EXPECT_EQ(euler_characteristic(s.mesh), 2);
    EXPECT_GT(signed_volume(s.mesh), 0.0);
    EXPECT_GT(face_areas(s.mesh).minCoeff(), 0.0);
    EXPECT_GE(s.mesh.F.rows(), 5000);
    EXPECT_LE(s.mesh.F.rows(), 30000);
    // Every vertex is used.
    std::vector<bool> used(static_cast<size_t>(s.mesh.V.rows()), false);
    for (Eigen::Index i = 0; i < s.mesh.F.size(); ++i) used[static_cast<size_t>(s.mesh.F.data()[i])] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  }
}

TEST_P(SynthFamilyEach, EveryFaceCarriesADeclaredPartAndEveryPartHasFaces) {
  for (const SynthShape& s : family(GetParam(), 2)) {
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.part_names, synth_part_names(GetParam()));
    ASSERT_EQ(s.face_label.size(), s.mesh.F.rows());
    const int parts = static_cast<int>(s.part_names.size());
    EXPECT_GE(s.face_label.minCoeff(), 0);
    EXPECT_LT(s.face_label.maxCoeff(), parts);
    const std::set<int> present(s.face_label.data(), s.face_label.data() + s.face_label.size());
    EXPECT_EQ(static_cast<int>(present.size()), parts);
  }
}

TEST_P(SynthFamilyEach, SameSeedGivesSameMeshesAndDifferentSeedDifferentOnes) {
  const auto a = family(GetParam(), 1, 7), b = family(GetParam(), 1, 7), c = family(GetParam(), 1, 8);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].mesh.V, b[i].mesh.V);
    EXPECT_EQ(a[i].mesh.F, b[i].mesh.F);
    EXPECT_EQ(a[i].face_label, b[i].face_label);
    EXPECT_FALSE(a[i].mesh.V.rows() == c[i].mesh.V.rows() && a[i].mesh.V == c[i].mesh.V);
  }
}

INSTANTIATE_TEST_SUITE_P(Families, SynthFamilyEach, ::testing::ValuesIn(synth_families),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(SynthFamily, ResultDoesNotDependOnThreadCountOrFamilySize) {
  std::vector<SynthShape> one_thread;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one_thread = family(SynthFamily::quadruped, 2, 5);
  }
  const auto many = family(SynthFamily::quadruped, 2, 5);
  const auto first_only = family(SynthFamily::quadruped, 1, 5);
  for (size_t i = 0; i < many.size(); ++i) {
    EXPECT_EQ(one_thread[i].mesh.V, many[i].mesh.V);
    EXPECT_EQ(one_thread[i].face_label, many[i].face_label);
  }
  EXPECT_EQ(first_only[0].mesh.V, many[0].mesh.V);
}

TEST(SynthFamily, MembersVaryAndVariationZeroGivesTheMeanShape) {
  const auto varied = family(SynthFamily::humanoid, 2);
  EXPECT_NE(varied[0].mesh.V.rows(), varied[1].mesh.V.rows());
  EXPECT_GT(std::abs(signed_volume(varied[0].mesh) - signed_volume(varied[1].mesh)), 1e-3);
  const auto mean = synth_family({.family = SynthFamily::humanoid, .count = 2, .variation = 0});
  EXPECT_EQ(mean[0].mesh.V, mean[1].mesh.V);
  EXPECT_EQ(mean[0].face_label, mean[1].face_label);
}

TEST(SynthFamily, NamesAreFamilyAndZeroPaddedIndex) {
  const auto shapes = family(SynthFamily::octopus, 2);
  EXPECT_EQ(shapes[0].name, "octopus_00");
  EXPECT_EQ(shapes[1].name, "octopus_01");
}

TEST(SynthFamily, QuadrupedLabelsSitWhereThePartsAre) {
  for (const SynthShape& s : family(SynthFamily::quadruped, 2)) {
    SCOPED_TRACE(s.name);
    constexpr int x = 0, y = 1;
    // 0 torso, 1 neck, 2 head, 3 leg, 4 tail; x points forward, y up (the Princeton convention).
    EXPECT_GT(mean_coordinate(s, 2, x), mean_coordinate(s, 0, x));
    EXPECT_GT(mean_coordinate(s, 1, x), mean_coordinate(s, 0, x));
    EXPECT_LT(mean_coordinate(s, 4, x), mean_coordinate(s, 0, x));
    EXPECT_LT(mean_coordinate(s, 3, y), mean_coordinate(s, 0, y));
    EXPECT_GT(mean_coordinate(s, 2, y), mean_coordinate(s, 0, y));
  }
}

TEST(SynthFamily, HumanoidLabelsSitWhereThePartsAre) {
  for (const SynthShape& s : family(SynthFamily::humanoid, 2)) {
    SCOPED_TRACE(s.name);
    constexpr int y = 1;
    // 0 torso, 1 head, 2 arm, 3 leg; y up.
    EXPECT_GT(mean_coordinate(s, 1, y), mean_coordinate(s, 0, y));
    EXPECT_LT(mean_coordinate(s, 3, y), mean_coordinate(s, 0, y));
    EXPECT_LT(mean_coordinate(s, 3, y), mean_coordinate(s, 2, y));
  }
}

TEST(SynthFamily, SmoothingImprovesTriangleQuality) {
  const auto raw = synth_family({.family = SynthFamily::quadruped, .count = 1,
                                 .smoothing_iterations = 0});
  const auto smooth = synth_family({.family = SynthFamily::quadruped, .count = 1});
  ASSERT_EQ(raw[0].mesh.F, smooth[0].mesh.F);  // same connectivity, moved vertices
  EXPECT_GT(mean_min_angle(smooth[0].mesh), mean_min_angle(raw[0].mesh) + 5.0);
  EXPECT_NEAR(signed_volume(smooth[0].mesh), signed_volume(raw[0].mesh),
              0.02 * signed_volume(raw[0].mesh));
}

TEST(SynthFamily, RejectsBadParameters) {
  EXPECT_THROW(synth_family({.count = 0}), InvalidInput);
  EXPECT_THROW(synth_family({.count = 1001}), InvalidInput);
  EXPECT_THROW(synth_family({.count = 1, .variation = -0.5}), InvalidInput);
  EXPECT_THROW(synth_family({.count = 1, .variation = std::nan("")}), InvalidInput);
  EXPECT_THROW(synth_family({.count = 1, .cell_size = -1}), InvalidInput);
  EXPECT_THROW(synth_family({.count = 1, .cell_size = 0.5}), InvalidInput);
  EXPECT_THROW(synth_family({.count = 1, .max_attempts = 0}), InvalidInput);
  EXPECT_THROW(synth_family({.family = static_cast<SynthFamily>(42), .count = 1}), InvalidInput);
}

TEST(SynthFamily, FamilyNamesRoundTrip) {
  for (SynthFamily f : synth_families) EXPECT_EQ(synth_family_from_string(to_string(f)), f);
  EXPECT_FALSE(synth_family_from_string("cat"));
  EXPECT_FALSE(synth_family_from_string(""));
}

TEST(SynthFamily, RedrawsADrawWhoseSurfaceIsNotOneGenusZeroComponent) {
  // With seed 11 and wide variation, the first draw of quadruped_02 is rejected (measured); the
  // member then comes from a later draw of its stream, and is valid.
  const SynthFamilyParams params{.family = SynthFamily::quadruped, .count = 3, .seed = 11,
                                 .variation = 1.5};
  EXPECT_THROW(synth_family({.family = params.family, .count = params.count, .seed = params.seed,
                             .variation = params.variation, .max_attempts = 1}),
               SolverError);
  const auto shapes = synth_family(params);
  ASSERT_EQ(shapes.size(), 3u);
  EXPECT_EQ(component_count(shapes[2].mesh), 1);
  EXPECT_EQ(euler_characteristic(shapes[2].mesh), 2);
}
