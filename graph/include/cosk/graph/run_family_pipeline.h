#pragma once
/// \file
/// The family pipeline on a oneTBB flow graph:
///
///   paths -> limiter -> read -> validate -> skeleton -> refine (resample + feature transform)
///        -> {sdf, cf, sc, agd, gb} (5 concurrent nodes) -> join by shape key -> histograms
///        -> gather (barrier: waits for every expected shape, arrived or failed)
///        -> cluster -> scatter -> queue -> limiter -> [reload mesh] -> prune_semantic
///        -> prune_skeleton -> cosegment -> extra stages -> done
///
/// Same contract and same results (bit for bit) as `run_family_sequential`.

#include <cosk/graph/graph_options.h>
#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>
#include <cosk/pipeline/pipeline_steps.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cosk {

/// A user stage appended after co-segmentation: reads the finished shape, may throw to fail it.
struct ExtraStage {
  std::string name;
  std::function<void(const ShapeOutcome&)> run;
};

/// Runs the family pipeline on a flow graph. Shapes are ordered by name (ShapeId); results and
/// failures are identical to `run_family_sequential(meshes, params, steps)`.
/// \throws the first failure when `params.error_policy` is fail_fast; SolverError when the
///         family clustering fails.
FamilyResult run_family_pipeline(const std::vector<std::filesystem::path>& meshes,
                                 const PipelineParams& params, const PipelineSteps& steps,
                                 const GraphOptions& options = {},
                                 const std::vector<ExtraStage>& extra_stages = {});

/// Same, with `default_pipeline_steps(params)`.
FamilyResult run_family_pipeline(const std::vector<std::filesystem::path>& meshes,
                                 const PipelineParams& params = {}, const GraphOptions& options = {});

/// The graph's nodes and edges in Graphviz DOT, for documentation (`dot -Tsvg`).
std::string pipeline_dot(const std::vector<ExtraStage>& extra_stages = {});

}  // namespace cosk
