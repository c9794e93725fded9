#include <cosk/io/write_run_outputs.h>

#include <cosk/core/errors.h>
#include <cosk/io/segmentation_io.h>
#include <cosk/io/skeleton_io.h>
#include <cosk/io/write_mesh.h>
#include <cosk/report/palette.h>
#include <cosk/skeleton/skeleton_topology.h>

#include <nlohmann/json.hpp>

#include <fstream>

namespace fs = std::filesystem;

namespace cosk {

namespace {

nlohmann::json stats_json(const Skeleton& skeleton) {
  const SkeletonTopology s = skeleton_topology(skeleton);
  return {{"nodes", skeleton.nodes.rows()}, {"edges", skeleton.edges.rows()},
          {"leaves", s.leaves},           {"joints", s.joints},
          {"branches", s.branch_nodes},   {"cycles", s.cycles}};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw IoError(path.string() + ": cannot write");
}

const char* method_name(SkeletonMethod method) {
  return method == SkeletonMethod::mcf ? "mcf" : "contraction";
}

const char* covariate_name(RefineCovariate covariate) {
  switch (covariate) {
    case RefineCovariate::tip_distance: return "tip_distance";
    case RefineCovariate::automatic: return "automatic";
    case RefineCovariate::none: break;
  }
  return "none";
}

}  // namespace

nlohmann::json family_json(const FamilyResult& result, const PipelineParams& params) {
  nlohmann::json json;
  json["parameters"] = {{"method", method_name(params.method)},
                        {"parts_requested", params.parts},
                        {"seed", params.seed},
                        {"target_edges", params.resample.target_edges},
                        {"histogram_bins", params.histograms.bins},
                        {"branch_context", params.histograms.branch_context},
                        {"gb_base", params.descriptors.gb.mode == BaseMode::geodesic_centre
                                        ? "geodesic_centre"
                                        : "lowest_along_axis"},
                        {"gb_axis", {params.descriptors.gb.axis.x(), params.descriptors.gb.axis.y(),
                                     params.descriptors.gb.axis.z()}},
                        {"refine_clusters", params.cluster.refine},
                        {"refine_starts", params.cluster.refine ? params.cluster.refine_starts : 0},
                        {"mixture_em", params.cluster.refine &&
                                           params.cluster.refinement.mixture_iterations > 0},
                        {"refine_covariate",
                         params.cluster.refine ? covariate_name(params.cluster.refine_covariate)
                                               : "none"},
                        {"gb_contact_band", params.descriptors.gb.contact_band}};
  if (params.cluster.refine)
    json["parameters"]["covariance_pooling"] = params.cluster.refinement.covariance_pooling;
  if (params.cluster.refine && params.cluster.refine_covariate != RefineCovariate::none)
    json["parameters"]["covariate_ridge"] = params.cluster.refinement.covariate_ridge;
  json["tip_covariate"] = result.clustering.tip_covariate;  // what the refinement modelled
  json["parts"] = result.clustering.parts;
  json["parts_suggested"] = result.clustering.parts_suggested;
  json["aasc_iterations"] = result.clustering.iterations;
  nlohmann::json alpha = nlohmann::json::object();
  for (int k = 0; k < descriptor_count; ++k)
    alpha[descriptor_names[static_cast<size_t>(k)]] = result.clustering.alpha[static_cast<size_t>(k)];
  json["alpha"] = alpha;
  json["shapes"] = nlohmann::json::array();
  for (const ShapeOutcome& shape : result.shapes) {
    Eigen::VectorXi part_faces = Eigen::VectorXi::Zero(std::max(result.clustering.parts, 1));
    for (Eigen::Index f = 0; f < shape.segmentation->face_label.size(); ++f) {
      const int label = shape.segmentation->face_label(f);
      if (label >= 0 && label < part_faces.size()) ++part_faces(label);
    }
    json["shapes"].push_back({{"name", shape.name},
                              {"path", shape.path.string()},
                              {"vertices", shape.vertices},
                              {"faces", shape.faces},
                              {"skeleton", stats_json(*shape.skeleton)},
                              {"coskeleton", stats_json(shape.coskeleton->skeleton)},
                              {"faces_per_part", std::vector<int>(part_faces.data(), part_faces.data() + part_faces.size())}});
  }
  json["failures"] = nlohmann::json::array();
  for (const ShapeFailure& failure : result.failures)
    json["failures"].push_back({{"name", failure.name},
                                {"path", failure.path.string()},
                                {"stage", failure.stage},
                                {"error", failure.error},
                                {"message", failure.message}});
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [stage, seconds] : result.stage_seconds) timings[stage] = seconds;
  timings["wall"] = result.wall_seconds;
  json["timings"] = timings;
  if (!params.cache_dir.empty())
    json["cache"] = {{"dir", params.cache_dir.string()},
                     {"hits", result.cache_hits},
                     {"write_failures", result.cache_write_failures}};
  return json;
}

void write_shape_outputs(const fs::path& dir, const ShapeOutcome& shape) {
  if (!shape.mesh || !shape.coskeleton || !shape.segmentation)
    throw InvalidInput(shape.name + ": shape outcome lacks its mesh, co-skeleton or segmentation");
  std::error_code ec;
  const fs::path shape_dir = dir / shape.name;
  fs::create_directories(shape_dir, ec);
  if (ec) throw IoError(shape_dir.string() + ": cannot create folder: " + ec.message());
  write_skeleton_ply(shape_dir / "skeleton.ply", *shape.skeleton);
  write_skeleton_ply(shape_dir / "coskeleton.ply", shape.coskeleton->skeleton,
                     &shape.coskeleton->edge_label);
  write_skeleton_json(shape_dir / "coskeleton.json", shape.coskeleton->skeleton,
                      &shape.coskeleton->edge_label);
  // labels.seg follows the input's face order, which validation may have changed.
  Eigen::VectorXi input_labels(shape.input_face.size());
  for (Eigen::Index f = 0; f < input_labels.size(); ++f)
    input_labels(f) = shape.segmentation->face_label(shape.input_face(f));
  write_segmentation(shape_dir / "labels.seg", input_labels);
  Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> colors(shape.mesh->F.rows(), 3);
  for (Eigen::Index f = 0; f < colors.rows(); ++f) {
    const auto c = label_color(shape.segmentation->face_label(f));
    colors.row(f) << c[0], c[1], c[2];
  }
  write_ply(shape_dir / "segmented.ply", *shape.mesh, colors);
}

void write_family_json(const fs::path& dir, const FamilyResult& result, const PipelineParams& params,
                       const nlohmann::json& extra) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir.string() + ": cannot create folder: " + ec.message());
  nlohmann::json json = family_json(result, params);
  for (const auto& [key, value] : extra.items()) json[key] = value;
  write_text(dir / "family.json", json.dump(2) + "\n");
}

void write_run_outputs(const fs::path& dir, const FamilyResult& result, const PipelineParams& params,
                       const nlohmann::json& extra) {
  for (const ShapeOutcome& shape : result.shapes) write_shape_outputs(dir, shape);
  write_family_json(dir, result, params, extra);
}

}  // namespace cosk
