// read_mesh: every format and variant reads the same mesh; every kind of bad input throws
// InvalidInput whose message starts with the file name; mutated files never crash the readers.

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/synth/shapes.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <bit>
#include <cctype>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace cosk;

namespace {

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path path = test::scratch_dir() / name;
  write_bytes(path, bytes);
  return path;
}

std::string to_off(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << m.V.rows() << ' ' << m.F.rows() << " 0\n";
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) s << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) s << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  return s.str();
}

std::string to_obj(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) s << "v " << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    s << "f " << m.F(f, 0) + 1 << ' ' << m.F(f, 1) + 1 << ' ' << m.F(f, 2) + 1 << '\n';
  return s.str();
}

template <class T>
void put(std::string& out, T value, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (big != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(b, sizeof(T));
}

/// PLY with double coordinates and an extra property and element to skip.
std::string to_ply(const Mesh& m, const std::string& format) {
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\ncomment written by the test\n"
    << "element vertex " << m.V.rows() << "\nproperty double x\nproperty double y\nproperty double z\n"
    << "property uchar quality\n"
    << "element face " << m.F.rows() << "\nproperty list uchar int vertex_indices\nproperty float w\n"
    << "element extra 1\nproperty list ushort short stuff\nend_header\n";
  std::string out = h.str();
  if (format == "ascii") {
    std::ostringstream s;
    s.precision(17);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) s << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << " 7\n";
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      s << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << " 0.5\n";
    s << "2 -1 1\n";
    return out + s.str();
  }
  const bool big = format == "binary_big_endian";
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    for (int k = 0; k < 3; ++k) put<double>(out, m.V(v, k), big);
    put<std::uint8_t>(out, 7, big);
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    put<std::uint8_t>(out, 3, big);
    for (int k = 0; k < 3; ++k) put<std::int32_t>(out, m.F(f, k), big);
    put<float>(out, 0.5f, big);
  }
  put<std::uint16_t>(out, 2, big);
  put<std::int16_t>(out, -1, big);
  put<std::int16_t>(out, 1, big);
  return out;
}

std::string to_stl_ascii(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "solid test shape\n";
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
      s << "      vertex " << m.V(m.F(f, k), 0) << ' ' << m.V(m.F(f, k), 1) << ' ' << m.V(m.F(f, k), 2) << '\n';
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid test shape\n";
  return s.str();
}

std::string to_stl_binary(const Mesh& m, const std::string& header = "binary") {
  std::string out = header;
  out.resize(80, ' ');
  put<std::uint32_t>(out, static_cast<std::uint32_t>(m.F.rows()), false);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) put<float>(out, 0.0f, false);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(m.V(m.F(f, c), k)), false);
    put<std::uint16_t>(out, 0, false);
  }
  return out;
}

/// An icosphere with coordinates exactly representable as floats (so STL round-trips exactly).
Mesh float_sphere() {
  Mesh m = make_icosphere(2);
  for (Eigen::Index i = 0; i < m.V.size(); ++i) m.V.data()[i] = static_cast<float>(m.V.data()[i]);
  return m;
}

void expect_same(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F.rows(), b.F.rows());
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(a.V, b.V);
}

/// Asserts that reading `path` throws InvalidInput starting with the file name and containing
/// `needle`.
void expect_invalid(const fs::path& path, const std::string& needle, const ReadMeshParams& params = {}) {
  SCOPED_TRACE(path.filename().string());
  try {
    (void)read_mesh(path, params);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.filename().string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what << "\n  expected to contain: " << needle;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message must be one line: " << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

const std::string tetra_off =
    "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

}  // namespace

TEST(ReadMesh, ReadsOff) {
  const Mesh m = make_icosphere(2);
  expect_same(read_mesh(write("sphere.off", to_off(m))), m);
}

TEST(ReadMesh, ReadsObj) {
  const Mesh m = make_icosphere(2);
  expect_same(read_mesh(write("sphere.obj", to_obj(m))), m);
}

TEST(ReadMesh, ReadsPlyAsciiLittleAndBigEndian) {
  const Mesh m = make_icosphere(2);
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    expect_same(read_mesh(write(format + ".ply", to_ply(m, format))), m);
  }
}

