#include <cosk/core/errors.h>
#include <cosk/io/labels_io.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace cosk;
namespace fs = std::filesystem;

namespace {

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = cosk::test::scratch_dir() / name;
  std::ofstream(p) << text;
  return p;
}

/// Face count of an OFF file (second header number).
int off_face_count(const fs::path& off) {
  std::ifstream in(off);
  std::string magic;
  int nv = 0, nf = 0;
  in >> magic >> nv >> nf;
  return nf;
}

}  // namespace

TEST(ReadFaceLabels, ReadsNamesAndOneBasedIds) {
  const fs::path p = write("1_labels.txt", "head\n1 3\r\nbody\n2 4 5 \n\nhead\n6\n");
  const FaceLabels l = read_face_labels(p, {.face_count = 7});
  ASSERT_EQ(l.names.size(), 2u);
  EXPECT_EQ(l.names[0], "head");
  EXPECT_EQ(l.names[1], "body");
  ASSERT_EQ(l.face_label.size(), 7);
  Eigen::VectorXi expected(7);
  expected << 0, 1, 0, 1, 1, 0, -1;
  EXPECT_EQ(l.face_label, expected);
  EXPECT_EQ(l.unlabelled, 1);
  EXPECT_THROW(read_face_labels(p, {.face_count = 7, .require_every_face = true}), InvalidInput);
}

TEST(ReadFaceLabels, RejectsGarbageNamingTheFile) {
  const auto expect_invalid = [](const std::string& text, int faces, const std::string& needle) {
    const fs::path p = write("bad_labels.txt", text);
    try {
      read_face_labels(p, {.face_count = faces});
      ADD_FAILURE() << "no exception for: " << text;
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad_labels.txt"), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  expect_invalid("a\n1 2 x\n", 3, "not a face id");
  expect_invalid("a\n1 2 3\n", 2, "outside");
  expect_invalid("a\n0 1\n", 2, "outside");
  expect_invalid("a\n1 2\nb\n2\n", 2, "twice");
  expect_invalid("a\n1 2\nb\n", 2, "no line of face ids");
  expect_invalid("\n\n", 2, "no labels");
  expect_invalid("a\n1 2.5\n", 3, "not a face id");
  EXPECT_THROW(read_face_labels(cosk::test::scratch_dir() / "missing.txt"), IoError);
  EXPECT_THROW(read_face_labels(write("huge_labels.txt", "a\n99999999999\n")), InvalidInput);
}

TEST(ReadFaceLabels, CoversEveryFaceOfThePlierFamily) {
  const auto data = cosk::test::shared_data_dir();
  COSK_SKIP_WITHOUT(data, "shared data");
  const auto plier = cosk::test::psb_category("Plier");
  COSK_SKIP_WITHOUT(plier, "Princeton Plier meshes");
  int files = 0;
  for (int id = 201; id <= 220; ++id) {
    const fs::path file = *data / "labels" / "Plier" / (std::to_string(id) + "_labels.txt");
    if (!fs::exists(file)) continue;
    const int nf = off_face_count(*plier / "off" / (std::to_string(id) + ".off"));
    const FaceLabels l = read_face_labels(file, {.face_count = nf, .require_every_face = true});
    EXPECT_EQ(l.face_label.size(), nf);
    EXPECT_EQ(l.unlabelled, 0);
    ASSERT_EQ(l.names.size(), 3u) << file;
    for (const char* name : {"center", "handle", "edge"})
      EXPECT_NE(std::find(l.names.begin(), l.names.end(), name), l.names.end()) << name;
    ++files;
  }
  EXPECT_EQ(files, 20);
}
