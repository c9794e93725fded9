// Mesh-contraction skeleton (Au et al. 2008) and its connectivity surgery: cost on synthetic
// tripods of growing size and on Princeton meshes (when ../shared/data is present, or
// COSK_PSB_DIR names a folder holding <Category>/off/<id>.off).
//
//   mesh --> extract_skeleton_contraction --> resample_skeleton --> feature_transform
//   contracted mesh --> collapse_to_graph            (surgery alone, up to ~50k faces)
#include "../tests/skeleton/fixtures.h"
#include "../tests/support/read_off.h"

#include <cosk/skeleton/collapse_to_graph.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/synth/shapes.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace fs = std::filesystem;
using namespace cosk;

namespace {

std::optional<fs::path> psb_mesh(const std::string& category, int id) {
  const std::string file = std::to_string(id) + ".off";
  if (const char* dir = std::getenv("COSK_PSB_DIR")) {
    const fs::path p = fs::path(dir) / category / "off" / file;
    if (fs::exists(p)) return p;
  }
  const fs::path unpacked = fs::path(COSK_BINARY_DIR) / "data" / "psb" / category / "off" / file;
  if (fs::exists(unpacked)) return unpacked;
  const fs::path archive =
      fs::path(COSK_SOURCE_DIR).parent_path() / "shared" / "data" / "psb" / (category + ".tar.gz");
  if (!fs::exists(archive)) return std::nullopt;
  const fs::path root = fs::path(COSK_BINARY_DIR) / "data" / "psb";
  fs::create_directories(root);
  const std::string command = "tar -xzf '" + archive.string() + "' -C '" + root.string() + "'";
  if (std::system(command.c_str()) != 0 || !fs::exists(unpacked)) return std::nullopt;
  return unpacked;
}

void run_contraction(benchmark::State& state, const Mesh& mesh) {
  int64_t nodes = 0;
  for (auto _ : state) {
    const Skeleton s = extract_skeleton_contraction(mesh);
    nodes = s.nodes.rows();
    benchmark::DoNotOptimize(s.nodes.data());
  }
  state.counters["faces"] = static_cast<double>(mesh.F.rows());
  state.counters["nodes"] = static_cast<double>(nodes);
}

}  // namespace

static void BM_ContractionTripod(benchmark::State& state) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.01 * static_cast<double>(state.range(0)));
  run_contraction(state, mesh);
}
BENCHMARK(BM_ContractionTripod)->Arg(10)->Arg(7)->Arg(5)->Unit(benchmark::kMillisecond);

static void BM_ContractionPrinceton(benchmark::State& state, const std::string& category, int id) {
  const auto path = psb_mesh(category, id);
  if (!path) {
    state.SkipWithError("Princeton data not found");
    return;
  }
  run_contraction(state, test::read_off(*path));
}
BENCHMARK_CAPTURE(BM_ContractionPrinceton, FourLeg381, std::string("FourLeg"), 381)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ContractionPrinceton, Human1, std::string("Human"), 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ContractionPrinceton, Hand181, std::string("Hand"), 181)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ContractionPrinceton, Teddy161, std::string("Teddy"), 161)
    ->Unit(benchmark::kMillisecond);

// The connectivity surgery alone on a contracted tripod (vertices squashed onto the arms).
static void BM_CollapseToGraph(benchmark::State& state) {
  const double cell = 0.001 * static_cast<double>(state.range(0));
  const Mesh contracted = test::contracted_tripod(make_tripod(1.0, 0.22, cell), 1.0);
  int64_t nodes = 0;
  for (auto _ : state) {
    const Skeleton s = collapse_to_graph(contracted);
    nodes = s.nodes.rows();
    benchmark::DoNotOptimize(s.nodes.data());
  }
  state.counters["faces"] = static_cast<double>(contracted.F.rows());
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_CollapseToGraph)->Arg(70)->Arg(40)->Arg(28)->Unit(benchmark::kMillisecond);

// Resampling and feature transform after the surgery (the steps every skeletoniser shares).
static void BM_ResampleAndFeatureTransform(benchmark::State& state) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.04);
  const Skeleton raw = collapse_to_graph(test::contracted_tripod(mesh, 1.0));
  for (auto _ : state) {
    const Skeleton s = feature_transform(mesh, resample_skeleton(raw, {.target_edges = 100}));
    benchmark::DoNotOptimize(s.face_to_edge.data());
  }
  state.counters["faces"] = static_cast<double>(mesh.F.rows());
}
BENCHMARK(BM_ResampleAndFeatureTransform)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
