#pragma once
/// \file
/// Execution options of the flow-graph engine: threads, bounded memory, cancellation, progress,
/// tracing. They change how a run executes, never its results.

#include <cosk/pipeline/family_result.h>

#include <atomic>
#include <functional>
#include <memory>

namespace cosk {

class Tracer;

/// Progress of a run, reported from one thread at a time.
struct Progress {
  int analysed = 0;  ///< shapes that reached the family barrier (or failed before it)
  int finished = 0;  ///< shapes fully done after the barrier (or failed after it)
  int failed = 0;    ///< shapes failed so far
  int total = 0;     ///< shapes in the run
};

struct GraphOptions {
  int threads = 0;        ///< worker threads of the run's task arena; 0: all cores
  int max_in_flight = 0;  ///< shapes in their per-shape stages at once; 0: unbounded
  /// Keep every shape's mesh and descriptors in the result. false: they are dropped at the
  /// barrier and the mesh is read again after it, so memory holds only the small per-shape
  /// results (skeletons, histograms) for the whole family.
  bool retain_meshes = true;
  /// Set to true from any thread to stop the run: shapes not yet done are recorded as failed
  /// ("cancelled") and the result has `cancelled == true`.
  std::shared_ptr<std::atomic<bool>> cancel{};
  std::function<void(const Progress&)> on_progress{};      ///< called after each shape step
  std::function<void(const ShapeOutcome&)> on_shape_done{};  ///< called once per finished shape
  Tracer* tracer = nullptr;  ///< records a span per stage and shape when set
};

}  // namespace cosk