TEST(ReadMesh, ReadsStlAsciiAndBinaryAndWeldsCorners) {
  const Mesh m = float_sphere();
  std::string upper = to_stl_ascii(m);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const auto& [name, bytes] : {std::pair<std::string, std::string>{"a.stl", to_stl_ascii(m)},
                                    {"upper.stl", "\xEF\xBB\xBF" + upper},
                                    {"b.stl", to_stl_binary(m)},
                                    {"solid_header.stl", to_stl_binary(m, "solid but binary")}}) {
    SCOPED_TRACE(name);
    const Mesh r = read_mesh(write(name, bytes));
    EXPECT_EQ(r.V.rows(), m.V.rows());  // welded back to the shared vertices
    ASSERT_EQ(r.F.rows(), m.F.rows());
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(r.V.row(r.F(f, c)), m.V.row(m.F(f, c)));
    EXPECT_NO_THROW(validate_mesh(r, name));
  }
}

TEST(ReadMesh, ExtensionIsCaseInsensitive) {
  const Mesh m = make_icosphere(1);
  expect_same(read_mesh(write("UPPER.OFF", to_off(m))), m);
  expect_same(read_mesh(write("Mixed.Obj", to_obj(m))), m);
}

TEST(ReadMesh, AcceptsBomCrlfTabsCommentsAndCountsOnTheHeaderLine) {
  const Mesh plain = read_mesh(write("plain.off", tetra_off));
  const std::string awkward =
      "\xEF\xBB\xBF# comment before the header\r\nOFF 4 4 0 # counts on the header line\r\n"
      "\r\n\t0\t0 0\r\n+1 0 0\r\n0 1.0e0 0 # colour-less\r\n0 0 1 0.5 0.5 0.5\r\n"
      "3 0 2 1 255 0 0\r\n3\t0 1 3\r\n# between faces\r\n3 0 3 2\r\n3 1 2 3";
  expect_same(read_mesh(write("awkward.off", awkward)), plain);
  const std::string cr_only = "OFF\r4 4 0\r0 0 0\r1 0 0\r0 1 0\r0 0 1\r3 0 2 1\r3 0 1 3\r3 0 3 2\r3 1 2 3\r";
  expect_same(read_mesh(write("cr.off", cr_only)), plain);
  const std::string obj = "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0\r\nv\t0 1 0\r\nv 0 0 1 # apex\r\n"
                          "f 1 3 2\r\nf 1/1 2/2 4/3\r\nf 1//1 4//1 3//1\r\nf -3 -2 -1\r\n";
  expect_same(read_mesh(write("awkward.obj", obj)), plain);
}

TEST(ReadMesh, OffVariantsWithColoursAndNormals) {
  const std::string coff = "COFF\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n0 0 1 1 0 0 1\n"
                           "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  expect_same(read_mesh(write("c.off", coff)), read_mesh(write("plain.off", tetra_off)));
}

TEST(ReadMesh, PolygonsAreFanTriangulated) {
  const std::string cube =
      "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const Mesh m = read_mesh(write("cube.off", cube));
  ASSERT_EQ(m.F.rows(), 12);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 3, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 1));
  const Mesh clean = validate_mesh(m, "cube.off");
  EXPECT_EQ(clean.F.rows(), 12);
}

TEST(ReadMesh, ObjNegativeIndicesAreRelative) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -1 -2\nv 0 0 1\nf -4 -3 -1\nf 1 4 3\nf 2 3 4\n";
  const Mesh m = read_mesh(write("rel.obj", obj));
  ASSERT_EQ(m.F.rows(), 4);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 2, 1));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 1, 3));
}

TEST(ReadMesh, MissingFileFolderAndUnknownExtension) {
  const fs::path dir = test::scratch_dir();
  expect_invalid(dir / "absent.off", "no such file");
  fs::create_directories(dir / "folder.off");
  expect_invalid(dir / "folder.off", "folder");
  expect_invalid(write("shape.xyz", tetra_off), "unknown extension");
  expect_invalid(write("shape", tetra_off), "unknown extension");
}

TEST(ReadMesh, WrongExtensionIsReportedWithAHint) {
  const Mesh m = make_icosphere(1);
  expect_invalid(write("really_ply.off", to_ply(m, "ascii")), "looks like a .ply file");
  expect_invalid(write("really_off.stl", to_off(m)), "looks like a .off file");
}

