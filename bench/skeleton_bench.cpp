// MCF skeleton: cosk vs CGAL's extract_mean_curvature_flow_skeleton on the same meshes.
//
//   Princeton meshes (FourLeg 381-386, Human 1-3, Octopus 121, Ant 81, Hand 181, Teddy 161)
//   and synthetic tripods at several sizes
//     -> cosk extract_skeleton_mcf (1 thread, all threads)  |  CGAL MCF (when installed)
//     -> table: time ratio, leaves, cycles vs genus, nodes inside, symmetric distance to CGAL
//        (and the same table for the mesh-contraction skeleton, compared with CGAL's MCF)
//
// COSK_SKELETON_BENCH_SUBDIVIDE=N adds every Princeton mesh Loop-subdivided N times (4^N x the
// faces): a skeleton should not depend on the mesh's resolution. E.g. Plier 201 at 574k faces:
//   COSK_PSB_DIR=/tmp/psb COSK_SKELETON_BENCH_MESHES=Plier/201 COSK_SKELETON_BENCH_SUBDIVIDE=3
//   build/bench/bench_skeleton --benchmark_filter=NONE     (both on one line)
//
// Before the Google Benchmark runs, a table of quality measures is printed (one run per mesh
// and method; set COSK_SKELETON_BENCH_TABLE=0 to skip it).

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/shapes.h>

#include "../tests/support/loop_subdivision.h"

#include <benchmark/benchmark.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

#ifdef COSK_HAVE_CGAL
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#endif

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace cosk;

struct Shape {
  std::string name;
  Mesh mesh;
};

fs::path psb_root() {
  // unpacked Princeton categories: COSK_PSB_DIR, else /tmp/psb
  if (const char* d = std::getenv("COSK_PSB_DIR")) return d;
  return "/tmp/psb";
}

/// The Princeton meshes to compare: COSK_SKELETON_BENCH_MESHES ("Category/id,Category/id,..."),
/// else a fixed selection of the six categories the skeleton goals name.
std::vector<std::pair<std::string, std::vector<int>>> wanted_meshes() {
  if (const char* list = std::getenv("COSK_SKELETON_BENCH_MESHES"); list && *list) {
    std::vector<std::pair<std::string, std::vector<int>>> wanted;
    std::string item;
    for (const char* c = list;; ++c) {
      if (*c == ',' || *c == '\0') {
        if (const auto slash = item.find('/'); slash != std::string::npos)
          wanted.push_back({item.substr(0, slash), {std::atoi(item.c_str() + slash + 1)}});
        item.clear();
        if (*c == '\0') break;
      } else {
        item += *c;
      }
    }
    return wanted;
  }
  return {{"FourLeg", {381, 382, 383, 384, 385, 386}}, {"Human", {1, 2, 3}}, {"Octopus", {121}},
          {"Ant", {81}}, {"Hand", {181}}, {"Teddy", {161}}};
}

std::vector<Shape> princeton_shapes() {
  const auto wanted = wanted_meshes();
  std::vector<Shape> shapes;
  for (const auto& [cat, ids] : wanted)
    for (int id : ids) {
      const fs::path p = psb_root() / cat / "off" / (std::to_string(id) + ".off");
      if (!fs::exists(p)) continue;
      const std::string name = cat + "/" + std::to_string(id);
      try {
        shapes.push_back({name, validate_mesh(read_mesh(p), name)});
        // COSK_SKELETON_BENCH_SUBDIVIDE=N: also the mesh Loop-subdivided N times (4^N x the faces)
        const char* steps = std::getenv("COSK_SKELETON_BENCH_SUBDIVIDE");
        if (const int n = steps ? std::atoi(steps) : 0; n > 0) {
          Mesh fine = shapes.back().mesh;
          for (int k = 0; k < n; ++k) fine = test::loop_subdivided(fine);
          shapes.push_back({name + " x" + std::to_string(fine.F.rows() / shapes.back().mesh.F.rows()), std::move(fine)});
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "skipping %s: %s\n", name.c_str(), e.what());
      }
    }
  return shapes;
}

std::vector<Shape> synthetic_shapes() {
  std::vector<Shape> shapes;
  for (double cell : {0.08, 0.05, 0.035}) {
    Mesh m = make_tripod(1.0, 0.22, cell);
    shapes.push_back({"tripod/" + std::to_string(m.F.rows()), std::move(m)});
  }
  return shapes;
}

const std::vector<Shape>& all_shapes() {
  static const std::vector<Shape> shapes = [] {
    std::vector<Shape> s = princeton_shapes();
    for (auto& x : synthetic_shapes()) s.push_back(std::move(x));
    return s;
  }();
  return shapes;
}

/// A plain graph for comparing skeletons.
struct Graph {
  MatX3d nodes;
  MatX2i edges;
};

#ifdef COSK_HAVE_CGAL
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Mcfs = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;

