// Report costs: render_mesh (20k-face sphere, 260 px, skeleton overlay) + encode_png, and the
// 2-D embedding of the spectral rows (t-SNE at 500/1000/2000 points vs PCA), at 1 and 2 threads.
//
//   bench/bench_report --benchmark_filter=Render     (per image)
//   bench/bench_report --benchmark_filter=Embedding  (per family plot)

#include <cosk/io/write_image.h>
#include <cosk/report/embedding_2d.h>
#include <cosk/report/render_mesh.h>
#include <cosk/synth/shapes.h>

#include <benchmark/benchmark.h>
#include <oneapi/tbb/global_control.h>

#include <random>

namespace {

using namespace cosk;

void BM_RenderMesh(benchmark::State& state) {
  const Mesh mesh = make_icosphere(5);  // 20480 faces, a Princeton-sized mesh
  Eigen::VectorXi labels(mesh.F.rows());
  for (Eigen::Index f = 0; f < labels.size(); ++f) labels(f) = static_cast<int>(f % 4);
  Skeleton skel;
  skel.nodes = MatX3d::Random(101, 3) * 0.5;
  skel.edges.resize(100, 2);
  for (int e = 0; e < 100; ++e) skel.edges.row(e) << e, e + 1;
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                    static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    const Image im = render_mesh(mesh, {.face_labels = &labels, .skeleton = &skel},
                                 {.width = 260, .height = 260, .view = ViewDirection::three_quarter});
    benchmark::DoNotOptimize(im.rgb.data());
  }
}
BENCHMARK(BM_RenderMesh)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePng(benchmark::State& state) {
  const Image im = render_mesh(make_icosphere(4), {.width = 260, .height = 260});
  size_t bytes = 0;
  for (auto _ : state) bytes = encode_png(im).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

void BM_Embedding(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd X(n, 4);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 4; ++c) X(i, c) = g(rng) * 0.1 + (c == i % 4 ? 1.0 : 0.0);
  const auto method = state.range(1) ? EmbeddingMethod::tsne : EmbeddingMethod::pca;
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                    static_cast<size_t>(state.range(2)));
  for (auto _ : state) {
    const Embedding2d e = embedding_2d(X, {.method = method, .max_points = 2000});
    benchmark::DoNotOptimize(e.points.data());
  }
}
BENCHMARK(BM_Embedding)
    ->ArgsProduct({{500, 1000, 2000}, {1}, {1, 2}})
    ->Args({2000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