TEST(ReadMesh, NonRegularFilesAreRejectedWithoutBlocking) {
  const fs::path fifo = test::scratch_dir() / "pipe.off";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_invalid(fifo, "not a regular file");
}

TEST(ReadMesh, EmptyAndWhitespaceFiles) {
  for (const std::string ext : {".off", ".obj", ".ply", ".stl"}) {
    expect_invalid(write("empty" + ext, ""), "empty file");
    expect_invalid(write("blank" + ext, " \n\t\r\n"), "");
  }
}

TEST(ReadMesh, TruncatedFilesOfEveryFormat) {
  expect_invalid(write("t.off", tetra_off.substr(0, tetra_off.size() - 16)), "truncated");
  const Mesh m = make_icosphere(1);
  const std::string le = to_ply(m, "binary_little_endian");
  expect_invalid(write("t.ply", le.substr(0, le.size() - 40)), "truncated");
  const std::string stl = to_stl_binary(m);
  expect_invalid(write("t.stl", stl.substr(0, stl.size() - 10)), "truncated");
  const std::string ascii = to_stl_ascii(m);
  expect_invalid(write("ta.stl", ascii.substr(0, ascii.size() / 2)), "truncated");
  expect_invalid(write("h.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "end_header");
}

TEST(ReadMesh, AbsurdHeaderCountsFailWithoutAllocating) {
  expect_invalid(write("big.off", "OFF\n2000000000 2000000000 0\n0 0 0\n"), "limit");
  expect_invalid(write("lie.off", "OFF\n9000000 9000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "truncated");
  expect_invalid(write("big.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3000000000\n"
                                  "property float x\nproperty float y\nproperty float z\nend_header\n"),
                 "absurd");
  std::string stl(80, ' ');
  put<std::uint32_t>(stl, 3000000000u, false);
  expect_invalid(write("big.stl", stl + std::string(50, '\0')), "limit");
  expect_invalid(write("neg.off", "OFF\n-3 1 0\n"), "negative");
  expect_invalid(write("limit.off", to_off(make_icosphere(1))), "limit", {.max_faces = 10});
  expect_invalid(write("limitv.obj", to_obj(make_icosphere(1))), "limit", {.max_vertices = 10});
  expect_invalid(write("bytes.off", to_off(make_icosphere(1))), "max_file_bytes", {.max_file_bytes = 100});
}

TEST(ReadMesh, CountsThatDoNotMatchTheContent) {
  expect_invalid(write("more.off", tetra_off + "3 0 1 2\n"), "counts do not match");
  expect_invalid(write("fewer.off", "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
                 "truncated");
  const Mesh m = make_icosphere(1);
  expect_invalid(write("extra.ply", to_ply(m, "binary_little_endian") + "junkjunk"), "counts do not match");
  expect_invalid(write("extra.stl", to_stl_binary(m) + "junk"), "counts do not match");
  expect_invalid(write("corners.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 1 2\n"), "lists 3");
}

TEST(ReadMesh, NanAndInfiniteCoordinates) {
  expect_invalid(write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), "NaN");
  expect_invalid(write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n"), "NaN or infinite");
  expect_invalid(write("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1e400 0\nf 1 2 3\n"), "infinite");
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, std::numeric_limits<float>::quiet_NaN(), 0.f}) put<float>(ply, v, false);
  put<std::uint8_t>(ply, 3, false);
  for (std::uint32_t i : {0u, 1u, 2u}) put<std::uint32_t>(ply, i, false);
  expect_invalid(write("nan.ply", ply), "NaN");
  Mesh m = float_sphere();
  m.V(3, 1) = std::numeric_limits<double>::infinity();
  expect_invalid(write("inf.stl", to_stl_binary(m)), "NaN or infinite");
}

TEST(ReadMesh, IndicesOutOfRangeNegativeOrZero) {
  expect_invalid(write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "out of range");
  expect_invalid(write("neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "negative");
  expect_invalid(write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "out of range");
  expect_invalid(write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "index 0");
  expect_invalid(write("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), "relative");
  expect_invalid(write("range.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                 "out of range");
  expect_invalid(write("neg.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
                 "negative");
}

TEST(ReadMesh, NoFacesAndShortFaces) {
  expect_invalid(write("nf.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
  expect_invalid(write("nf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  expect_invalid(write("nv.obj", "# nothing but a comment\n"), "no vertices");
  expect_invalid(write("nf.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
                 "no faces");
  expect_invalid(write("nf.stl", "solid empty\nendsolid empty\n"), "no faces");
  expect_invalid(write("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "2 corners");
  expect_invalid(write("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), "2 corners");
}

TEST(ReadMesh, BinaryGarbageAndUnreadableBytes) {
  std::mt19937 random(7);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(random());
  for (const std::string ext : {".off", ".obj", ".ply", ".stl"}) expect_invalid(write("garbage" + ext, garbage), "");
  const std::string nul("OFF\n3 1 0\n0 0 0\n1 0\0 0\n0 1 0\n3 0 1 2\n", 37);
  ASSERT_EQ(nul.back(), '\n');
  expect_invalid(write("nul.off", nul), "unreadable bytes");
  expect_invalid(write("nul.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n\x01\x02\nf 1 2 3\n", 35)), "unreadable bytes");
  expect_invalid(write("text.stl", "this is some text, not a mesh at all; it is long enough to look like a header.\n"),
                 "not an STL");
  expect_invalid(write("word.off", "hello\n"), "not an OFF file");
  expect_invalid(write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n"), "bad coordinate");
  expect_invalid(write("fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"), "unknown PLY format");
  expect_invalid(write("bin.off", "OFF BINARY\n3 1 0\n"), "binary OFF");
}

TEST(ReadMesh, ReadsTheGoodCorpus) {
  for (const auto& entry : fs::directory_iterator(fs::path(COSK_TEST_DATA_DIR) / "good")) {
    SCOPED_TRACE(entry.path().filename().string());
    const Mesh m = read_mesh(entry.path());
    EXPECT_GE(m.F.rows(), 4);
    EXPECT_NO_THROW(validate_mesh(m, entry.path().filename().string()));
  }
}

TEST(ReadMesh, ReadsPrincetonMeshes) {
  const auto meshes = test::psb_meshes("FourLeg", {381, 382});
  COSK_SKIP_WITHOUT(meshes, "Princeton FourLeg");
  for (const fs::path& path : *meshes) {
    const Mesh m = read_mesh(path);
    EXPECT_GT(m.F.rows(), 1000);
    EXPECT_EQ(m.V.rows(), std::stoll(read_bytes(path).substr(4, 20)));
  }
}

// Property: whatever prefix or byte mutation of a valid file is read, the reader returns a mesh
// with in-range indices and finite coordinates or throws InvalidInput naming the file.
TEST(ReadMesh, MutatedFilesNeverCrash) {
  const Mesh m = make_icosphere(0);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"m.off", to_off(m)},
      {"m.obj", to_obj(m)},
      {"a.ply", to_ply(m, "ascii")},
      {"l.ply", to_ply(m, "binary_little_endian")},
      {"b.ply", to_ply(m, "binary_big_endian")},
      {"a.stl", to_stl_ascii(m)},
      {"b.stl", to_stl_binary(m)}};
  std::mt19937 random(2024);
  const fs::path dir = test::scratch_dir();
  int accepted = 0, rejected = 0;
  for (const auto& [name, bytes] : files) {
    std::vector<std::string> variants;
    for (std::size_t cut = 0; cut < bytes.size(); cut += 1 + bytes.size() / 60) variants.push_back(bytes.substr(0, cut));
    for (int k = 0; k < 60; ++k) {
      std::string mutated = bytes;
      for (int j = 0; j < 1 + k % 4; ++j)
        mutated[random() % mutated.size()] = static_cast<char>(random());
      variants.push_back(mutated);
    }
    for (const std::string& variant : variants) {
      const fs::path path = dir / name;
      write_bytes(path, variant);
      try {
        const Mesh r = read_mesh(path);
        ++accepted;
        ASSERT_TRUE(r.V.allFinite());
        ASSERT_GT(r.F.rows(), 0);
        ASSERT_GE(r.F.minCoeff(), 0);
        ASSERT_LT(r.F.maxCoeff(), r.V.rows());
      } catch (const InvalidInput& e) {
        ++rejected;
        ASSERT_EQ(std::string(e.what()).rfind(name + ": ", 0), 0u) << e.what();
      }
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(accepted, 0);
}
