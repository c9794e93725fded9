// Runs the built `cosk descriptors` on procedural meshes written as OFF files and checks the CSV
// contract: header `face,sdf,cf,sc,agd,gb`, one row per input face in order, values in [0, 1].

#include <cosk/synth/shapes.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#ifdef COSK_CLI_PATH
using namespace cosk;

namespace {
void write_off(const Mesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << mesh.V.rows() << ' ' << mesh.F.rows() << " 0\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out << mesh.V(v, 0) << ' ' << mesh.V(v, 1) << ' ' << mesh.V(v, 2) << '\n';
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    out << "3 " << mesh.F(f, 0) << ' ' << mesh.F(f, 1) << ' ' << mesh.F(f, 2) << '\n';
}

int run(const std::string& args) {
  const std::string command = std::string("'") + COSK_CLI_PATH + "' " + args + " 2>/dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(CmdDescriptors, WritesOneNormalisedRowPerFaceInOrder) {
  const auto dir = cosk::test::scratch_dir();
  const Mesh tripod = make_tripod(1.0, 0.22, 0.08);
  write_off(tripod, dir / "tripod.off");
  ASSERT_EQ(run("descriptors '" + (dir / "tripod.off").string() + "' --threads 2 --out '" +
                (dir / "faces.csv").string() + "'"),
            0);
  std::ifstream in(dir / "faces.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "face,sdf,cf,sc,agd,gb");
  Eigen::Index row = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    ASSERT_EQ(std::stol(cell), row) << line;
    int columns = 0;
    while (std::getline(ss, cell, ',')) {
      const double v = std::stod(cell);
      ASSERT_TRUE(v >= 0.0 && v <= 1.0) << line;
      ++columns;
    }
    ASSERT_EQ(columns, 5) << line;
    ++row;
  }
  EXPECT_EQ(row, tripod.F.rows());
}

TEST(CmdDescriptors, InvalidMeshExitsWithThree) {
  const auto dir = cosk::test::scratch_dir();
  Mesh open = make_icosphere(2);
  open.F.conservativeResize(open.F.rows() - 1, 3);  // one hole
  write_off(open, dir / "open.off");
  EXPECT_EQ(run("descriptors '" + (dir / "open.off").string() + "' --out '" +
                (dir / "faces.csv").string() + "'"),
            3);
  EXPECT_EQ(run("descriptors '" + (dir / "missing.off").string() + "' --out '" +
                (dir / "faces.csv").string() + "'"),
            3);
  EXPECT_EQ(run("descriptors"), 2);
}
#endif
