// Co-segmentation and evaluation costs on procedural shapes.
//
//   tripod (resolution sweep) -> cosegment        random Potts grid -> alpha_expansion
//   capsule -> benchmark_metrics against 10 references (Dijkstra cut discrepancy dominates)
//
//   ./build/bench/bench_segment --benchmark_filter=Cosegment

#include <cosk/mesh/measures.h>
#include <cosk/segment/alpha_expansion.h>
#include <cosk/segment/benchmark_metrics.h>
#include <cosk/segment/cosegment.h>
#include <cosk/synth/shapes.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

using namespace cosk;

namespace {

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ab).norm();
}

CoSkeleton tripod_coskeleton(const Mesh& mesh) {
  CoSkeleton cs;
  cs.skeleton.nodes.resize(13, 3);
  cs.skeleton.nodes.row(0).setZero();
  cs.skeleton.edges.resize(12, 2);
  cs.edge_label.resize(12);
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 3.0 + std::numbers::pi / 2.0;
    for (int i = 1; i <= 4; ++i) {
      const int node = 1 + 4 * k + (i - 1), e = 4 * k + (i - 1);
      cs.skeleton.nodes.row(node) << 0.25 * i * std::cos(angle), 0.25 * i * std::sin(angle), 0.0;
      cs.skeleton.edges.row(e) << (i == 1 ? 0 : node - 1), node;
      cs.edge_label(e) = k;
    }
  }
  const MatX3d c = face_centroids(mesh);
  cs.skeleton.face_to_edge.resize(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    double best = 1e300;
    for (int e = 0; e < 12; ++e) {
      const double d = segment_distance(c.row(f).transpose(),
                                        cs.skeleton.nodes.row(cs.skeleton.edges(e, 0)).transpose(),
                                        cs.skeleton.nodes.row(cs.skeleton.edges(e, 1)).transpose());
      if (d < best) {
        best = d;
        cs.skeleton.face_to_edge(f) = e;
      }
    }
  }
  return cs;
}

void BM_CosegmentTripod(benchmark::State& state) {
  const double cell = 0.01 * static_cast<double>(state.range(0));
  const Mesh tripod = make_tripod(1.0, 0.22, cell);
  const CoSkeleton cs = tripod_coskeleton(tripod);
  for (auto _ : state) benchmark::DoNotOptimize(cosegment(tripod, cs, 3));
  state.counters["faces"] = static_cast<double>(tripod.F.rows());
  state.SetItemsProcessed(state.iterations() * tripod.F.rows());
}
BENCHMARK(BM_CosegmentTripod)->Arg(8)->Arg(5)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_AlphaExpansionGrid(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0)), labels = 5;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PottsProblem p;
  p.data_cost.resize(side * side, labels);
  for (Eigen::Index i = 0; i < p.data_cost.size(); ++i) p.data_cost.data()[i] = unit(rng);
  std::vector<std::array<int, 2>> e;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      if (x + 1 < side) e.push_back({y * side + x, y * side + x + 1});
      if (y + 1 < side) e.push_back({y * side + x, (y + 1) * side + x});
    }
  p.edges.resize(static_cast<Eigen::Index>(e.size()), 2);
  for (size_t k = 0; k < e.size(); ++k)
    p.edges.row(static_cast<Eigen::Index>(k)) << e[k][0], e[k][1];
  p.edge_weight = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(e.size()), 0.3);
  for (auto _ : state) benchmark::DoNotOptimize(alpha_expansion(p));
  state.counters["nodes"] = side * side;
}
BENCHMARK(BM_AlphaExpansionGrid)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_BenchmarkMetrics(benchmark::State& state) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.03);
  const MatX3d c = face_centroids(capsule);
  std::vector<Eigen::VectorXi> refs;
  for (int r = 0; r < 10; ++r) {
    Eigen::VectorXi l(capsule.F.rows());
    for (Eigen::Index f = 0; f < l.size(); ++f) l(f) = c(f, 0) < -0.5 + 0.1 * r ? 0 : 1;
    refs.push_back(l);
  }
  for (auto _ : state) benchmark::DoNotOptimize(benchmark_metrics(capsule, refs[0], refs));
  state.counters["faces"] = static_cast<double>(capsule.F.rows());
}
BENCHMARK(BM_BenchmarkMetrics)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
