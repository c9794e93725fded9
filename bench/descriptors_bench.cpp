// Per-face descriptors on Princeton meshes of 10k-50k faces: each of ours (SDF, CF, SC, AGD, GB)
// single-threaded, all five together at 1 and 2 threads, and CGAL's `sdf_values` side by side
// when CGAL is installed (libcgal-dev). `Agreement/<mesh>` runs once per mesh and reports:
//   spearman_raw / spearman_post  rank correlation of our raw SDF with CGAL's raw and
//                                 post-processed SDF (goal >= 0.8)
//   ours_p99 / cgal_p99 (+ _mean) change of the normalised SDF under a rigid motion + scaling
//                                 (raw SDF through normalize_descriptor; cgal_post_*: CGAL's
//                                 own post-processed [0, 1] output)
//   five_over_cgal                CPU time of all five of ours (1 thread) / CGAL's SDF (goal <= 1)
//
//   bench_descriptors --benchmark_filter=Agreement      (needs ../shared/data or $COSK_SHARED_DATA)

#include <cosk/descriptors/compute_face_descriptors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/validate_mesh.h>

#include <benchmark/benchmark.h>
#include <oneapi/tbb/global_control.h>

#ifdef COSK_WITH_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>
#endif

#include <algorithm>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace cosk;

namespace {

struct BenchMesh {
  std::string label;  // category/id
  Mesh mesh;
};

std::optional<fs::path> psb_root() {
  fs::path data;
  if (const char* env = std::getenv("COSK_SHARED_DATA"); env && *env)
    data = env;
  else
    data = fs::path(COSK_SOURCE_DIR).parent_path() / "shared" / "data";
  if (!fs::is_directory(data / "psb")) return std::nullopt;
  return data / "psb";
}

/// `<category>/off/<id>.off`, unpacked into the build tree (beside the tests' copy) on demand.
std::optional<fs::path> psb_mesh(const fs::path& psb, const std::string& category, int id) {
  const fs::path root = fs::path(COSK_BINARY_DIR) / "data" / "psb";
  const fs::path file = root / category / "off" / (std::to_string(id) + ".off");
  if (!fs::exists(file)) {
    fs::create_directories(root);
    const std::string command = "tar -xzf '" + (psb / (category + ".tar.gz")).string() +
                                "' -C '" + root.string() + "' 2>/dev/null";
    if (std::system(command.c_str()) != 0 || !fs::exists(file)) return std::nullopt;
  }
  return file;
}

const std::vector<BenchMesh>& bench_meshes() {
  static const std::vector<BenchMesh> meshes = [] {
    std::vector<BenchMesh> out;
    const auto psb = psb_root();
    if (!psb) return out;
    const std::vector<std::pair<std::string, int>> picks = {
        {"Airplane", 61}, {"Octopus", 121}, {"FourLeg", 381},
        {"Human", 10},    {"Teddy", 161},   {"Armadillo", 282}};
    for (const auto& [category, id] : picks) {
      const auto path = psb_mesh(*psb, category, id);
      if (!path) continue;
      const std::string label = category + "/" + std::to_string(id);
      out.push_back({label, validate_mesh(read_mesh(*path), label + ".off")});
    }
    return out;
  }();
  return meshes;
}

Mesh rigid_scaled(const Mesh& mesh) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.9, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out.V.row(v) = 3.7 * (R * mesh.V.row(v).transpose()).transpose() +
                   Eigen::RowVector3d(12.5, -4.0, 7.25);
  return out;
}

Eigen::VectorXd ranks(const Eigen::VectorXd& x) {
  std::vector<Eigen::Index> order(static_cast<size_t>(x.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return x(a) < x(b); });
  Eigen::VectorXd r(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && x(order[j + 1]) == x(order[i])) ++j;
    for (size_t k = i; k <= j; ++k) r(order[k]) = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

double spearman(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::VectorXd ra = ranks(a).array() - ranks(a).mean();
  const Eigen::VectorXd rb = ranks(b).array() - ranks(b).mean();
  return ra.dot(rb) / (ra.norm() * rb.norm());
}

std::pair<double, double> mean_p99(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  std::vector<double> d(static_cast<size_t>(a.size()));
  for (Eigen::Index i = 0; i < a.size(); ++i) d[static_cast<size_t>(i)] = std::abs(a(i) - b(i));
  const double mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
  std::sort(d.begin(), d.end());
  return {mean, d[static_cast<size_t>(0.99 * static_cast<double>(d.size() - 1))]};
}

/// Process CPU seconds of `work` (robust to other load on the machine; at one thread it is the
/// work's own time).
double seconds(const std::function<void()>& work) {
  timespec start{}, stop{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &start);
  work();
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &stop);
  return static_cast<double>(stop.tv_sec - start.tv_sec) + 1e-9 * static_cast<double>(stop.tv_nsec - start.tv_nsec);
}

#ifdef COSK_WITH_CGAL
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

SurfaceMesh to_cgal(const Mesh& mesh) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    vertices.push_back(sm.add_vertex(Kernel::Point_3(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2))));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (sm.add_face(vertices[mesh.F(f, 0)], vertices[mesh.F(f, 1)], vertices[mesh.F(f, 2)]) ==
        SurfaceMesh::null_face())
      throw std::runtime_error("CGAL rejected face " + std::to_string(f));
  return sm;
}

