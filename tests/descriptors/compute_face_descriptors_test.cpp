#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_face_descriptors.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include "descriptors/descriptor_fixtures.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

using namespace cosk;

namespace {
void expect_valid_columns(const FaceDescriptors& d, Eigen::Index faces, const std::string& what) {
  ASSERT_EQ(d.values.rows(), faces) << what;
  for (int k = 0; k < descriptor_count; ++k) {
    const auto col = d.values.col(k);
    const char* name = descriptor_names[static_cast<size_t>(k)];
    EXPECT_TRUE(col.allFinite()) << what << " " << name;
    EXPECT_GE(col.minCoeff(), 0.0) << what << " " << name;
    EXPECT_LE(col.maxCoeff(), 1.0) << what << " " << name;
    // Not constant: the robust range spans [0, 1] and the bulk is spread.
    EXPECT_EQ(col.minCoeff(), 0.0) << what << " " << name;
    EXPECT_EQ(col.maxCoeff(), 1.0) << what << " " << name;
    const double mean = col.mean();
    EXPECT_GT((col.array() - mean).square().mean(), 1e-3) << what << " " << name;
  }
}
}  // namespace

TEST(ComputeFaceDescriptors, EveryColumnFiniteInUnitIntervalAndNotConstant) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  expect_valid_columns(compute_face_descriptors(tripod), tripod.F.rows(), "tripod");
  const auto paths = cosk::test::psb_meshes("FourLeg", {381});
  COSK_SKIP_WITHOUT(paths, "Princeton FourLeg");
  const Mesh mesh = cosk::test::load_off(paths->front());
  expect_valid_columns(compute_face_descriptors(mesh), mesh.F.rows(), "381.off");
}

TEST(ComputeFaceDescriptors, ColumnsEqualTheSingleDescriptorSteps) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.08);
  const FaceDescriptors all = compute_face_descriptors(tripod);
  for (int k = 0; k < descriptor_count; ++k)
    EXPECT_EQ(Eigen::VectorXd(all.values.col(k)),
              compute_descriptor(tripod, static_cast<Descriptor>(k)))
        << descriptor_names[static_cast<size_t>(k)];
}

TEST(ComputeFaceDescriptors, IdenticalAtOneAndTwoThreads) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  FaceDescriptors one, two;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = compute_face_descriptors(tripod);
  }
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = compute_face_descriptors(tripod);
  }
  EXPECT_EQ(one.values, two.values);
}

TEST(ComputeFaceDescriptors, SdfCfScAgdUnchangedByRigidMotionAndScaling) {
  const auto paths = cosk::test::psb_meshes("Human", {1});
  COSK_SKIP_WITHOUT(paths, "Princeton Human");
  const Mesh mesh = cosk::test::load_off(paths->front());
  const FaceDescriptors a = compute_face_descriptors(mesh);
  const FaceDescriptors b = compute_face_descriptors(cosk::test::rigid_scaled(mesh));
  for (Descriptor d : {Descriptor::sdf, Descriptor::cf, Descriptor::sc, Descriptor::agd}) {
    const int k = static_cast<int>(d);
    const auto s = cosk::test::diff_stats(a.values.col(k), b.values.col(k));
    EXPECT_LE(s.mean, 0.01) << descriptor_names[static_cast<size_t>(k)];
    EXPECT_LE(s.p99, 0.05) << descriptor_names[static_cast<size_t>(k)];
  }
}

TEST(ComputeFaceDescriptors, ErrorsNameTheShape) {
  try {
    compute_face_descriptors(Mesh{}, {.name = "nothing.off"});
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("nothing.off"), std::string::npos) << e.what();
  }
}
