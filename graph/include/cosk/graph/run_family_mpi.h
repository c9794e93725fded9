#pragma once
/// \file
/// The family pipeline over MPI (optional: built when CMake finds MPI; `cosk_has_mpi()` tells).
///
///   rank r: shapes r, r + N, r + 2N, ... (name order) on its own flow graph
///        -> edge histograms --MPI_Gatherv--> rank 0: clustering of the whole family
///        <--MPI_Scatterv-- labels of rank r's edges -> pruning, co-segmentation, outputs
///
/// Only the histograms travel (they are small), so the outputs equal a single-process run's
/// byte for byte. A rank that dies ends the job through MPI's default error handler
/// (MPI_ERRORS_ARE_FATAL): no rank waits forever.

#include <cosk/graph/graph_options.h>
#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>

#include <filesystem>
#include <vector>

namespace cosk {

/// True when cosk was built with MPI.
bool cosk_has_mpi();

/// Initialises MPI for the process's lifetime (MPI_Init_thread, serialized: the barrier node calls MPI from a worker thread) and finalises it on
/// destruction. \throws InvalidInput when cosk was built without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }

 private:
  int rank_ = 0;
  int ranks_ = 1;
};

/// What one rank ends with.
struct MpiFamilyResult {
  FamilyResult local;   ///< this rank's shapes and failures; `clustering` is the family's
                        ///< (alpha, parts) with `edge_labels` of this rank's shapes only
  int rank = 0;         ///< this process's rank in MPI_COMM_WORLD
  int ranks = 1;        ///< number of ranks
  int total_failures = 0;  ///< failures summed over all ranks (the same on every rank)
  /// Rank 0 only (empty elsewhere): the whole family's clustering, edge labels and embedding of
  /// every shape that reached the barrier on any rank, in name order (for the report).
  FamilyClustering family_clustering;
};

/// Runs the family over MPI_COMM_WORLD (MPI must be initialised by the caller). Every rank must
/// call it with the same `meshes` and `params`.
/// \throws SolverError (on every rank) when the family clustering fails; InvalidInput when cosk
///         was built without MPI.
MpiFamilyResult run_family_mpi(const std::vector<std::filesystem::path>& meshes,
                               const PipelineParams& params, const GraphOptions& options = {});

/// Gathers every rank's `family_json`-style document on rank 0 and merges them: shapes and
/// failures of all ranks in name order, timings summed. Returns the merged JSON on rank 0 and an
/// empty string elsewhere. (Collective: every rank must call it.)
std::string gather_family_json(const std::string& local_json);

}  // namespace cosk
