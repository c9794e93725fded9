#pragma once
/// \file
/// Writes a family run's results in the layout of the command-line contract (DESIGN.md):
///   DIR/<name>/skeleton.ply      initial (resampled) skeleton
///   DIR/<name>/coskeleton.ply    pruned skeleton with a per-edge `label`
///   DIR/<name>/coskeleton.json   the same with vertex_to_node and face_to_edge (for `cosk blend`)
///   DIR/<name>/labels.seg        one label per face, input face order (Princeton format)
///   DIR/<name>/segmented.ply     the mesh with faces coloured by label
///   DIR/family.json              parameters, alpha, per-shape counts, failures, timings

#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>

#include <nlohmann/json_fwd.hpp>

#include <filesystem>

namespace cosk {

/// Writes every shape's files and family.json under `dir` (created if needed). Files of one run
/// are byte-identical across runs and thread counts except the `timings` of family.json.
/// \param extra merged into family.json at the top level (e.g. threads, trace file, ranks)
/// \throws IoError naming the file that cannot be written.
void write_run_outputs(const std::filesystem::path& dir, const FamilyResult& result,
                       const PipelineParams& params, const nlohmann::json& extra);

/// Writes one shape's files under `dir/<name>/` (needs the shape's mesh).
void write_shape_outputs(const std::filesystem::path& dir, const ShapeOutcome& shape);

/// Writes `dir/family.json`: `family_json` merged with `extra`.
void write_family_json(const std::filesystem::path& dir, const FamilyResult& result,
                       const PipelineParams& params, const nlohmann::json& extra);

/// family.json's content (without writing it).
nlohmann::json family_json(const FamilyResult& result, const PipelineParams& params);

}  // namespace cosk
