// cosk skeleton MESH [--method mcf|contraction] [--threads N] --out S.ply [--json S.json] [--cg S.cg]
//
//   read_mesh -> validate_mesh -> skeletonizer (mcf | contraction) -> resample_skeleton (~100 edges)
//             -> feature_transform -> write_skeleton_ply (+ <stem>.corr) [+ write_skeleton_json]
//             [+ write_skeleton_cg (Starlab/CGAL polyline)]
//
// The correspondence (vertex_to_node, face_to_edge) refers to the validated mesh (coincident
// vertices merged, unused vertices dropped); it is written to `<out stem>.corr` beside the PLY
// so that `read_skeleton` can load the pair, and to the JSON when asked.

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/skeleton_io.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/keep_nodes_inside.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/skeleton/skeletonizer.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace cosk::cli {

namespace {

struct SkeletonArgs {
  std::string mesh;
  std::string method = "mcf";
  std::string out;
  std::string json;
  std::string cg;
  int edges = 100;
  int threads = 0;
};

int run_skeleton(const SkeletonArgs& a) {
  const std::string name = std::filesystem::path(a.mesh).filename().string();
  const Mesh mesh = validate_mesh(read_mesh(a.mesh), name);
  const Skeletonizer skeletonize = make_skeletonizer(parse_skeleton_method(a.method), name);
  const Skeleton raw = skeletonize(mesh);
  const Skeleton resampled = resample_skeleton(raw, {.target_edges = a.edges});
  const Skeleton skeleton = feature_transform(mesh, keep_nodes_inside(mesh, resampled));
  std::filesystem::path corr = a.out;
  corr.replace_extension(".corr");
  write_skeleton_ply(a.out, skeleton);
  write_skeleton_corr(corr, skeleton);
  if (!a.json.empty()) write_skeleton_json(a.json, skeleton);
  if (!a.cg.empty()) write_skeleton_cg(a.cg, skeleton);
  const SkeletonTopology t = skeleton_topology(skeleton);
  std::cout << name << ": " << skeleton.nodes.rows() << " nodes, " << skeleton.edges.rows()
            << " edges, " << t.leaves << " leaves, " << t.branch_nodes << " branch nodes, "
            << t.cycles << " cycles, " << t.components << " component(s)\n";
  return ExitCode::ok;
}

}  // namespace

void register_skeleton(CLI::App& app, Action& selected) {
  auto* sub = app.add_subcommand("skeleton", "curve skeleton of a mesh, resampled, with its feature transform");
  auto args = std::make_shared<SkeletonArgs>();
  sub->add_option("MESH", args->mesh, "mesh file (.off, .obj, .ply, .stl)")->required();
  sub->add_option("--method", args->method, "skeletonisation method")
      ->check(CLI::IsMember({"mcf", "contraction"}))
      ->capture_default_str();
  sub->add_option("--out", args->out, "skeleton PLY (correspondence goes to <stem>.corr)")->required();
  sub->add_option("--json", args->json, "also write nodes, edges, vertex_to_node, face_to_edge as JSON");
  sub->add_option("--cg", args->cg, "also write the Starlab/CGAL .cg polyline format (nodes and edges)");
  sub->add_option("--edges", args->edges, "target number of edges after resampling")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  add_threads_option(*sub, args->threads);
  sub->callback([&selected, args] {
    selected = [args] { return with_threads(args->threads, [&] { return run_skeleton(*args); }); };
  });
}

}  // namespace cosk::cli
