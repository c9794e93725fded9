// The family pipeline: the sequential reference vs the flow graph on the same synthetic family,
// at 1..N threads, and how the cost grows with the family size (4..64 shapes).
// Counters: shapes/s, and (for the graph) the share of busy time per stage.
//
// Reference point (paper Sec. 5): about 8 minutes end to end for 20 shapes on a 4 GHz i7.

#include <cosk/cosk.h>

#include <benchmark/benchmark.h>
#include <oneapi/tbb/global_control.h>

#include <map>

namespace fs = std::filesystem;

namespace {

// `count` synthetic quadrupeds written once as OFF files under the build tree.
std::vector<fs::path> family_files(int count) {
  static std::map<int, std::vector<fs::path>> cache;
  if (auto it = cache.find(count); it != cache.end()) return it->second;
  const fs::path dir = fs::path(COSK_BINARY_DIR) / "bench_data" / ("quadrupeds_" + std::to_string(count));
  fs::create_directories(dir);
  std::vector<fs::path> files;
  for (const cosk::SynthShape& shape : cosk::synth_family({.family = cosk::SynthFamily::quadruped, .count = count, .seed = 11})) {
    files.push_back(dir / (shape.name + ".off"));
    if (!fs::exists(files.back())) cosk::write_off(files.back(), shape.mesh);
  }
  return cache[count] = files;
}

cosk::PipelineParams params() {
  cosk::PipelineParams p;
  p.parts = 5;
  return p;
}

void report(benchmark::State& state, const cosk::FamilyResult& result, int shapes) {
  state.counters["shapes_per_s"] = benchmark::Counter(static_cast<double>(shapes) * state.iterations(),
                                                      benchmark::Counter::kIsRate);
  double busy = 0;
  for (const auto& [stage, s] : result.stage_seconds) busy += s;
  for (const auto& [stage, s] : result.stage_seconds)
    if (busy > 0 && s / busy > 0.01) state.counters["share_" + stage] = s / busy;
}

void BM_Sequential(benchmark::State& state) {
  const int shapes = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto files = family_files(shapes);
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  cosk::FamilyResult result;
  for (auto _ : state) result = cosk::run_family_sequential(files, params());
  report(state, result, shapes);
}

void BM_FlowGraph(benchmark::State& state) {
  const int shapes = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto files = family_files(shapes);
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  cosk::FamilyResult result;
  for (auto _ : state) result = cosk::run_family_pipeline(files, params(), {.threads = threads});
  report(state, result, shapes);
}

}  // namespace

// Same family (8 shapes), sequential vs graph, 1 and 2 threads: the speedup is the ratio.
BENCHMARK(BM_Sequential)->Args({8, 1})->Args({8, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_FlowGraph)->Args({8, 1})->Args({8, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
// Growth with the family size on the graph at all cores.
BENCHMARK(BM_FlowGraph)->Args({4, 2})->Args({16, 2})->Args({64, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
