#pragma once
/// \file
/// What a family run returns: per-shape results in ShapeId (name) order, failures, the family
/// clustering and stage timings.

#include <cosk/core/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cosk {

/// Everything computed for one shape that made it through the pipeline.
struct ShapeOutcome {
  std::string name;             ///< file stem
  std::filesystem::path path;   ///< input file
  int vertices = 0;             ///< vertices of the validated mesh
  int faces = 0;                ///< faces of the validated mesh
  Shared<Mesh> mesh{};            ///< validated mesh (null when the engine was asked not to keep
                                ///< meshes: see GraphOptions::retain_meshes)
  Eigen::VectorXi input_face{};   ///< `#F_input` validated face of every input face (input order)
  Shared<Skeleton> skeleton{};    ///< resampled initial skeleton with its feature transform
  Shared<FaceDescriptors> descriptors{};  ///< `#F x 5`, normalised (null when meshes not kept)
  Shared<EdgeHistograms> histograms{};    ///< per skeleton edge
  Eigen::VectorXi cluster_labels{};       ///< `#E` k-means labels of the skeleton's edges
  Eigen::VectorXi semantic_labels{};      ///< `#E` labels after semantic pruning
  Shared<CoSkeleton> coskeleton{};        ///< pruned, labelled skeleton
  Shared<Segmentation> segmentation{};    ///< per-face labels
};

/// A shape the run could not process.
struct ShapeFailure {
  std::string name;            ///< file stem
  std::filesystem::path path;  ///< input file
  std::string stage;           ///< stage that failed ("read", "validate", "skeleton", ...)
  std::string error{};           ///< exception kind: InvalidInput, IoError, SolverError, ...
  std::string message{};         ///< one line naming the file and what is wrong
};

struct FamilyResult {
  std::vector<ShapeOutcome> shapes;    ///< successful shapes, ShapeId order (sorted by name)
  int expected_shapes = 0;             ///< shapes given to the run
  std::vector<ShapeFailure> failures;  ///< failed shapes, sorted by name
  FamilyClustering clustering;         ///< family-wide clustering; its edge_labels are indexed by
                                       ///< the shapes that reached the barrier, in name order
  bool cancelled = false;              ///< the run was cancelled before it finished
  std::map<std::string, double> stage_seconds;  ///< summed busy time per stage, seconds
  double wall_seconds = 0.0;           ///< wall-clock time of the whole run
  int cache_hits = 0;                  ///< shapes whose per-shape results came from the cache
  int cache_write_failures = 0;        ///< computed shapes whose cache entry could not be written
};

}  // namespace cosk
