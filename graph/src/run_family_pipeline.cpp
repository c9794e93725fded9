#include <cosk/graph/run_family_pipeline.h>

#include <cosk/core/parallel_for.h>
#include <cosk/graph/trace.h>
#include <cosk/mesh/input_face_map.h>
#include <cosk/pipeline/run_family_sequential.h>
#include <cosk/pipeline/shape_cache.h>
#include <cosk/pipeline/shape_failure.h>

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

namespace fs = std::filesystem;
namespace flow = oneapi::tbb::flow;

namespace cosk {

namespace {

using Clock = std::chrono::steady_clock;

// ThreadSanitizer's view of the graph (no-ops outside TSan builds; see cosk/core/parallel_for.h).
// The uninstrumented TBB scheduler passes messages between threads, so TSan sees neither the
// edge from one node body to the next nor the copies TBB makes of a message on the way. Two
// annotations model them: every message type ends with a Handoff member, whose copy (the last
// member copied) publishes the whole message; and every node body starts by acquiring what was
// published and ends by publishing its own writes (handed_off). A race TSan reports inside a
// node body is then one between bodies that really ran concurrently.
const int handoff_edge = 0;  // only its address is used

struct Handoff {
  Handoff() = default;
  Handoff(const Handoff&) noexcept { happens_before(&handoff_edge); }
  Handoff& operator=(const Handoff&) noexcept {
    happens_before(&handoff_edge);
    return *this;
  }
};

template <class Body>
auto handed_off(Body body) {
  return [body = std::move(body)](auto&&... args) -> decltype(auto) {
    happens_after(&handoff_edge);
    struct PublishOnExit {
      ~PublishOnExit() { happens_before(&handoff_edge); }
    } publish;
    return body(std::forward<decltype(args)>(args)...);
  };
}

// A shape travelling through the graph. Copies are cheap (shared pointers to immutable values);
// each node returns a copy with one more result filled in.
struct Token {
  int index = -1;  // position in name order
  ShapeOutcome shape{};
  Shared<Mesh> raw{};                    // read, not yet validated
  Shared<Skeleton> initial{};            // raw skeleton, before resampling
  std::shared_ptr<const ShapeFailure> failure{};
  std::map<std::string, double> seconds{};  // busy time per stage
  Clock::time_point start{};
  std::string cache_key{};  // "" when the run has no cache (or the file is unreadable)
  bool cached = false;    // per-shape results restored from the cache: skip to the barrier
  Handoff handoff{};      // last: see Handoff
};

// One descriptor of one shape, joined back by key.
struct DescriptorToken {
  int index = -1;
  Shared<Eigen::VectorXd> values{};
  std::shared_ptr<const ShapeFailure> failure{};
  double seconds = 0.0;
  Handoff handoff{};  // last: see Handoff
};

// The shapes that reached the barrier, name order. Shared, not copied: TBB copies every message
// into the task that consumes it, and the family is the one large message; the nodes it passes
// through (cluster, then scatter) use it one after the other.
struct Family {
  std::shared_ptr<std::vector<Token>> shapes = std::make_shared<std::vector<Token>>();
  Handoff handoff;  // last: see Handoff
};

int key_of(const Token& t) { return t.index; }
int key_of(const DescriptorToken& t) { return t.index; }

// Runs one stage body for a shape: skips failed shapes, honours cancellation, times and traces
// the body, turns exceptions into the shape's failure (or rethrows under fail_fast) and enforces
// the time budget, exactly as run_family_sequential does.
class StageRunner {
 public:
  StageRunner(const PipelineParams& params, const GraphOptions& options)
      : params_(params), options_(options) {}

  template <class Body>
  void operator()(Token& token, const std::string& stage, Body&& body, bool budgeted = true) const {
    if (token.failure) return;
    if (cancelled()) {
      token.failure = cancelled_failure(token.shape.path, stage);
      return;
    }
    const auto start = Clock::now();
    try {
      body();
    } catch (...) {
      if (params_.error_policy == ErrorPolicy::fail_fast) throw;
      token.failure = std::make_shared<const ShapeFailure>(
          describe_failure(token.shape.path, stage, std::current_exception()));
    }
    token.seconds[stage] += std::chrono::duration<double>(Clock::now() - start).count();
    if (options_.tracer) options_.tracer->record(stage, token.shape.name, start);
    if (!token.failure && budgeted && params_.shape_time_budget > 0 &&
        std::chrono::duration<double>(Clock::now() - token.start).count() > params_.shape_time_budget) {
      try {
        throw time_budget_error(params_.shape_time_budget, stage);
      } catch (...) {
        if (params_.error_policy == ErrorPolicy::fail_fast) throw;
        token.failure = std::make_shared<const ShapeFailure>(
            describe_failure(token.shape.path, stage, std::current_exception()));
      }
    }
  }

