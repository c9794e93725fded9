// cosk blend --from RUNDIR --count N --seed S --out DIR: new shapes from parts of a family.
//
//   RUNDIR/family.json (shape paths) + RUNDIR/<name>/coskeleton.json (labelled co-skeleton with
//   its feature transform) --> blend_shapes (parts swapped, aligned by the skeletons)
//   --> DIR/blend_<k>.off + DIR/blend_<k>.json (which part came from which shape)

#include "command.h"

#include <cosk/blend/blend_shapes.h>
#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/skeleton_io.h>
#include <cosk/io/write_mesh.h>
#include <cosk/mesh/validate_mesh.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace cosk::cli {

namespace {

namespace fs = std::filesystem;

struct BlendOptions {
  std::string from;
  std::string out;
  int count = 4;
  std::uint64_t seed = 1;
  int replace = 1;
  int threads = 0;
};

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(path.string() + ": cannot open (is it a cosk run folder?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(path.string() + ": not valid JSON: " + e.what());
  }
}

// One family member as `cosk run` left it: the validated mesh the co-skeleton refers to, and
// the co-skeleton's labels carried to the faces through the feature transform.
BlendSource load_member(const fs::path& run_dir, const nlohmann::json& shape) {
  BlendSource source;
  source.name = shape.at("name").get<std::string>();
  const fs::path mesh_path = shape.at("path").get<std::string>();
  source.mesh = validate_mesh(read_mesh(mesh_path), mesh_path.filename().string());
  const fs::path skeleton_path = run_dir / source.name / "coskeleton.json";
  source.coskeleton = read_coskeleton(skeleton_path, static_cast<int>(source.mesh.V.rows()),
                                      static_cast<int>(source.mesh.F.rows()));
  const Eigen::VectorXi& face_to_edge = source.coskeleton.skeleton.face_to_edge;
  if (face_to_edge.size() != source.mesh.F.rows())
    throw InvalidInput(skeleton_path.string() + ": face_to_edge does not match " + mesh_path.string());
  source.face_label.resize(face_to_edge.size());
  for (Eigen::Index f = 0; f < face_to_edge.size(); ++f)
    source.face_label(f) = source.coskeleton.edge_label(face_to_edge(f));
  return source;
}

int blend(const BlendOptions& options) {
  const fs::path run_dir = options.from;
  const nlohmann::json family = read_json(run_dir / "family.json");
  std::vector<BlendSource> members;
  for (const auto& shape : family.at("shapes")) members.push_back(load_member(run_dir, shape));
  if (members.size() < 2) throw InvalidInput((run_dir / "family.json").string() + ": fewer than two shapes to blend");

  fs::create_directories(options.out);
  for (int k = 0; k < options.count; ++k) {
    const BlendResult result = blend_shapes(members, {.replace_parts = options.replace,
                                                      .seed = options.seed + static_cast<std::uint64_t>(k)});
    char stem[32];
    std::snprintf(stem, sizeof stem, "blend_%02d", k);
    write_off(fs::path(options.out) / (std::string(stem) + ".off"), result.mesh);
    nlohmann::json provenance = {{"base", result.base_name},
                                 {"replaced_labels", result.replaced_labels},
                                 {"faces", result.mesh.F.rows()},
                                 {"parts", nlohmann::json::array()}};
    for (const BlendedPart& part : result.parts) {
      std::vector<double> transform(part.transform.data(), part.transform.data() + 16);
      provenance["parts"].push_back({{"label", part.label},
                                     {"from", part.donor_name},
                                     {"scale", part.scale},
                                     {"faces", part.faces},
                                     {"transform_column_major", transform}});
    }
    std::ofstream(fs::path(options.out) / (std::string(stem) + ".json")) << provenance.dump(2) << "\n";
    std::cout << stem << ": base " << result.base_name << ", " << result.parts.size()
              << " part(s) replaced, " << result.mesh.F.rows() << " faces\n";
  }
  return ExitCode::ok;
}

}  // namespace

void register_blend(CLI::App& app, Action& selected) {
  auto options = std::make_shared<BlendOptions>();
  CLI::App* sub = app.add_subcommand("blend", "new shapes from parts of a co-segmented family");
  sub->add_option("--from", options->from, "output folder of `cosk run`")->required();
  sub->add_option("--out", options->out, "folder for the blended OFF meshes and provenance JSON")->required();
  sub->add_option("--count", options->count, "shapes to make")->check(CLI::Range(1, 10000));
  sub->add_option("--seed", options->seed, "seed of the choices of base, parts and donors");
  sub->add_option("--replace", options->replace, "parts replaced per shape")->check(CLI::Range(1, 64));
  add_threads_option(*sub, options->threads);
  sub->callback([options, &selected] {
    selected = [options] { return with_threads(options->threads, [&] { return blend(*options); }); };
  });
}

}  // namespace cosk::cli
