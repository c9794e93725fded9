// Polygonisation cost of the fixture shapes at several resolutions.
#include <cosk/synth/shapes.h>

#include <benchmark/benchmark.h>

static void BM_PolygonizeTripod(benchmark::State& state) {
  const double cell = 0.2 / static_cast<double>(state.range(0));
  int64_t faces = 0;
  for (auto _ : state) faces = cosk::make_tripod(1.0, 0.22, cell).F.rows();
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_PolygonizeTripod)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