SurfaceMesh to_cgal(const Mesh& m) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vs;
  vs.reserve(static_cast<size_t>(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vs.push_back(sm.add_vertex({m.V(i, 0), m.V(i, 1), m.V(i, 2)}));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    sm.add_face(vs[static_cast<size_t>(m.F(f, 0))], vs[static_cast<size_t>(m.F(f, 1))],
                vs[static_cast<size_t>(m.F(f, 2))]);
  return sm;
}

Graph cgal_skeleton(const SurfaceMesh& sm) {
  Mcfs::Skeleton sk;
  CGAL::extract_mean_curvature_flow_skeleton(sm, sk);
  Graph g;
  const auto n = boost::num_vertices(sk);
  g.nodes.resize(static_cast<Eigen::Index>(n), 3);
  for (auto v : CGAL::make_range(boost::vertices(sk))) {
    const auto& p = sk[v].point;
    g.nodes.row(static_cast<Eigen::Index>(v)) << p.x(), p.y(), p.z();
  }
  g.edges.resize(static_cast<Eigen::Index>(boost::num_edges(sk)), 2);
  Eigen::Index e = 0;
  for (auto ed : CGAL::make_range(boost::edges(sk))) {
    g.edges(e, 0) = static_cast<int>(boost::source(ed, sk));
    g.edges(e, 1) = static_cast<int>(boost::target(ed, sk));
    ++e;
  }
  return g;
}
#endif

// ---- quality measures ----------------------------------------------------------------------

double fraction_inside(const Mesh& mesh, const MatX3d& nodes) {
  const std::vector<bool> inside = points_inside_mesh(mesh, nodes);
  const auto count = std::count(inside.begin(), inside.end(), true);
  return nodes.rows() ? static_cast<double>(count) / static_cast<double>(nodes.rows()) : 0.0;
}

/// Mean distance from points sampled along `from`'s edges (8 per edge + nodes) to `to`'s edges.
double mean_distance(const Graph& from, const Graph& to) {
  double sum = 0;
  long count = 0;
  auto dist = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index e = 0; e < to.edges.rows(); ++e)
      best = std::min(best, std::sqrt(point_segment_distance2(p, to.nodes.row(to.edges(e, 0)),
                                                                to.nodes.row(to.edges(e, 1)))));
    return best;
  };
  for (Eigen::Index e = 0; e < from.edges.rows(); ++e) {
    const Vec3 a = from.nodes.row(from.edges(e, 0)), b = from.nodes.row(from.edges(e, 1));
    for (int k = 0; k < 8; ++k) {
      sum += dist(a + (b - a) * (k / 8.0));
      ++count;
    }
  }
  return count ? sum / static_cast<double>(count) : 0.0;
}

double symmetric_distance(const Graph& a, const Graph& b) {
  return 0.5 * (mean_distance(a, b) + mean_distance(b, a));
}

SkeletonTopology topology_of(const Graph& g) {
  Skeleton s;
  s.nodes = g.nodes;
  s.edges = g.edges;
  return skeleton_topology(s);
}

int genus(const Mesh& m) { return (2 - euler_characteristic(m)) / 2; }