  bool cancelled() const { return options_.cancel && options_.cancel->load(); }

  static std::shared_ptr<const ShapeFailure> cancelled_failure(const fs::path& path,
                                                               const std::string& stage) {
    return std::make_shared<const ShapeFailure>(ShapeFailure{.name = path.stem().string(),
                                                             .path = path,
                                                             .stage = stage,
                                                             .error = "Cancelled",
                                                             .message = path.filename().string() +
                                                                        ": cancelled"});
  }

 private:
  const PipelineParams& params_;
  const GraphOptions& options_;
};

void merge_seconds(std::map<std::string, double>& into, const std::map<std::string, double>& from) {
  for (const auto& [stage, s] : from) into[stage] += s;
}

}  // namespace

FamilyResult run_family_pipeline(const std::vector<fs::path>& meshes, const PipelineParams& params,
                                 const PipelineSteps& steps, const GraphOptions& options,
                                 const std::vector<ExtraStage>& extra_stages) {
  const auto run_start = Clock::now();
  const std::vector<fs::path> files = order_by_shape_name(meshes);
  const int total = static_cast<int>(files.size());
  FamilyResult result;
  result.expected_shapes = total;
  const StageRunner stage(params, options);

  // Written by the two serial nodes (gather, done), which may run at the same time: guarded.
  std::mutex bookkeeping;
  std::vector<std::optional<Token>> finished(static_cast<size_t>(total));
  std::vector<ShapeFailure> failures;
  Progress progress{.total = total};
  auto report = [&] {  // called with `bookkeeping` held, so callbacks never overlap
    if (options.on_progress) options.on_progress(progress);
  };

  const int threads = options.threads > 0 ? options.threads : oneapi::tbb::info::default_concurrency();
  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    flow::graph g;
    const auto in_flight = static_cast<size_t>(options.max_in_flight > 0 ? options.max_in_flight : total + 1);

    // --- per shape, before the barrier -----------------------------------------------------
    int next = 0;
    std::set<std::string> names;
    flow::input_node<Token> source(g, handed_off([&](oneapi::tbb::flow_control& control) {
      if (next >= total || stage.cancelled()) {
        control.stop();
        return Token{};
      }
      Token token{.index = next, .shape = {.name = files[static_cast<size_t>(next)].stem().string(),
                                           .path = files[static_cast<size_t>(next)]}};
      ++next;
      token.start = Clock::now();
      if (!names.insert(token.shape.name).second) {
        stage(token, "read", [&] { throw duplicate_name_error(token.shape.path); });
      }
      return token;
    }));
    flow::limiter_node<Token> front_limit(g, in_flight);

    std::atomic<int> cache_hits = 0, cache_write_failures = 0;
    flow::function_node<Token, Token> read(g, flow::unlimited, handed_off([&](Token t) {
      if (!t.failure) t.cache_key = cache_key_or_empty(t.shape.path, params);
      if (!t.cache_key.empty()) {
        if (auto cached = read_cached_shape(params.cache_dir, t.cache_key)) {
          restore_cached_shape(t.shape, std::move(*cached));
          t.cached = true;
          ++cache_hits;
          return t;
        }
      }
      stage(t, "read", [&] { t.raw = share(steps.read(t.shape.path)); });
      return t;
    }));
    flow::function_node<Token, Token> validate(g, flow::unlimited, handed_off([&](Token t) {
      if (t.cached) return t;
      stage(t, "validate", [&] {
        t.shape.mesh = share(steps.validate(*t.raw, t.shape.path.filename().string()));
        t.shape.input_face = input_face_map(*t.raw, *t.shape.mesh);
        t.shape.vertices = static_cast<int>(t.shape.mesh->V.rows());
        t.shape.faces = static_cast<int>(t.shape.mesh->F.rows());
      });
      t.raw.reset();
      return t;
    }));
    flow::function_node<Token, Token> skeletonize(g, flow::unlimited, handed_off([&](Token t) {
      if (t.cached) return t;
      stage(t, "skeleton", [&] { t.initial = share(steps.skeletonize(*t.shape.mesh)); });
      return t;
    }));
    flow::function_node<Token, Token> refine(g, flow::unlimited, handed_off([&](Token t) {
      if (t.cached) return t;
      stage(t, "refine_skeleton", [&] {
        t.shape.skeleton = share(steps.refine_skeleton(*t.shape.mesh, *t.initial));
      });
      t.initial.reset();
      return t;
    }));
    flow::broadcast_node<Token> fan_out(g);

    std::vector<std::unique_ptr<flow::function_node<Token, DescriptorToken>>> descriptor_nodes;
    for (int k = 0; k < descriptor_count; ++k) {
      const std::string name = descriptor_names[static_cast<size_t>(k)];
      descriptor_nodes.push_back(std::make_unique<flow::function_node<Token, DescriptorToken>>(
          g, flow::unlimited, handed_off([&, k, name](Token t) {
            DescriptorToken out{.index = t.index};
            if (t.cached) return out;
            stage(t, name, [&] {
              out.values = share(steps.descriptors[static_cast<size_t>(k)](*t.shape.mesh));
            }, /*budgeted=*/false);
            out.failure = t.failure;
            if (auto it = t.seconds.find(name); it != t.seconds.end()) out.seconds = it->second;
            return out;
          })));
    }
    using Joined = std::tuple<Token, DescriptorToken, DescriptorToken, DescriptorToken,
                              DescriptorToken, DescriptorToken>;
    auto key_token = handed_off([](const Token& t) { return key_of(t); });
    auto key_descriptor = handed_off([](const DescriptorToken& t) { return key_of(t); });
    flow::join_node<Joined, flow::key_matching<int>> join(g, key_token, key_descriptor, key_descriptor,
                                                          key_descriptor, key_descriptor, key_descriptor);

    flow::function_node<Joined, Token> histograms(g, flow::unlimited, handed_off([&](const Joined& joined) {
      Token t = std::get<0>(joined);
      if (t.cached) return t;
      const std::array<const DescriptorToken*, descriptor_count> parts = {
          &std::get<1>(joined), &std::get<2>(joined), &std::get<3>(joined), &std::get<4>(joined),
          &std::get<5>(joined)};
      for (int k = 0; k < descriptor_count; ++k) {
        const DescriptorToken& d = *parts[static_cast<size_t>(k)];
        t.seconds[descriptor_names[static_cast<size_t>(k)]] += d.seconds;
        if (!t.failure && d.failure) t.failure = d.failure;  // first failing descriptor in k order
      }
      // The time budget covers the descriptors too, checked once they are all in.
      stage(t, "histograms", [&] {
        FaceDescriptors descriptors;
        descriptors.values.resize(t.shape.mesh->F.rows(), descriptor_count);
        for (int k = 0; k < descriptor_count; ++k)
          descriptors.values.col(k) = *parts[static_cast<size_t>(k)]->values;
        t.shape.descriptors = share(std::move(descriptors));
        t.shape.histograms = share(steps.histograms(*t.shape.mesh, *t.shape.skeleton, *t.shape.descriptors));
      });
      if (!t.failure && !t.cache_key.empty() && !store_in_cache(params.cache_dir, t.cache_key, t.shape))
        ++cache_write_failures;
      return t;
    }));

    // --- the barrier ----------------------------------------------------------------------------
    std::vector<std::optional<Token>> arrived(static_cast<size_t>(total));
    int arrivals = 0;
    using GatherNode = flow::multifunction_node<Token, std::tuple<Family, flow::continue_msg>>;
    GatherNode gather(g, flow::serial, handed_off([&](Token t, GatherNode::output_ports_type& ports) {
      std::unique_lock lock(bookkeeping);
      ++arrivals;
      ++progress.analysed;
      merge_seconds(result.stage_seconds, t.seconds);
      t.seconds.clear();
      if (t.failure) {
        failures.push_back(*t.failure);
        ++progress.failed;
      } else {
        if (!options.retain_meshes) {  // keep only the small per-shape results at the barrier
          t.shape.mesh.reset();
          t.shape.descriptors.reset();
        }
        arrived[static_cast<size_t>(t.index)] = std::move(t);
      }
      report();
      lock.unlock();
      std::get<1>(ports).try_put(flow::continue_msg());  // frees a front slot
      if (arrivals == total) {
        Family family;
        for (auto& slot : arrived)
          if (slot) family.shapes->push_back(std::move(*slot));
        std::get<0>(ports).try_put(std::move(family));
      }
    }));

    flow::function_node<Family, Family> cluster(g, flow::serial, handed_off([&](const Family& family) {
      if (family.shapes->empty() || stage.cancelled()) return family;
      std::vector<std::string> names;
      std::vector<EdgeHistograms> all;
      all.reserve(family.shapes->size());
      for (const Token& t : *family.shapes) {
        names.push_back(t.shape.name);
        all.push_back(*t.shape.histograms);
      }
      const auto start = Clock::now();
      result.clustering = steps.cluster(names, all);
      result.stage_seconds["cluster"] += std::chrono::duration<double>(Clock::now() - start).count();
      if (options.tracer) options.tracer->record("cluster", "", start);
      for (size_t id = 0; id < family.shapes->size(); ++id)
        (*family.shapes)[id].shape.cluster_labels = result.clustering.edge_labels[id];
      return family;
    }));

    // --- per shape, after the barrier --------------------------------------------------------------
    using ScatterNode = flow::multifunction_node<Family, std::tuple<Token>>;
    ScatterNode scatter(g, flow::serial, handed_off([&](const Family& family, ScatterNode::output_ports_type& ports) {
      for (Token& t : *family.shapes) {
        t.start = Clock::now();
        if (!family.shapes->empty() && result.clustering.edge_labels.empty())
          t.failure = StageRunner::cancelled_failure(t.shape.path, "cluster");
        std::get<0>(ports).try_put(std::move(t));
      }
    }));
    flow::queue_node<Token> back_queue(g);
    flow::limiter_node<Token> back_limit(g, in_flight);
    flow::function_node<Token, Token> reload(g, flow::unlimited, handed_off([&](Token t) {
      if (t.shape.mesh) return t;
      stage(t, "reload", [&] {
        t.shape.mesh = share(steps.validate(steps.read(t.shape.path), t.shape.path.filename().string()));
      }, false);
      return t;
    }));
    flow::function_node<Token, Token> semantic(g, flow::unlimited, handed_off([&](Token t) {
      stage(t, "prune_semantic", [&] {
        t.shape.semantic_labels = steps.prune_semantic(*t.shape.skeleton, t.shape.cluster_labels);
      }, false);
      return t;
    }));
    flow::function_node<Token, Token> prune(g, flow::unlimited, handed_off([&](Token t) {
      stage(t, "prune_skeleton", [&] {
        t.shape.coskeleton = share(steps.prune_skeleton(*t.shape.skeleton, t.shape.semantic_labels));
      }, false);
      return t;
    }));
    flow::function_node<Token, Token> segment(g, flow::unlimited, handed_off([&](Token t) {
      stage(t, "cosegment", [&] {
        t.shape.segmentation = share(steps.cosegment(*t.shape.mesh, *t.shape.coskeleton,
                                                     result.clustering.parts));
      }, false);
      return t;
    }));
    std::vector<std::unique_ptr<flow::function_node<Token, Token>>> extra_nodes;
    for (const ExtraStage& extra : extra_stages)
      extra_nodes.push_back(std::make_unique<flow::function_node<Token, Token>>(
          g, flow::unlimited, handed_off([&](Token t) {
            stage(t, extra.name, [&] { extra.run(t.shape); }, false);
            return t;
          })));
    using DoneNode = flow::multifunction_node<Token, std::tuple<flow::continue_msg>>;
    DoneNode done(g, flow::serial, handed_off([&](Token t, DoneNode::output_ports_type& ports) {
      std::unique_lock lock(bookkeeping);
      merge_seconds(result.stage_seconds, t.seconds);
      t.seconds.clear();
      ++progress.finished;
      if (t.failure) {
        failures.push_back(*t.failure);
        ++progress.failed;
      } else {
        if (options.on_shape_done) {
          try {
            options.on_shape_done(t.shape);
          } catch (...) {
            if (params.error_policy == ErrorPolicy::fail_fast) throw;
            failures.push_back(describe_failure(t.shape.path, "write", std::current_exception()));
            ++progress.failed;
            t.failure = std::make_shared<const ShapeFailure>(failures.back());
          }
        }
        if (!t.failure) {
          if (!options.retain_meshes) t.shape.mesh.reset();
          finished[static_cast<size_t>(t.index)] = std::move(t);
        }
      }
      report();
      lock.unlock();
      std::get<0>(ports).try_put(flow::continue_msg());  // frees a back slot
    }));

    // --- wiring ------------------------------------------------------------------------------------
    flow::make_edge(source, front_limit);
    flow::make_edge(front_limit, read);
    flow::make_edge(read, validate);
    flow::make_edge(validate, skeletonize);
    flow::make_edge(skeletonize, refine);
    flow::make_edge(refine, fan_out);
    flow::make_edge(fan_out, flow::input_port<0>(join));
    flow::make_edge(fan_out, *descriptor_nodes[0]);
    flow::make_edge(fan_out, *descriptor_nodes[1]);
    flow::make_edge(fan_out, *descriptor_nodes[2]);
    flow::make_edge(fan_out, *descriptor_nodes[3]);
    flow::make_edge(fan_out, *descriptor_nodes[4]);
    flow::make_edge(*descriptor_nodes[0], flow::input_port<1>(join));
    flow::make_edge(*descriptor_nodes[1], flow::input_port<2>(join));
    flow::make_edge(*descriptor_nodes[2], flow::input_port<3>(join));
    flow::make_edge(*descriptor_nodes[3], flow::input_port<4>(join));
    flow::make_edge(*descriptor_nodes[4], flow::input_port<5>(join));
    flow::make_edge(join, histograms);
    flow::make_edge(histograms, gather);
    flow::make_edge(flow::output_port<1>(gather), front_limit.decrementer());
    flow::make_edge(flow::output_port<0>(gather), cluster);
    flow::make_edge(cluster, scatter);
    flow::make_edge(flow::output_port<0>(scatter), back_queue);
    flow::make_edge(back_queue, back_limit);
    flow::make_edge(back_limit, reload);
    flow::make_edge(reload, semantic);
    flow::make_edge(semantic, prune);
    flow::make_edge(prune, segment);
    flow::sender<Token>* last = &segment;
    for (auto& node : extra_nodes) {
      flow::make_edge(*last, *node);
      last = node.get();
    }
    flow::make_edge(*last, done);
    flow::make_edge(flow::output_port<0>(done), back_limit.decrementer());

    happens_before(&handoff_edge);  // the graph as built, and what the caller wrote before
    source.activate();
    g.wait_for_all();
    happens_after(&handoff_edge);   // everything the bodies wrote
    result.cache_hits = cache_hits.load();
    result.cache_write_failures = cache_write_failures.load();

  });

  // After a cancellation, shapes never started or stopped at the barrier are failures too.
  std::set<fs::path> failed;
  for (const ShapeFailure& f : failures) failed.insert(f.path);
  for (int i = 0; i < total; ++i) {
    const fs::path& path = files[static_cast<size_t>(i)];
    if (!finished[static_cast<size_t>(i)] && !failed.count(path))
      failures.push_back(*StageRunner::cancelled_failure(path, "barrier"));
  }

  for (auto& slot : finished)
    if (slot) result.shapes.push_back(std::move(slot->shape));
  std::sort(failures.begin(), failures.end(),
            [](const ShapeFailure& a, const ShapeFailure& b) { return a.path < b.path; });
  result.failures = std::move(failures);
  result.cancelled = options.cancel && options.cancel->load();
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - run_start).count();
  return result;
}

