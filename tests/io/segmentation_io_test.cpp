#include <cosk/core/errors.h>
#include <cosk/io/segmentation_io.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

using namespace cosk;
namespace fs = std::filesystem;

namespace {

fs::path write_text(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

// Asserts that reading `bytes` throws InvalidInput whose message names the file.
void expect_rejected(const std::string& name, const std::string& bytes,
                     const ReadSegmentationParams& params = {}) {
  SCOPED_TRACE(name);
  const fs::path p = write_text(test::scratch_dir() / name, bytes);
  try {
    read_segmentation(p, params);
    FAIL() << "accepted " << name;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(SegmentationIo, RoundTripsLabelsWithDeterministicBytes) {
  Eigen::VectorXi labels(6);
  labels << 0, 3, 3, 12, 0, 1000000;
  const fs::path p = test::scratch_dir() / "x.seg";
  write_segmentation(p, labels);
  EXPECT_EQ(read_segmentation(p), labels);
  EXPECT_EQ(read_segmentation(p, {.expected_faces = 6}), labels);
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "0\n3\n3\n12\n0\n1000000\n");
}

TEST(SegmentationIo, AcceptsCrlfBomSpacesAndTrailingBlankLines) {
  const fs::path p = write_text(test::scratch_dir() / "lenient.seg",
                                "\xEF\xBB\xBF" "1\r\n  2\t\r\n3 \n\n\r\n");
  const Eigen::VectorXi labels = read_segmentation(p);
  ASSERT_EQ(labels.size(), 3);
  EXPECT_EQ(labels(0), 1);
  EXPECT_EQ(labels(1), 2);
  EXPECT_EQ(labels(2), 3);
  // No final newline is fine too.
  EXPECT_EQ(read_segmentation(write_text(test::scratch_dir() / "nonl.seg", "4\n5")).size(), 2);
}

TEST(SegmentationIo, RejectsMalformedFilesNamingThem) {
  expect_rejected("empty.seg", "");
  expect_rejected("blank.seg", "\n\n  \n");
  expect_rejected("garbage.seg", "0\n1\nhead\n");
  expect_rejected("binary.seg", std::string("\x00\x01\xff\xfe", 4));
  expect_rejected("float.seg", "0\n1.5\n");
  expect_rejected("two_per_line.seg", "0 1\n2\n");
  expect_rejected("negative.seg", "0\n-3\n");
  expect_rejected("overflow.seg", "0\n99999999999999999999999\n");
  expect_rejected("too_large.seg", "0\n2000000\n");
  expect_rejected("gap.seg", "0\n\n1\n");
  expect_rejected("plus.seg", "+1\n");
  expect_rejected("missing_lines.seg", "0\n1\n", {.expected_faces = 3});
  expect_rejected("extra_lines.seg", "0\n1\n2\n3\n", {.expected_faces = 3});
}

TEST(SegmentationIo, RejectsMissingFilesAndFolders) {
  const fs::path dir = test::scratch_dir();
  EXPECT_THROW(read_segmentation(dir / "nope.seg"), InvalidInput);
  EXPECT_THROW(read_segmentation(dir), InvalidInput);
}

TEST(SegmentationIo, WriteRejectsEmptyOrNegativeLabelsAndUnwritablePaths) {
  const fs::path dir = test::scratch_dir();
  EXPECT_THROW(write_segmentation(dir / "e.seg", Eigen::VectorXi()), InvalidInput);
  EXPECT_THROW(write_segmentation(dir / "n.seg", Eigen::VectorXi::Constant(3, -1)), InvalidInput);
  EXPECT_THROW(write_segmentation(dir / "no" / "x.seg", Eigen::VectorXi::Zero(3)), IoError);
  EXPECT_FALSE(fs::exists(dir / "e.seg"));
}

TEST(SegmentationIo, ReadsPrincetonSegmentationsWithTheirMeshFaceCount) {
  const auto dir = test::psb_category("FourLeg");
  COSK_SKIP_WITHOUT(dir, "PSB FourLeg");
  for (int id : {381, 390}) {
    std::ifstream off(*dir / "off" / (std::to_string(id) + ".off"));
    std::string magic;
    long vertices = 0, faces = 0;
    off >> magic >> vertices >> faces;
    ASSERT_GT(faces, 0);
    const fs::path seg = *dir / "seg" / std::to_string(id) / (std::to_string(id) + "_0.seg");
    const Eigen::VectorXi labels = read_segmentation(seg, {.expected_faces = faces});
    EXPECT_EQ(labels.size(), faces);
    EXPECT_GE(labels.minCoeff(), 0);
    EXPECT_THROW(read_segmentation(seg, {.expected_faces = faces + 1}), InvalidInput);
  }
}
