// Heat-method geodesics and the three geodesic descriptors (AGD, GB, SC) on Princeton meshes of
// 10k-50k faces: precomputation, one solve, each descriptor alone, the three together from one
// factorisation, and (when CGAL is installed) CGAL's sdf_values on the same mesh, the time
// budget for all five descriptors. Single-threaded unless the name says /threads:2.
//
//   ./build/bench/bench_geodesics --benchmark_counters_tabular=true
//
// Meshes come from $COSK_DATA_DIR/psb or <repo>/../shared/data/psb, unpacked into the build tree.

#include <cosk/descriptors/compute_agd.h>
#include <cosk/descriptors/compute_geodesic_descriptors.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/descriptors/compute_shape_context.h>
#include <cosk/descriptors/heat_geodesics.h>

#include <cosk/io/read_mesh.h>

#include <benchmark/benchmark.h>

#include <oneapi/tbb/global_control.h>

#ifdef COSK_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>
#endif

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace cosk;

namespace {

struct MeshId {
  const char* category;
  int id;
};
// 13.7k, 25.3k, 30.5k and 51.0k faces.
const std::vector<MeshId> kMeshes = {{"Ant", 84}, {"Teddy", 167}, {"Human", 16}, {"Armadillo", 284}};

// Empty when the file is missing or malformed (the benchmark then skips the mesh).
Mesh read_off(const fs::path& path) {
  try {
    return cosk::read_mesh(path);
  } catch (const std::exception&) {
    return {};
  }
}

// The mesh, or an empty one when the data is absent (the benchmark then skips).
const Mesh& mesh_at(int index) {
  static std::map<int, Mesh> cache;
  if (auto it = cache.find(index); it != cache.end()) return it->second;
  const MeshId& m = kMeshes[static_cast<size_t>(index)];
  const char* env = std::getenv("COSK_DATA_DIR");
  const fs::path data = env ? fs::path(env) : fs::path(COSK_SOURCE_DIR).parent_path() / "shared" / "data";
  const fs::path root = fs::path(COSK_BINARY_DIR) / "bench_data" / "psb";
  const fs::path off = root / m.category / "off" / (std::to_string(m.id) + ".off");
  if (!fs::exists(off) && fs::exists(data / "psb" / (std::string(m.category) + ".tar.gz"))) {
    fs::create_directories(root);
    const std::string cmd = "tar -xzf '" + (data / "psb" / (std::string(m.category) + ".tar.gz")).string() +
                            "' -C '" + root.string() + "'";
    if (std::system(cmd.c_str()) != 0) fs::remove_all(root / m.category);
  }
  return cache[index] = fs::exists(off) ? read_off(off) : Mesh{};
}

bool prepare(benchmark::State& state, const Mesh& mesh) {
  if (mesh.F.rows() == 0) {
    state.SkipWithError("Princeton data not found (set COSK_DATA_DIR)");
    return false;
  }
  const MeshId& m = kMeshes[static_cast<size_t>(state.range(0))];
  state.SetLabel(std::string(m.category) + "/" + std::to_string(m.id));
  state.counters["faces"] = static_cast<double>(mesh.F.rows());
  return true;
}

oneapi::tbb::global_control threads(int n) {
  return oneapi::tbb::global_control(oneapi::tbb::global_control::max_allowed_parallelism,
                                     static_cast<size_t>(n));
}

void BM_HeatPrecompute(benchmark::State& state) {
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  for (auto _ : state) benchmark::DoNotOptimize(precompute_heat_geodesics(mesh));
}

void BM_HeatSolveOneSource(benchmark::State& state) {
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  const HeatGeodesicSolver solver = precompute_heat_geodesics(mesh);
  int source = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(heat_geodesic_distance(solver, std::span(&source, 1)));
    source = (source + 997) % static_cast<int>(mesh.V.rows());
  }
}

void BM_Agd(benchmark::State& state) {
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  auto limit = threads(1);
  for (auto _ : state) benchmark::DoNotOptimize(compute_agd(mesh));
}

void BM_GeodesicToBase(benchmark::State& state) {
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  auto limit = threads(1);
  for (auto _ : state) benchmark::DoNotOptimize(compute_geodesic_to_base(mesh));
}

void BM_ShapeContext(benchmark::State& state) {
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  auto limit = threads(1);
  for (auto _ : state) benchmark::DoNotOptimize(compute_shape_context(mesh));
}

void BM_GeodesicDescriptors(benchmark::State& state) {
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  auto limit = threads(static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(compute_geodesic_descriptors(mesh));
}

#ifdef COSK_HAVE_CGAL
void BM_CgalSdf(benchmark::State& state) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  const Mesh& mesh = mesh_at(static_cast<int>(state.range(0)));
  if (!prepare(state, mesh)) return;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    v.push_back(sm.add_vertex(K::Point_3(mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2))));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    sm.add_face(v[static_cast<size_t>(mesh.F(f, 0))], v[static_cast<size_t>(mesh.F(f, 1))],
                v[static_cast<size_t>(mesh.F(f, 2))]);
  auto sdf = sm.add_property_map<SurfaceMesh::Face_index, double>("f:sdf").first;
  for (auto _ : state) benchmark::DoNotOptimize(CGAL::sdf_values(sm, sdf));
}
#endif

void mesh_args(benchmark::internal::Benchmark* b) {
  for (int i = 0; i < static_cast<int>(kMeshes.size()); ++i) b->Arg(i);
}
void mesh_thread_args(benchmark::internal::Benchmark* b) {
  for (int i = 0; i < static_cast<int>(kMeshes.size()); ++i)
    for (int t : {1, 2}) b->Args({i, t});
}

}  // namespace

BENCHMARK(BM_HeatPrecompute)->Apply(mesh_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeatSolveOneSource)->Apply(mesh_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Agd)->Apply(mesh_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeodesicToBase)->Apply(mesh_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShapeContext)->Apply(mesh_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeodesicDescriptors)->Apply(mesh_thread_args)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef COSK_HAVE_CGAL
BENCHMARK(BM_CgalSdf)->Apply(mesh_args)->Unit(benchmark::kMillisecond);
#endif

BENCHMARK_MAIN();
