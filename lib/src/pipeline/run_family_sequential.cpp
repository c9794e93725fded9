#include <cosk/pipeline/run_family_sequential.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/input_face_map.h>
#include <cosk/pipeline/shape_cache.h>
#include <cosk/pipeline/shape_failure.h>

#include <algorithm>
#include <chrono>
#include <set>

namespace fs = std::filesystem;

namespace cosk {

namespace {

bool is_mesh_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Times one stage into `seconds[stage]` and enforces the per-shape time budget after it.
struct StageTimer {
  std::map<std::string, double>& seconds;
  Clock::time_point shape_start;
  double budget;

  template <class F>
  auto operator()(const std::string& stage, std::string& current, F&& body) {
    current = stage;
    const auto start = Clock::now();
    auto result = body();
    seconds[stage] += seconds_since(start);
    if (budget > 0 && seconds_since(shape_start) > budget)
      throw time_budget_error(budget, stage);
    return result;
  }
};

}  // namespace

std::vector<fs::path> collect_mesh_files(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path& input : inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      for (const auto& entry : fs::directory_iterator(input, ec))
        if (entry.is_regular_file() && is_mesh_extension(entry.path())) files.push_back(entry.path());
      if (ec) throw IoError(input.string() + ": cannot list folder: " + ec.message());
    } else if (fs::exists(input, ec)) {
      files.push_back(input);
    } else {
      throw InvalidInput(input.string() + ": no such file or folder");
    }
  }
  files = order_by_shape_name(std::move(files));
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

std::vector<fs::path> order_by_shape_name(std::vector<fs::path> files) {
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return std::make_pair(a.stem().string(), a.string()) < std::make_pair(b.stem().string(), b.string());
  });
  return files;
}

FamilyResult run_family_sequential(const std::vector<fs::path>& meshes, const PipelineParams& params,
                                   const PipelineSteps& steps) {
  const auto run_start = Clock::now();
  FamilyResult result;
  result.expected_shapes = static_cast<int>(meshes.size());
  const std::vector<fs::path> files = order_by_shape_name(meshes);

  auto fail = [&](const fs::path& path, const std::string& stage) {
    if (params.error_policy == ErrorPolicy::fail_fast) throw;
    result.failures.push_back(describe_failure(path, stage, std::current_exception()));
  };

  // Per shape, before the barrier.
  std::set<std::string> names;
  for (const fs::path& path : files) {
    const std::string name = path.stem().string();
    std::string stage = "read";
    try {
      if (!names.insert(name).second) throw duplicate_name_error(path);
      StageTimer timed{result.stage_seconds, Clock::now(), params.shape_time_budget};
      ShapeOutcome shape{.name = name, .path = path};
      const std::string cache_key = cache_key_or_empty(path, params);
      if (!cache_key.empty()) {
        if (auto cached = read_cached_shape(params.cache_dir, cache_key)) {
          restore_cached_shape(shape, std::move(*cached));
          ++result.cache_hits;
          result.shapes.push_back(std::move(shape));
          continue;
        }
      }
      Mesh raw = timed("read", stage, [&] { return steps.read(path); });
      shape.mesh = share(timed("validate", stage, [&] {
        return steps.validate(raw, path.filename().string());
      }));
      shape.input_face = input_face_map(raw, *shape.mesh);
      shape.vertices = static_cast<int>(shape.mesh->V.rows());
      shape.faces = static_cast<int>(shape.mesh->F.rows());
      Skeleton initial = timed("skeleton", stage, [&] { return steps.skeletonize(*shape.mesh); });
      shape.skeleton = share(timed("refine_skeleton", stage, [&] {
        return steps.refine_skeleton(*shape.mesh, initial);
      }));
      FaceDescriptors descriptors;
      descriptors.values.resize(shape.mesh->F.rows(), descriptor_count);
      for (int k = 0; k < descriptor_count; ++k)
        descriptors.values.col(k) = timed(descriptor_names[static_cast<size_t>(k)], stage, [&] {
          return steps.descriptors[static_cast<size_t>(k)](*shape.mesh);
        });
      shape.descriptors = share(std::move(descriptors));
      shape.histograms = share(timed("histograms", stage, [&] {
        return steps.histograms(*shape.mesh, *shape.skeleton, *shape.descriptors);
      }));
      if (!cache_key.empty() && !store_in_cache(params.cache_dir, cache_key, shape))
        ++result.cache_write_failures;
      result.shapes.push_back(std::move(shape));
    } catch (...) {
      fail(path, stage);
    }
  }

  // The family barrier.
  if (!result.shapes.empty()) {
    std::vector<std::string> names;
    std::vector<EdgeHistograms> histograms;
    histograms.reserve(result.shapes.size());
    for (const auto& shape : result.shapes) {
      names.push_back(shape.name);
      histograms.push_back(*shape.histograms);
    }
    const auto start = Clock::now();
    result.clustering = steps.cluster(names, histograms);
    result.stage_seconds["cluster"] += seconds_since(start);
  }

  // Per shape, after the barrier.
  std::vector<ShapeOutcome> finished;
  for (size_t id = 0; id < result.shapes.size(); ++id) {
    ShapeOutcome& shape = result.shapes[id];
    std::string stage;
    try {
      StageTimer timed{result.stage_seconds, Clock::now(), 0.0};
      if (!shape.mesh)  // from the cache: only the mesh's file was kept
        shape.mesh = share(timed("reload", stage, [&] {
          return steps.validate(steps.read(shape.path), shape.path.filename().string());
        }));
      shape.cluster_labels = result.clustering.edge_labels[id];
      shape.semantic_labels = timed("prune_semantic", stage, [&] {
        return steps.prune_semantic(*shape.skeleton, shape.cluster_labels);
      });
      shape.coskeleton = share(timed("prune_skeleton", stage, [&] {
        return steps.prune_skeleton(*shape.skeleton, shape.semantic_labels);
      }));
      shape.segmentation = share(timed("cosegment", stage, [&] {
        return steps.cosegment(*shape.mesh, *shape.coskeleton, result.clustering.parts);
      }));
      finished.push_back(std::move(shape));
    } catch (...) {
      fail(shape.path, stage);
    }
  }
  result.shapes = std::move(finished);
  std::sort(result.failures.begin(), result.failures.end(),
            [](const ShapeFailure& a, const ShapeFailure& b) { return a.path < b.path; });
  result.wall_seconds = seconds_since(run_start);
  return result;
}

FamilyResult run_family_sequential(const std::vector<fs::path>& meshes, const PipelineParams& params) {
  return run_family_sequential(meshes, params, default_pipeline_steps(params));
}

}  // namespace cosk