/// CGAL's SDF with its defaults (25 rays, 2/3 pi cone), per face in our face order.
Eigen::VectorXd cgal_sdf(SurfaceMesh& sm, bool postprocess) {
  auto [map, created] = sm.add_property_map<SurfaceMesh::Face_index, double>("f:sdf", 0.0);
  CGAL::sdf_values(sm, map, 2.0 / 3.0 * CGAL_PI, 25, postprocess);
  Eigen::VectorXd out(static_cast<Eigen::Index>(sm.number_of_faces()));
  for (SurfaceMesh::Face_index f : sm.faces()) out(static_cast<Eigen::Index>(f.idx())) = map[f];
  sm.remove_property_map(map);
  return out;
}
#endif

void register_all() {
  for (const BenchMesh& m : bench_meshes()) {
    const Mesh* mesh = &m.mesh;
    const double faces = static_cast<double>(mesh->F.rows());
    auto one = [mesh, faces](const char* what, std::function<void(const Mesh&)> work) {
      return [mesh, faces, work](benchmark::State& state) {
        oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                          static_cast<size_t>(state.range(0)));
        for (auto _ : state) work(*mesh);
        state.counters["faces"] = faces;
      };
    };
    auto add = [&](const std::string& name, auto body, std::vector<int64_t> threads) {
      auto* b = benchmark::RegisterBenchmark((name + "/" + m.label).c_str(), body);
      for (int64_t t : threads) b->Arg(t);
      b->ArgName("threads")->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
    };
    add("Sdf", one("sdf", [](const Mesh& x) { benchmark::DoNotOptimize(compute_sdf(x)); }), {1, 2});
    add("Cf", one("cf", [](const Mesh& x) {
          benchmark::DoNotOptimize(compute_conformal_factor(x));
        }), {1});
    add("Sc", one("sc", [](const Mesh& x) {
          benchmark::DoNotOptimize(compute_shape_context(x));
        }), {1});
    add("Agd", one("agd", [](const Mesh& x) { benchmark::DoNotOptimize(compute_agd(x)); }), {1});
    add("Gb", one("gb", [](const Mesh& x) {
          benchmark::DoNotOptimize(compute_geodesic_to_base(x));
        }), {1});
    add("AllFive", one("all", [](const Mesh& x) {
          benchmark::DoNotOptimize(compute_face_descriptors(x));
        }), {1, 2});
#ifdef COSK_WITH_CGAL
    add("CgalSdf", [mesh, faces](benchmark::State& state) {
          SurfaceMesh sm = to_cgal(*mesh);
          for (auto _ : state) benchmark::DoNotOptimize(cgal_sdf(sm, true));
          state.counters["faces"] = faces;
        }, {1});
    auto* agreement = benchmark::RegisterBenchmark(
        ("Agreement/" + m.label).c_str(), [mesh, faces](benchmark::State& state) {
          oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
          for (auto _ : state) {
            const Mesh moved = rigid_scaled(*mesh);
            SurfaceMesh sm = to_cgal(*mesh), sm_moved = to_cgal(moved);
            Eigen::VectorXd ours, cgal_post;
            const double t_five = seconds([&] { benchmark::DoNotOptimize(compute_face_descriptors(*mesh)); });
            const double t_cgal = seconds([&] { cgal_post = cgal_sdf(sm, true); });
            const double t_sdf = seconds([&] { ours = compute_sdf(*mesh); });
            const Eigen::VectorXd cgal_raw = cgal_sdf(sm, false);
            const Eigen::VectorXd area = face_areas(*mesh), area_moved = face_areas(moved);
            const auto [ours_mean, ours_p99] =
                mean_p99(normalize_descriptor(ours, area),
                         normalize_descriptor(compute_sdf(moved), area_moved));
            const auto [cgal_mean, cgal_p99] =
                mean_p99(normalize_descriptor(cgal_raw, area),
                         normalize_descriptor(cgal_sdf(sm_moved, false), area_moved));
            // CGAL's own post-processed output (smoothed, scaled to [0, 1] by CGAL).
            const auto [post_mean, post_p99] = mean_p99(cgal_post, cgal_sdf(sm_moved, true));
            state.counters["cgal_post_mean"] = post_mean;
            state.counters["cgal_post_p99"] = post_p99;
            state.counters["faces"] = faces;
            state.counters["spearman_raw"] = spearman(ours, cgal_raw);
            state.counters["spearman_post"] = spearman(ours, cgal_post);
            state.counters["ours_mean"] = ours_mean;
            state.counters["ours_p99"] = ours_p99;
            state.counters["cgal_mean"] = cgal_mean;
            state.counters["cgal_p99"] = cgal_p99;
            state.counters["t_sdf_s"] = t_sdf;
            state.counters["t_five_s"] = t_five;
            state.counters["t_cgal_s"] = t_cgal;
            state.counters["five_over_cgal"] = t_five / t_cgal;
          }
        });
    agreement->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (bench_meshes().empty())
    std::cerr << "bench_descriptors: no Princeton meshes (set COSK_SHARED_DATA or put "
                 "shared/data beside the repository)\n";
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
