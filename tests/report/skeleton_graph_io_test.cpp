#include <cosk/core/errors.h>
#include <cosk/io/skeleton_io.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace cosk {
namespace {

Skeleton tripod_skeleton() {
  Skeleton s;
  s.nodes.resize(4, 3);
  s.nodes << 0, 0, 0, 1, 0, 0, 0, 1.5, 0, 0, 0, -2.25;
  s.edges.resize(3, 2);
  s.edges << 0, 1, 0, 2, 0, 3;
  s.vertex_to_node = Eigen::VectorXi::Zero(5);
  return s;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(WriteSkeletonCg, WritesHeaderAndOneBasedEdgesAndRoundTrips) {
  const auto dir = test::scratch_dir();
  const Skeleton s = tripod_skeleton();
  write_skeleton_cg(dir / "t.cg", s);
  const std::string text = slurp(dir / "t.cg");
  EXPECT_EQ(text.rfind("# D:3 NV:4 NE:3\n", 0), 0u);
  EXPECT_NE(text.find("\ne 1 2\n"), std::string::npos);
  EXPECT_NE(text.find("\ne 1 4\n"), std::string::npos);
  EXPECT_NE(text.find("\nv 0 0 -2.25\n"), std::string::npos);
  const SkeletonGraph g = read_skeleton_graph(dir / "t.cg");
  EXPECT_TRUE(g.nodes == s.nodes);
  EXPECT_TRUE(g.edges == s.edges);
  EXPECT_EQ(g.edge_labels.size(), 0);
}

TEST(ReadSkeletonGraph, ReadsPlyAndJsonLabelsWithoutCorrespondence) {
  const auto dir = test::scratch_dir();
  const Skeleton s = tripod_skeleton();
  Eigen::VectorXi labels(3);
  labels << 2, 0, 1;
  write_skeleton_ply(dir / "a.ply", s, &labels);  // no a.corr beside it
  write_skeleton_ply(dir / "b.ply", s);
  write_skeleton_json(dir / "c.json", s, &labels);
  const SkeletonGraph a = read_skeleton_graph(dir / "a.ply");
  EXPECT_TRUE(a.edges == s.edges);
  EXPECT_TRUE(a.edge_labels == labels);
  EXPECT_EQ(read_skeleton_graph(dir / "b.ply").edge_labels.size(), 0);
  EXPECT_TRUE(read_skeleton_graph(dir / "c.json").edge_labels == labels);
}

TEST(ReadSkeletonGraph, RejectsMalformedFiles) {
  const auto dir = test::scratch_dir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  EXPECT_THROW(read_skeleton_graph(write("zero.cg", "# D:3 NV:2 NE:1\nv 0 0 0\nv 1 0 0\ne 0 1\n")), InvalidInput);
  EXPECT_THROW(read_skeleton_graph(write("range.cg", "v 0 0 0\nv 1 0 0\ne 1 3\n")), InvalidInput);
  EXPECT_THROW(read_skeleton_graph(write("count.cg", "# D:3 NV:3 NE:1\nv 0 0 0\nv 1 0 0\ne 1 2\n")), InvalidInput);
  EXPECT_THROW(read_skeleton_graph(write("junk.cg", "v 0 0 0\nq 1 2\n")), InvalidInput);
  EXPECT_THROW(read_skeleton_graph(write("loop.cg", "v 0 0 0\nv 1 0 0\ne 1 1\n")), InvalidInput);
  EXPECT_THROW(read_skeleton_graph(write("x.txt", "v 0 0 0\n")), InvalidInput);
  EXPECT_THROW(read_skeleton_graph(dir / "missing.cg"), IoError);
}

}  // namespace
}  // namespace cosk