/// Process CPU seconds spent in `f` (both sides run on one thread here, so this is their
/// single-threaded cost, unaffected by other load on the machine), and wall seconds.
struct Seconds {
  double cpu = 0, wall = 0;
};
template <class F>
Seconds seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  f();
  const std::clock_t c1 = std::clock();
  return {static_cast<double>(c1 - c0) / CLOCKS_PER_SEC,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

enum class Method { mcf, contraction };

Skeleton our_skeleton(const Shape& s, Method method) {
  return method == Method::mcf ? extract_skeleton_mcf(s.mesh, {.name = s.name})
                               : extract_skeleton_contraction(s.mesh, {.name = s.name});
}

/// One row per mesh: our skeleton by `method` (one thread) beside CGAL's MCF skeleton.
void print_table(Method method) {
  std::printf("\n%s skeleton vs CGAL's MCF skeleton\n", method == Method::mcf ? "MCF" : "Mesh-contraction");
  std::printf("%-14s %7s | %8s %8s %6s | %5s %5s %4s %5s %5s %7s | %5s %5s %7s | %7s\n", "mesh", "faces",
              "cosk cpu", "cgal cpu", "ratio", "leaf", "cgalL", "cyc", "cgalC", "genus", "edges*", "in%", "cgal%",
              "conn", "dist%");
  double worst_ratio = 0, sum_ratio_log = 0, sum_in = 0, worst_in = 1, sum_leaf_diff = 0, sum_dist = 0;
  int n = 0, n_cgal = 0, ok_topology = 0;
  for (const Shape& s : all_shapes()) {
    Skeleton ours;
    Seconds t_ours;
    {
      oneapi::tbb::global_control one(oneapi::tbb::global_control::max_allowed_parallelism, 1);
      t_ours = seconds([&] { ours = our_skeleton(s, method); });
    }
    const Skeleton res = resample_skeleton(ours, {.target_edges = 100});
    const Graph g{ours.nodes, ours.edges};
    const SkeletonTopology t = topology_of(g);
    const double diag = bounding_box_diagonal(s.mesh);
    const double in = fraction_inside(s.mesh, ours.nodes);
    const int gen = genus(s.mesh);
    ok_topology += (t.connected() && t.cycles == gen) ? 1 : 0;
    sum_in += in;
    worst_in = std::min(worst_in, in);
    ++n;
    Seconds t_cgal;
    double in_cgal = 0, dist = 0;
    int leaves_cgal = -1, cycles_cgal = -1;
#ifdef COSK_HAVE_CGAL
    const SurfaceMesh sm = to_cgal(s.mesh);
    Graph cg;
    t_cgal = seconds([&] { cg = cgal_skeleton(sm); });
    leaves_cgal = topology_of(cg).leaves;
    cycles_cgal = topology_of(cg).cycles;
    in_cgal = fraction_inside(s.mesh, cg.nodes);
    dist = symmetric_distance(g, cg) / diag;
    sum_ratio_log += std::log(t_ours.cpu / t_cgal.cpu);
    worst_ratio = std::max(worst_ratio, t_ours.cpu / t_cgal.cpu);
    sum_leaf_diff += std::abs(t.leaves - leaves_cgal);
    sum_dist += dist;
    ++n_cgal;
#endif
    std::printf("%-14s %7ld | %8.3f %8.3f %6.2f | %5d %5d %4d %5d %5d %7ld | %5.1f %5.1f %7s | %7.2f\n",
                s.name.c_str(), static_cast<long>(s.mesh.F.rows()), t_ours.cpu, t_cgal.cpu,
                t_cgal.cpu > 0 ? t_ours.cpu / t_cgal.cpu : 0.0, t.leaves, leaves_cgal, t.cycles,
                cycles_cgal, gen,
                static_cast<long>(res.edges.rows()), 100 * in, 100 * in_cgal,
                t.connected() ? "yes" : "NO", 100 * dist);
    std::fflush(stdout);
  }
  std::printf("\n%d meshes: connected with cycles == genus on %d; nodes inside: mean %.1f%%, worst %.1f%%\n",
              n, ok_topology, n ? 100 * sum_in / n : 0.0, 100 * worst_in);
  if (n_cgal)
    std::printf("vs CGAL: CPU time ratio (cosk 1 thread / CGAL) geometric mean %.2f, worst %.2f; mean "
                "|leaves - CGAL| %.2f; mean symmetric distance %.2f%% of the bbox diagonal\n",
                std::exp(sum_ratio_log / n_cgal), worst_ratio, sum_leaf_diff / n_cgal, 100 * sum_dist / n_cgal);
  std::printf("(edges* = after resample_skeleton to 100; distances and inside%% on the raw skeletons)\n\n");
}

// ---- Google Benchmark cases -------------------------------------------------------------------

void BM_CoskMcf(benchmark::State& state, const Shape* s, int threads) {
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                    static_cast<size_t>(threads));
  for (auto _ : state) benchmark::DoNotOptimize(extract_skeleton_mcf(s->mesh, {.name = s->name}));
  state.counters["faces"] = static_cast<double>(s->mesh.F.rows());
}

#ifdef COSK_HAVE_CGAL
void BM_CgalMcf(benchmark::State& state, const Shape* s) {
  const SurfaceMesh sm = to_cgal(s->mesh);
  for (auto _ : state) benchmark::DoNotOptimize(cgal_skeleton(sm));
  state.counters["faces"] = static_cast<double>(s->mesh.F.rows());
}
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (all_shapes().size() <= synthetic_shapes().size())
    std::fprintf(stderr, "note: no Princeton meshes under %s (unpack ../shared/data/psb/*.tar.gz there "
                         "or set COSK_PSB_DIR)\n", psb_root().c_str());
  const char* table = std::getenv("COSK_SKELETON_BENCH_TABLE");
  if (!table || std::string(table) != "0") {
    print_table(Method::mcf);
    print_table(Method::contraction);
  }
  const int all = oneapi::tbb::info::default_concurrency();
  for (const Shape& s : all_shapes()) {
    benchmark::RegisterBenchmark(("CoskMcf/1thread/" + s.name).c_str(), BM_CoskMcf, &s, 1)
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);
    if (all > 1)
      benchmark::RegisterBenchmark(("CoskMcf/" + std::to_string(all) + "threads/" + s.name).c_str(),
                                   BM_CoskMcf, &s, all)
          ->Unit(benchmark::kMillisecond)->Iterations(1);
#ifdef COSK_HAVE_CGAL
    benchmark::RegisterBenchmark(("CgalMcf/" + s.name).c_str(), BM_CgalMcf, &s)
        ->Unit(benchmark::kMillisecond)->Iterations(1);
#endif
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
