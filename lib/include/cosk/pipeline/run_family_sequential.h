#pragma once
/// \file
/// The plain-loop reference pipeline: every shape one after the other, then the family barrier,
/// then every shape again. `run_family_pipeline` (cosk::graph) must give equal results.

#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>
#include <cosk/pipeline/pipeline_steps.h>

#include <filesystem>
#include <vector>

namespace cosk {

/// Mesh files named by `inputs` (files, or folders scanned for .off .obj .ply .stl, not
/// recursively), sorted by file stem then path. Explicit files are kept whatever their extension
/// (so they fail with a clear error later).
/// \throws InvalidInput for an input that does not exist; IoError for a folder that cannot be listed.
std::vector<std::filesystem::path> collect_mesh_files(const std::vector<std::filesystem::path>& inputs);

/// `files` sorted the way both engines number shapes (ShapeId): by file stem, then path.
std::vector<std::filesystem::path> order_by_shape_name(std::vector<std::filesystem::path> files);

/// Runs the whole family pipeline on `meshes` in a plain loop with `steps`.
/// Shapes that fail are recorded in `failures` (policy skip_shape) or rethrown (fail_fast).
/// \throws SolverError when the family clustering fails; InvalidInput when no shape survives
///         is NOT thrown: the result then has no shapes and every failure recorded.
FamilyResult run_family_sequential(const std::vector<std::filesystem::path>& meshes,
                                   const PipelineParams& params, const PipelineSteps& steps);

/// Same, with `default_pipeline_steps(params)`.
FamilyResult run_family_sequential(const std::vector<std::filesystem::path>& meshes,
                                   const PipelineParams& params = {});

}  // namespace cosk
