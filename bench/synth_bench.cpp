// Cost of the synthetic shapes: polygonisation of a fixture at several resolutions, and whole
// synthetic families generated with 1..N worker threads (members are independent, so the
// parallel run should approach N times faster; the results are identical).
#include <cosk/synth/shapes.h>
#include <cosk/synth/synth_family.h>

#include <benchmark/benchmark.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

static void BM_PolygonizeTripod(benchmark::State& state) {
  const double cell = 0.2 / static_cast<double>(state.range(0));
  int64_t faces = 0;
  for (auto _ : state) faces = cosk::make_tripod(1.0, 0.22, cell).F.rows();
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_PolygonizeTripod)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

// range(0): family, range(1): worker threads. Four members per family.
static void BM_SynthFamily(benchmark::State& state) {
  const auto family = static_cast<cosk::SynthFamily>(state.range(0));
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                    static_cast<size_t>(state.range(1)));
  int64_t faces = 0;
  for (auto _ : state) {
    faces = 0;
    for (const auto& shape : cosk::synth_family({.family = family, .count = 4}))
      faces += shape.mesh.F.rows();
  }
  state.SetLabel(std::string(cosk::to_string(family)));
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["faces_per_s"] =
      benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate);
}
static void synth_family_args(benchmark::internal::Benchmark* b) {
  const int max_threads = oneapi::tbb::info::default_concurrency();
  for (cosk::SynthFamily f : cosk::synth_families)
    for (int threads = 1; threads <= max_threads; threads *= 2)
      b->Args({static_cast<int>(f), threads});
}
BENCHMARK(BM_SynthFamily)->Apply(synth_family_args)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
