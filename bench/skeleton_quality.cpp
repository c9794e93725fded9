// Quality of a skeleton method on given meshes (not a timing benchmark):
//
//   mesh --> extract_skeleton_contraction (or _mcf) --> resample_skeleton (~100 edges)
//        --> keep_nodes_inside --> feature_transform
//        --> connected? cycles == genus? edge count, fraction of nodes inside (winding number)
//
// usage: skeleton_quality [--method contraction|mcf] MESH.off...
//        (one line per mesh, then the mean and worst inside fraction)
#include <cosk/io/read_mesh.h>

#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/keep_nodes_inside.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string_view>

using namespace cosk;

int main(int argc, char** argv) {
  double sum = 0, worst = 1;
  int done = 0, topology_ok = 0, failed = 0;
  bool mcf = false;
  int first = 1;
  if (argc > 2 && std::string_view(argv[1]) == "--method") {
    mcf = std::string_view(argv[2]) == "mcf";
    if (!mcf && std::string_view(argv[2]) != "contraction") {
      std::fprintf(stderr, "skeleton_quality: --method is contraction or mcf\n");
      return 2;
    }
    first = 3;
  }
  for (int a = first; a < argc; ++a) {
    const std::filesystem::path path = argv[a];
    try {
      const Mesh mesh = cosk::read_mesh(path);
      const int genus = (2 - euler_characteristic(mesh)) / 2;
      const auto start = std::chrono::steady_clock::now();
      const Skeleton raw = mcf ? extract_skeleton_mcf(mesh, {.name = path.string()})
                               : extract_skeleton_contraction(mesh, {.name = path.string()});
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Skeleton s =
          feature_transform(mesh, keep_nodes_inside(mesh, resample_skeleton(raw, {.target_edges = 100})));
      const SkeletonTopology t = skeleton_topology(s);
      const std::vector<bool> in = points_inside_mesh(mesh, s.nodes);
      const double inside =
          static_cast<double>(std::count(in.begin(), in.end(), true)) / static_cast<double>(in.size());
      const bool ok = t.connected() && t.cycles == genus;
      std::printf("%-40s faces=%6ld genus=%d %6.2fs raw_nodes=%4ld edges=%3ld connected=%d "
                  "cycles=%d leaves=%d branch=%d inside=%.3f%s\n",
                  path.string().c_str(), static_cast<long>(mesh.F.rows()), genus, seconds,
                  static_cast<long>(raw.nodes.rows()), static_cast<long>(s.edges.rows()),
                  t.connected() ? 1 : 0, t.cycles, t.leaves, t.branch_nodes, inside,
                  ok ? "" : "  <-- cycles != genus or disconnected");
      std::fflush(stdout);
      sum += inside;
      worst = std::min(worst, inside);
      ++done;
      topology_ok += ok ? 1 : 0;
    } catch (const std::exception& e) {
      std::printf("%-40s FAILED: %s\n", path.string().c_str(), e.what());
      ++failed;
    }
  }
  if (done > 0)
    std::printf("meshes=%d failed=%d topology_ok=%d inside_mean=%.3f inside_worst=%.3f\n", done,
                failed, topology_ok, sum / done, worst);
  return failed > 0 ? 1 : 0;
}
