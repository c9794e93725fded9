// cosk render MESH [--skeleton S.ply|.json|.cg] [--labels L.seg] [--view front|side|top|three-quarter|auto]
//             [--size N] --out IMG.png|IMG.svg [--threads N]
//
//   read_mesh (input face order) [+ read_segmentation] [+ read_skeleton_graph]
//             -> render_mesh -> write_png | write_svg (an SVG embedding the PNG)
//
// The mesh is drawn as read (no validation), so a Princeton .seg or a `cosk run` labels.seg
// (both in input face order) colours it directly.

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/segmentation_io.h>
#include <cosk/io/skeleton_io.h>
#include <cosk/io/write_image.h>
#include <cosk/report/render_mesh.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace cosk::cli {

namespace {

struct RenderArgs {
  std::string mesh;
  std::string skeleton;
  std::string labels;
  std::string view = "three-quarter";
  std::string out;
  int size = 320;
  bool depth_test = false;
  double opacity = 0.0;  // 0: 1 without a skeleton, 0.6 with one
  int threads = 0;
};

int run_render(const RenderArgs& a) {
  std::string ext = std::filesystem::path(a.out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png" && ext != ".svg") {
    std::cerr << "cosk render: --out must end in .png or .svg\n";
    return ExitCode::usage;
  }
  const Mesh mesh = read_mesh(a.mesh);
  Eigen::VectorXi labels;
  if (!a.labels.empty()) labels = read_segmentation(a.labels, {.expected_faces = mesh.F.rows()});
  Skeleton skeleton;
  Eigen::VectorXi edge_labels;
  if (!a.skeleton.empty()) {
    SkeletonGraph g = read_skeleton_graph(a.skeleton);
    skeleton.nodes = std::move(g.nodes);
    skeleton.edges = std::move(g.edges);
    edge_labels = std::move(g.edge_labels);
  }
  const bool has_skeleton = !a.skeleton.empty();
  const RenderParams params{.width = a.size,
                            .height = a.size,
                            .view = parse_view_direction(a.view),
                            .mesh_opacity = a.opacity > 0 ? a.opacity : (has_skeleton ? 0.6 : 1.0),
                            .skeleton_on_top = !a.depth_test};
  const Image image = render_mesh(mesh,
                                  {.face_labels = a.labels.empty() ? nullptr : &labels,
                                   .skeleton = has_skeleton ? &skeleton : nullptr,
                                   .edge_labels = edge_labels.size() > 0 ? &edge_labels : nullptr},
                                  params);
  if (ext == ".png") write_png(a.out, image);
  else write_svg(a.out, image);
  std::cout << a.out << ": " << image.width << "x" << image.height << " pixels, " << mesh.F.rows() << " faces"
            << (has_skeleton ? ", " + std::to_string(skeleton.edges.rows()) + " skeleton edges" : std::string())
            << "\n";
  return ExitCode::ok;
}

}  // namespace

void register_render(CLI::App& app, Action& selected) {
  auto* sub = app.add_subcommand("render", "render a mesh (labels, skeleton overlay) to PNG or SVG");
  auto args = std::make_shared<RenderArgs>();
  sub->add_option("MESH", args->mesh, "mesh file (.off, .obj, .ply, .stl)")->required();
  sub->add_option("--skeleton", args->skeleton, "skeleton to overlay (.ply, .json or .cg; PLY/JSON edge labels colour it)");
  sub->add_option("--labels", args->labels, "per-face labels (.seg, input face order)");
  sub->add_option("--view", args->view, "view direction (auto: the axis view showing most of the mesh)")
      ->check(CLI::IsMember({"front", "side", "top", "three-quarter", "auto"}))
      ->capture_default_str();
  sub->add_option("--size", args->size, "image side, pixels")->check(CLI::Range(16, 4096))->capture_default_str();
  sub->add_flag("--depth-test", args->depth_test, "hide skeleton parts behind the surface (default: on top)");
  sub->add_option("--opacity", args->opacity, "mesh opacity in (0, 1] (default 0.6 with a skeleton, else 1)")
      ->check(finite_number_in(0.01, 1.0));
  sub->add_option("--out", args->out, "output image (.png, or .svg embedding the PNG)")->required();
  add_threads_option(*sub, args->threads);
  sub->callback([&selected, args] {
    selected = [args] { return with_threads(args->threads, [&] { return run_render(*args); }); };
  });
}

}  // namespace cosk::cli
