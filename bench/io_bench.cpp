// Mesh input and validation cost: read_mesh (OFF ascii, binary STL with welding) against
// OpenMesh's reader on the same file, and validate_mesh / mesh_info on clean and scrambled
// icospheres of 5k to 330k faces (validation must stay O(F log F)).

#include <cosk/io/read_mesh.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/synth/shapes.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;

namespace {

fs::path data_dir() {
  const fs::path dir = fs::path(COSK_BINARY_DIR) / "bench-data";
  fs::create_directories(dir);
  return dir;
}

fs::path sphere_file(int subdivisions, const std::string& ext) {
  const fs::path path = data_dir() / ("sphere" + std::to_string(subdivisions) + ext);
  if (fs::exists(path)) return path;
  const cosk::Mesh m = cosk::make_icosphere(subdivisions);
  std::ofstream out(path, std::ios::binary);
  if (ext == ".off") {
    out.precision(9);
    out << "OFF\n" << m.V.rows() << ' ' << m.F.rows() << " 0\n";
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) out << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  } else {  // binary STL, little-endian hosts
    std::string header(80, ' ');
    out.write(header.data(), 80);
    const auto n = static_cast<std::uint32_t>(m.F.rows());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      float record[12] = {};
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) record[3 + 3 * c + k] = static_cast<float>(m.V(m.F(f, c), k));
      out.write(reinterpret_cast<const char*>(record), sizeof record);
      out.write("\0\0", 2);
    }
  }
  return path;
}

void BM_ReadOff(benchmark::State& state) {
  const fs::path path = sphere_file(static_cast<int>(state.range(0)), ".off");
  std::int64_t faces = 0;
  for (auto _ : state) faces = cosk::read_mesh(path).F.rows();
  state.counters["faces"] = static_cast<double>(faces);
}

void BM_ReadOffOpenMesh(benchmark::State& state) {
  const fs::path path = sphere_file(static_cast<int>(state.range(0)), ".off");
  std::int64_t faces = 0;
  for (auto _ : state) {
    OpenMesh::TriMesh_ArrayKernelT<> mesh;
    if (!OpenMesh::IO::read_mesh(mesh, path.string())) state.SkipWithError("OpenMesh failed");
    faces = static_cast<std::int64_t>(mesh.n_faces());
  }
  state.counters["faces"] = static_cast<double>(faces);
}

void BM_ReadBinaryStl(benchmark::State& state) {
  const fs::path path = sphere_file(static_cast<int>(state.range(0)), ".stl");
  std::int64_t vertices = 0;
  for (auto _ : state) vertices = cosk::read_mesh(path).V.rows();
  state.counters["vertices"] = static_cast<double>(vertices);
}

void BM_ReadBinaryStlOpenMesh(benchmark::State& state) {
  const fs::path path = sphere_file(static_cast<int>(state.range(0)), ".stl");
  std::int64_t vertices = 0;
  for (auto _ : state) {
    OpenMesh::TriMesh_ArrayKernelT<> mesh;
    if (!OpenMesh::IO::read_mesh(mesh, path.string())) state.SkipWithError("OpenMesh failed");
    vertices = static_cast<std::int64_t>(mesh.n_vertices());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}

void BM_ValidateClean(benchmark::State& state) {
  const cosk::Mesh m = cosk::make_icosphere(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cosk::validate_mesh(m, "sphere"));
  state.counters["faces"] = static_cast<double>(m.F.rows());
  state.SetComplexityN(m.F.rows());
}

/// Orientation scrambled, a duplicate of every tenth face, faces shuffled: every repair runs.
void BM_ValidateScrambled(benchmark::State& state) {
  cosk::Mesh m = cosk::make_icosphere(static_cast<int>(state.range(0)));
  std::mt19937 random(1);
  const auto n = m.F.rows();
  m.F.conservativeResize(n + n / 10, 3);
  for (Eigen::Index f = 0; f < n / 10; ++f) m.F.row(n + f) = m.F.row(10 * f);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (random() % 2) std::swap(m.F(f, 1), m.F(f, 2));
  for (auto _ : state) benchmark::DoNotOptimize(cosk::validate_mesh(m, "sphere"));
  state.counters["faces"] = static_cast<double>(m.F.rows());
}

void BM_MeshInfo(benchmark::State& state) {
  const cosk::Mesh m = cosk::make_icosphere(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cosk::mesh_info(m));
  state.counters["faces"] = static_cast<double>(m.F.rows());
}

}  // namespace

// Subdivisions 4..7: 5120, 20480, 81920, 327680 faces.
BENCHMARK(BM_ReadOff)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadOffOpenMesh)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadBinaryStl)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadBinaryStlOpenMesh)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateClean)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateScrambled)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshInfo)->DenseRange(4, 7)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