FamilyResult run_family_pipeline(const std::vector<fs::path>& meshes, const PipelineParams& params,
                                 const GraphOptions& options) {
  return run_family_pipeline(meshes, params, default_pipeline_steps(params), options);
}

std::string pipeline_dot(const std::vector<ExtraStage>& extra_stages) {
  std::string dot =
      "digraph cosk_pipeline {\n"
      "  rankdir=LR; node [shape=box, fontname=Helvetica];\n"
      "  source [label=\"mesh paths\", shape=oval]; front_limit [label=\"limiter\\n(max in flight)\", shape=diamond];\n"
      "  gather [label=\"gather\\n(family barrier)\", shape=doubleoctagon]; cluster [label=\"cluster\\n(affinities, AASC, k-means)\"];\n"
      "  join [label=\"join by shape key\", shape=invtriangle]; scatter [shape=triangle];\n"
      "  back_queue [label=\"queue\", shape=cylinder]; back_limit [label=\"limiter\", shape=diamond];\n"
      "  source -> front_limit -> read -> validate -> skeleton -> refine_skeleton;\n"
      "  refine_skeleton -> join;\n";
  for (const char* d : descriptor_names) dot += std::string("  refine_skeleton -> ") + d + " -> join;\n";
  dot += "  join -> histograms -> gather -> cluster -> scatter -> back_queue -> back_limit -> reload\n"
         "  reload -> prune_semantic -> prune_skeleton -> cosegment";
  for (const ExtraStage& extra : extra_stages) dot += " -> \"" + extra.name + "\"";
  dot += " -> done;\n"
         "  gather -> front_limit [style=dashed, label=\"decrement\"];\n"
         "  done -> back_limit [style=dashed, label=\"decrement\"];\n}\n";
  return dot;
}

}  // namespace cosk
