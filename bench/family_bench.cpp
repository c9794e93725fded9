// Family clustering (affinities -> AASC -> k-means) on synthetic planted histograms of 2k, 20k
// and 100k skeleton edges (100 edges per shape, 4 parts, one pure-noise descriptor), with the
// refinement's default covariance pooling (second argument 1) and without it (0), and the
// affinity stage alone, dense vs kNN-sparse at 2k edges. Reports peak resident memory
// (ru_maxrss, MiB) of the process after each case; CPU time is the whole process's (all threads).
// Run in Release:
//   build/bench/bench_family --benchmark_filter='ClusterFamily/2000/'   (2k; 20000/, 100000/)
//   build/bench/bench_family --benchmark_filter='Affinities|Aasc'       (dense vs sparse at 2k)
#include <cosk/family/aasc.h>
#include <cosk/family/cluster_family.h>
#include <cosk/family/compute_affinities.h>

#include "../tests/family/planted_histograms.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

cosk::test::PlantedFamily family_of(int edges) {
  return cosk::test::make_planted_family({.shapes = edges / 100, .edges_per_shape = 100,
                                          .parts = 4, .jitter = 0.04, .noise_descriptor = 2});
}

void BM_ClusterFamily(benchmark::State& state) {
  const cosk::test::PlantedFamily fam = family_of(static_cast<int>(state.range(0)));
  cosk::FamilyClustering fc;
  for (auto _ : state) {
    cosk::ClusterParams params{.parts = 4};
    params.refinement.covariance_pooling = static_cast<double>(state.range(1));  // 0: baseline
    fc = cosk::cluster_family(fam.shapes, params);
    benchmark::DoNotOptimize(fc.edge_labels.data());
  }
  std::vector<int> pred, truth;
  for (size_t s = 0; s < fam.shapes.size(); ++s)
    for (Eigen::Index e = 0; e < fc.edge_labels[s].size(); ++e) {
      pred.push_back(fc.edge_labels[s](e));
      truth.push_back(fam.truth[s][static_cast<size_t>(e)]);
    }
  state.counters["edges"] = static_cast<double>(state.range(0));
  state.counters["purity"] = cosk::test::purity(pred, truth, 4, 4);
  state.counters["iterations"] = fc.iterations;
  state.counters["alpha_noise"] = fc.alpha[2];
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_ClusterFamily)
    ->ArgsProduct({{2000, 20000, 100000}, {1, 0}})  // edges; covariance pooling (default 1, or 0)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

void BM_Affinities(benchmark::State& state) {
  const Eigen::MatrixXd rows = cosk::test::stacked_rows(family_of(2000));
  const int dense_max_rows = state.range(0) != 0 ? 3000 : 0;
  for (auto _ : state) {
    const cosk::Affinities A = cosk::compute_affinities(rows, {.dense_max_rows = dense_max_rows});
    benchmark::DoNotOptimize(A.rows);
  }
  state.SetLabel(state.range(0) != 0 ? "dense" : "knn-sparse");
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_Affinities)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// AASC alone on the same 2k edges, dense vs kNN-sparse affinities.
void BM_Aasc(benchmark::State& state) {
  const Eigen::MatrixXd rows = cosk::test::stacked_rows(family_of(2000));
  const cosk::Affinities A =
      cosk::compute_affinities(rows, {.dense_max_rows = state.range(0) != 0 ? 3000 : 0});
  int iterations = 0;
  for (auto _ : state) iterations = cosk::aasc(A, {.clusters = 4}).iterations;
  state.SetLabel(state.range(0) != 0 ? "dense" : "knn-sparse");
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_Aasc)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
