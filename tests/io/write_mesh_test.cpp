#include <cosk/core/errors.h>
#include <cosk/io/write_mesh.h>
#include <cosk/synth/shapes.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

using namespace cosk;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A tiny strict OFF parser for round trips (read_mesh is another stage's).
Mesh parse_off(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string magic;
  long nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  EXPECT_EQ(magic, "OFF");
  Mesh m;
  m.V.resize(nv, 3);
  m.F.resize(nf, 3);
  for (long v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) {
      std::string token;
      in >> token;
      m.V(v, c) = std::stod(token);
    }
  for (long f = 0; f < nf; ++f) {
    int n = 0;
    in >> n >> m.F(f, 0) >> m.F(f, 1) >> m.F(f, 2);
    EXPECT_EQ(n, 3);
  }
  EXPECT_TRUE(in);
  std::string rest;
  in >> rest;
  EXPECT_TRUE(rest.empty());
  return m;
}

// An ascii PLY parser for exactly the layout write_ply documents.
struct Ply {
  Mesh mesh;
  std::optional<FaceColors> colors;
  std::vector<std::string> header;
};

Ply parse_ply(const fs::path& p) {
  std::istringstream in(slurp(p));
  Ply ply;
  long nv = 0, nf = 0;
  bool colors = false;
  for (std::string line; std::getline(in, line) && line != "end_header";) {
    ply.header.push_back(line);
    std::istringstream ls(line);
    std::string a, b;
    ls >> a >> b;
    if (a == "element" && b == "vertex") ls >> nv;
    if (a == "element" && b == "face") ls >> nf;
    if (line == "property uchar red") colors = true;
  }
  ply.mesh.V.resize(nv, 3);
  ply.mesh.F.resize(nf, 3);
  if (colors) ply.colors = FaceColors(nf, 3);
  for (long v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) {
      std::string token;
      in >> token;
      ply.mesh.V(v, c) = std::stod(token);
    }
  for (long f = 0; f < nf; ++f) {
    int n = 0;
    in >> n >> ply.mesh.F(f, 0) >> ply.mesh.F(f, 1) >> ply.mesh.F(f, 2);
    EXPECT_EQ(n, 3);
    if (colors)
      for (int c = 0; c < 3; ++c) {
        int value = 0;
        in >> value;
        (*ply.colors)(f, c) = static_cast<unsigned char>(value);
      }
  }
  EXPECT_TRUE(in);
  return ply;
}

// A mesh with awkward coordinates: values that do not print exactly in few digits.
Mesh awkward_mesh() {
  Mesh m = make_icosphere(1, 1.0 / 3.0, Vec3(1e-9, -12345.6789, 0.1));
  m.V(0, 0) = std::nextafter(1.0, 2.0);
  m.V(1, 1) = -0.0;
  m.V(2, 2) = 1e300;
  m.V(3, 0) = std::numeric_limits<double>::min();  // smallest normal double
  return m;
}

}  // namespace

TEST(WriteOff, RoundTripsEveryBit) {
  const Mesh m = awkward_mesh();
  const fs::path p = test::scratch_dir() / "awkward.off";
  write_off(p, m);
  const Mesh back = parse_off(p);
  EXPECT_EQ(back.F, m.F);
  for (Eigen::Index i = 0; i < m.V.size(); ++i)
    EXPECT_EQ(std::signbit(back.V.data()[i]), std::signbit(m.V.data()[i]));
  EXPECT_EQ(back.V, m.V);
}

TEST(WriteOff, SameMeshGivesSameBytesWithPlainHeader) {
  const Mesh m = make_capsule(1.0, 0.3, 0.1);
  const fs::path dir = test::scratch_dir();
  write_off(dir / "a.off", m);
  write_off(dir / "b.off", m);
  const std::string a = slurp(dir / "a.off");
  EXPECT_EQ(a, slurp(dir / "b.off"));
  EXPECT_EQ(a.rfind("OFF\n" + std::to_string(m.V.rows()) + " " + std::to_string(m.F.rows()) +
                        " 0\n",
                    0),
            0u);
  EXPECT_EQ(a.find('\r'), std::string::npos);
  EXPECT_EQ(a.back(), '\n');
}

TEST(WriteOff, ThrowsIoErrorNamingAnUnwritableFile) {
  const fs::path p = test::scratch_dir() / "missing-folder" / "x.off";
  try {
    write_off(p, make_icosphere(0));
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("x.off"), std::string::npos) << e.what();
  }
}

TEST(WriteOff, RejectsNonFiniteCoordinatesAndBadIndices) {
  const fs::path dir = test::scratch_dir();
  Mesh nan = make_icosphere(0);
  nan.V(3, 1) = std::nan("");
  EXPECT_THROW(write_off(dir / "nan.off", nan), InvalidInput);
  Mesh bad = make_icosphere(0);
  bad.F(2, 1) = static_cast<int>(bad.V.rows());
  EXPECT_THROW(write_off(dir / "bad.off", bad), InvalidInput);
  bad.F(2, 1) = -1;
  EXPECT_THROW(write_ply(dir / "bad.ply", bad), InvalidInput);
  EXPECT_FALSE(fs::exists(dir / "nan.off"));
}

TEST(WritePly, RoundTripsMeshAndFaceColours) {
  const Mesh m = awkward_mesh();
  FaceColors colors(m.F.rows(), 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    colors.row(f) << static_cast<unsigned char>(f % 256), static_cast<unsigned char>(255 - f % 256),
        static_cast<unsigned char>((7 * f) % 256);
  const fs::path p = test::scratch_dir() / "colored.ply";
  write_ply(p, m, colors);
  const Ply back = parse_ply(p);
  EXPECT_EQ(back.header.at(0), "ply");
  EXPECT_EQ(back.header.at(1), "format ascii 1.0");
  EXPECT_EQ(back.mesh.V, m.V);
  EXPECT_EQ(back.mesh.F, m.F);
  ASSERT_TRUE(back.colors);
  EXPECT_EQ(*back.colors, colors);
}

TEST(WritePly, WithoutColoursDeclaresNoColourProperties) {
  const Mesh m = make_icosphere(1);
  const fs::path p = test::scratch_dir() / "plain.ply";
  write_ply(p, m);
  const Ply back = parse_ply(p);
  EXPECT_FALSE(back.colors);
  EXPECT_EQ(back.mesh.F, m.F);
  EXPECT_EQ(back.mesh.V, m.V);
  const std::vector<std::string> expected = {"ply", "format ascii 1.0", "comment written by cosk",
                                             "element vertex 42", "property double x",
                                             "property double y", "property double z",
                                             "element face 80",
                                             "property list uchar int vertex_indices"};
  EXPECT_EQ(back.header, expected);
}

TEST(WritePly, RejectsColoursOfTheWrongSize) {
  const Mesh m = make_icosphere(0);
  const fs::path p = test::scratch_dir() / "wrong.ply";
  try {
    write_ply(p, m, FaceColors::Zero(m.F.rows() - 1, 3));
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("wrong.ply"), std::string::npos) << e.what();
  }
}
