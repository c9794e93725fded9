#pragma once
/// \file
/// Chrome trace-event recording of a pipeline run: one complete ("X") span per stage and shape,
/// on the thread that ran it. Open the file in Perfetto (ui.perfetto.dev) or chrome://tracing.

#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace cosk {

class Tracer {
 public:
  struct Span {
    std::string stage;   ///< stage name ("skeleton", "sdf", "cluster", ...)
    std::string shape;   ///< shape name, empty for family-wide stages
    int thread = 0;      ///< small id of the worker thread, in order of first appearance
    double start_us = 0;     ///< microseconds since the tracer was created
    double duration_us = 0;  ///< microseconds
  };

  Tracer();

  /// Records a span that started at `start` and ends now. Thread-safe.
  void record(std::string stage, std::string shape, std::chrono::steady_clock::time_point start);

  /// The spans recorded so far, ordered by start time then stage then shape.
  std::vector<Span> spans() const;

  /// The trace as Chrome trace-event JSON: {"traceEvents": [{"ph": "X", ...}, ...]}.
  std::string to_json() const;

  /// Writes `to_json()` to `path`. \throws IoError naming the file.
  void write(const std::filesystem::path& path) const;

 private:
  std::chrono::steady_clock::time_point origin_;
  mutable std::mutex mutex_;
  std::vector<Span> spans_;
  std::vector<std::size_t> thread_hashes_;
};

}  // namespace cosk
