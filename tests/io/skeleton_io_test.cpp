// Round trips and rejection of malformed external skeleton files.

#include <cosk/core/errors.h>
#include <cosk/io/skeleton_io.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>

namespace cosk {
namespace {

namespace fs = std::filesystem;

Skeleton sample() {
  Skeleton s;
  s.nodes.resize(4, 3);
  s.nodes << 0, 0, 0, 1.0 / 3.0, 0, 0, 1, 2.5e-7, -3, 0.125, 1e6, 7;
  s.edges.resize(3, 2);
  s.edges << 0, 1, 1, 2, 1, 3;
  s.vertex_to_node.resize(6);
  s.vertex_to_node << 0, 0, 1, 2, 3, 3;
  s.face_to_edge.resize(5);
  s.face_to_edge << 0, 1, 2, 2, 0;
  return s;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

void expect_same(const Skeleton& a, const Skeleton& b) {
  EXPECT_EQ(a.nodes, b.nodes);  // 17 significant digits round-trip doubles exactly
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.vertex_to_node, b.vertex_to_node);
  EXPECT_EQ(a.face_to_edge, b.face_to_edge);
}

TEST(SkeletonIo, JsonRoundTrip) {
  const fs::path dir = test::scratch_dir();
  const Skeleton s = sample();
  const Eigen::VectorXi labels = (Eigen::VectorXi(3) << 2, 0, 1).finished();
  write_skeleton_json(dir / "s.json", s, &labels);
  expect_same(s, read_skeleton(dir / "s.json", 6, 5));
}

TEST(SkeletonIo, CoSkeletonJsonCarriesItsEdgeLabels) {
  const fs::path dir = test::scratch_dir();
  const Skeleton s = sample();
  const Eigen::VectorXi labels = (Eigen::VectorXi(3) << 2, 0, 1).finished();
  write_skeleton_json(dir / "c.json", s, &labels);
  const CoSkeleton c = read_coskeleton(dir / "c.json", 6, 5);
  expect_same(s, c.skeleton);
  EXPECT_EQ(c.edge_label, labels);
  write_skeleton_json(dir / "plain.json", s);  // no labels: not a co-skeleton
  EXPECT_THROW(read_coskeleton(dir / "plain.json"), InvalidInput);
}

TEST(SkeletonIo, PlyWithCorrRoundTrip) {
  const fs::path dir = test::scratch_dir();
  const Skeleton s = sample();
  write_skeleton_ply(dir / "s.ply", s);
  write_skeleton_corr(dir / "s.corr", s);
  expect_same(s, read_skeleton(dir / "s.ply"));
}

TEST(SkeletonIo, PlyWithLabelsAndSideJson) {
  const fs::path dir = test::scratch_dir();
  Skeleton s = sample();
  const Eigen::VectorXi labels = (Eigen::VectorXi(3) << 4, 4, 1).finished();
  write_skeleton_ply(dir / "t.ply", s, &labels);
  write_skeleton_json(dir / "t.json", s);
  std::ifstream in(dir / "t.ply");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("element edge 3\nproperty int vertex1\nproperty int vertex2\nproperty int label"),
            std::string::npos);
  EXPECT_NE(text.find("\n1 3 1\n"), std::string::npos);
  expect_same(s, read_skeleton(dir / "t.ply"));
}

TEST(SkeletonIo, WrongLabelCountThrows) {
  const fs::path dir = test::scratch_dir();
  const Eigen::VectorXi labels = Eigen::VectorXi::Zero(2);
  EXPECT_THROW(write_skeleton_ply(dir / "s.ply", sample(), &labels), InvalidInput);
  EXPECT_THROW(write_skeleton_json(dir / "s.json", sample(), &labels), InvalidInput);
}

TEST(SkeletonIo, RejectsBadExternalFiles) {
  const fs::path dir = test::scratch_dir();
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty "
      "float z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const std::string corr = "2\n0\n1\n";
  struct Case {
    const char* name;
    std::string ply, corr;
  };
  const std::vector<Case> cases = {
      {"edge_out_of_range", head + "0 0 0\n1 1 1\n0 5\n", corr},
      {"self_loop", head + "0 0 0\n1 1 1\n1 1\n", corr},
      {"truncated", head + "0 0 0\n1 1 1\n", corr},
      {"bad_number", head + "0 0 zz\n1 1 1\n0 1\n", corr},
      {"nan", head + "0 0 nan\n1 1 1\n0 1\n", corr},
      {"fractional_index", head + "0 0 0\n1 1 1\n0 0.5\n", corr},
      {"binary", "ply\nformat binary_little_endian 1.0\nend_header\n", corr},
      {"no_magic", "hello\n", corr},
      {"no_end_header", "ply\nformat ascii 1.0\nelement vertex 1\n", corr},
      {"huge_count", "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n", corr},
      {"corr_out_of_range", head + "0 0 0\n1 1 1\n0 1\n", "2\n0\n7\n"},
      {"corr_short", head + "0 0 0\n1 1 1\n0 1\n", "3\n0\n1\n"},
      {"corr_trailing", head + "0 0 0\n1 1 1\n0 1\n", "2\n0\n1\n9\nx\n"},
      {"corr_face_out_of_range", head + "0 0 0\n1 1 1\n0 1\n", "2\n0\n1\n1\n3\n"},
  };
  for (const Case& c : cases) {
    const fs::path ply = dir / (std::string(c.name) + ".ply");
    write_text(ply, c.ply);
    write_text(dir / (std::string(c.name) + ".corr"), c.corr);
    try {
      read_skeleton(ply);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
  }
  // the good file is accepted (so the cases above fail for their own reason)
  write_text(dir / "good.ply", head + "0 0 0\n1 1 1\n0 1\n");
  write_text(dir / "good.corr", corr);
  EXPECT_EQ(read_skeleton(dir / "good.ply").edges.rows(), 1);
  EXPECT_THROW(read_skeleton(dir / "good.ply", 3), InvalidInput);  // mesh has 3 vertices

  write_text(dir / "nocorr.ply", head + "0 0 0\n1 1 1\n0 1\n");
  EXPECT_THROW(read_skeleton(dir / "nocorr.ply"), InvalidInput);
  EXPECT_THROW(read_skeleton(dir / "missing.json"), IoError);
  EXPECT_THROW(read_skeleton(dir / "good.corr"), InvalidInput);
  const std::vector<std::string> bad_json = {
      "{", "[]", R"({"nodes": [[0,0,0]], "edges": []})",
      R"({"nodes": [[0,0]], "edges": [], "vertex_to_node": [0]})",
      R"({"nodes": [[0,0,0],[1,1,1]], "edges": [[0,1],[1,0]], "vertex_to_node": [0]})",
      R"({"nodes": [[0,0,0],[1,1,1]], "edges": [[0,1]], "vertex_to_node": [0.5]})",
      R"({"nodes": [[0,0,0],[1,1,1]], "edges": [[0,1]], "vertex_to_node": [-1]})",
      R"({"nodes": [[0,0,0],[1,"a",1]], "edges": [[0,1]], "vertex_to_node": [0]})",
      R"({"nodes": [[0,0,0],[1,1,1]], "edges": [[0,1]], "vertex_to_node": [0], "face_to_edge": [1]})",
      R"({"nodes": [[0,0,0],[1,1,1]], "edges": [[0,1e12]], "vertex_to_node": [0]})"};
  for (size_t i = 0; i < bad_json.size(); ++i) {
    const fs::path p = dir / ("bad" + std::to_string(i) + ".json");
    write_text(p, bad_json[i]);
    EXPECT_THROW(read_skeleton(p), InvalidInput) << bad_json[i];
  }
}

}  // namespace
}  // namespace cosk
