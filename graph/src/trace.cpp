#include <cosk/graph/trace.h>

#include <cosk/core/errors.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <thread>

namespace cosk {

Tracer::Tracer() : origin_(std::chrono::steady_clock::now()) {}

void Tracer::record(std::string stage, std::string shape, std::chrono::steady_clock::time_point start) {
  const auto end = std::chrono::steady_clock::now();
  const std::size_t hash = std::hash<std::thread::id>{}(std::this_thread::get_id());
  std::lock_guard lock(mutex_);
  auto it = std::find(thread_hashes_.begin(), thread_hashes_.end(), hash);
  if (it == thread_hashes_.end()) it = thread_hashes_.insert(thread_hashes_.end(), hash);
  spans_.push_back({.stage = std::move(stage),
                    .shape = std::move(shape),
                    .thread = static_cast<int>(it - thread_hashes_.begin()),
                    .start_us = std::chrono::duration<double, std::micro>(start - origin_).count(),
                    .duration_us = std::chrono::duration<double, std::micro>(end - start).count()});
}

std::vector<Tracer::Span> Tracer::spans() const {
  std::vector<Span> copy;
  {
    std::lock_guard lock(mutex_);
    copy = spans_;
  }
  std::sort(copy.begin(), copy.end(), [](const Span& a, const Span& b) {
    return std::tie(a.start_us, a.stage, a.shape) < std::tie(b.start_us, b.stage, b.shape);
  });
  return copy;
}

std::string Tracer::to_json() const {
  nlohmann::json events = nlohmann::json::array();
  for (const Span& span : spans()) {
    nlohmann::json event = {{"name", span.stage}, {"cat", "cosk"},      {"ph", "X"},
                            {"ts", span.start_us}, {"dur", span.duration_us}, {"pid", 1},
                            {"tid", span.thread}};
    if (!span.shape.empty()) event["args"] = {{"shape", span.shape}};
    events.push_back(std::move(event));
  }
  return nlohmann::json{{"traceEvents", events}, {"displayTimeUnit", "ms"}}.dump(1) + "\n";
}

void Tracer::write(const std::filesystem::path& path) const {
  std::ofstream out(path, std::ios::binary);
  out << to_json();
  if (!out) throw IoError(path.string() + ": cannot write trace");
}

}  // namespace cosk
