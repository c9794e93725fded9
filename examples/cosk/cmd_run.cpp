// cosk run INPUT... --parts C --out DIR [--truth LABELS_DIR]: the whole co-skeleton pipeline on a family.
//
//   meshes --(per shape, parallel)--> skeleton, descriptors, histograms
//          ==(family barrier)==> clustering ==> pruning, co-segmentation --> DIR/...
//   each finished shape: outputs + small renders (kept); at the end DIR/family.json, DIR/report.html

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/graph/run_family_mpi.h>
#include <cosk/graph/run_family_pipeline.h>
#include <cosk/graph/trace.h>
#include <cosk/io/labels_io.h>
#include <cosk/io/skeleton_io.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/segmentation_io.h>
#include <cosk/io/write_run_outputs.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/mesh/input_face_map.h>
#include <cosk/segment/evaluate_segmentation.h>
#include <cosk/pipeline/run_family_sequential.h>
#include <cosk/pipeline/shape_failure.h>
#include <cosk/report/render_shape_images.h>
#include <cosk/report/write_report.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>

namespace cosk::cli {

namespace {

struct RunOptions {
  std::vector<std::string> inputs;
  std::string out;
  int parts = 0;
  int threads = 0;
  std::string method = "mcf";
  std::uint64_t seed = 1;
  std::string trace;
  std::string cache;  // folder of the per-shape result cache
  bool fail_fast = false;
  double time_budget = 0.0;
  double branch_context = 0.0;
  std::string up = "y";  // up axis of the family, for the geodesic-distance-to-base descriptor
  bool no_refine = false;  // the paper's plain AASC + k-means, without refine_clusters
  std::string refine_covariate = "auto";  // auto | none | tip (RefineCovariate)
  double covariance_pooling = ClusterParams{}.refinement.covariance_pooling;
  std::size_t max_faces = 0;
  int max_in_flight = 0;
  std::string engine = "graph";
  std::string dot;
  bool mpi = false;
  std::string truth;  // folder of <name>.seg or <name>_labels.txt: accuracy in the report
};

// What the report's accuracy needs of a shape once its mesh is gone: labels and face areas in
// the input's face order.
struct ScoredShape {
  Eigen::VectorXi predicted;
  Eigen::VectorXd area;
};

// Eq. 8 per shape (under the one family matching) and per family, for the shapes whose truth
// is in `dir` (<name>_labels.txt, names mapped to family ids, or <name>.seg). Shapes without a
// truth file are left out; an unreadable truth file is one line on stderr.
void score(const std::filesystem::path& dir, const std::map<std::string, ScoredShape>& shapes,
           ReportParams& report) {
  std::vector<LabelledShape> labelled;
  std::vector<std::vector<std::string>> names_of;
  for (const auto& [name, s] : shapes) {
    const auto txt = dir / (name + "_labels.txt"), seg = dir / (name + ".seg");
    try {
      LabelledShape l{.name = name, .predicted = s.predicted, .truth = {}, .face_area = s.area};
      std::vector<std::string> names;
      if (std::filesystem::exists(txt)) {
        FaceLabels fl = read_face_labels(txt, {.face_count = static_cast<int>(s.predicted.size())});
        l.truth = fl.face_label;
        names = fl.names;
      } else if (std::filesystem::exists(seg)) {
        l.truth = read_segmentation(seg, {.expected_faces = s.predicted.size()});
      } else {
        continue;
      }
      labelled.push_back(std::move(l));
      names_of.push_back(std::move(names));
    } catch (const std::exception& e) {
      std::cerr << "cosk run: truth of " << name << ": " << e.what() << '\n';
    }
  }
  std::vector<std::string> all;
  for (const auto& n : names_of) all.insert(all.end(), n.begin(), n.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  for (size_t i = 0; i < labelled.size(); ++i) {
    if (names_of[i].empty()) continue;
    for (Eigen::Index f = 0; f < labelled[i].truth.size(); ++f)
      if (labelled[i].truth(f) >= 0)
        labelled[i].truth(f) = static_cast<int>(
            std::lower_bound(all.begin(), all.end(), names_of[i][static_cast<size_t>(labelled[i].truth(f))]) -
            all.begin());
  }
  if (labelled.empty()) {
    std::cerr << "cosk run: no truth files for the shapes in " << dir.string() << '\n';
    return;
  }
  try {
    const FamilyAccuracy acc = family_accuracy(labelled);
    report.family_accuracy = acc.accuracy;
    for (size_t i = 0; i < labelled.size(); ++i) report.accuracy[labelled[i].name] = acc.shape_accuracy[i];
    std::cerr << "cosk run: family accuracy " << acc.accuracy << " over " << labelled.size() << " shapes\n";
  } catch (const InvalidInput& e) {
    std::cerr << "cosk run: accuracy: " << e.what() << '\n';
  }
}

// The report's pictures (and, with --truth, what scoring needs), taken while each shape still
// holds its mesh; shapes may be added from several threads.
class ReportPictures {
 public:
  ReportPictures(const ShapeImageParams& params, bool scoring) : params_(params), scoring_(scoring) {}

  void add(const ShapeOutcome& shape) {
    if (!shape.mesh) return;  // nothing to draw: the report shows the shape's counts only
    const auto start = std::chrono::steady_clock::now();
    ShapeImages pics = render_shape_images(shape, params_);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    ScoredShape sc;
    if (scoring_ && shape.segmentation) {
      const Eigen::VectorXd area = face_areas(*shape.mesh);
      sc.predicted.resize(shape.input_face.size());
      sc.area.resize(shape.input_face.size());
      for (Eigen::Index f = 0; f < shape.input_face.size(); ++f) {
        sc.predicted(f) = shape.segmentation->face_label(shape.input_face(f));
        sc.area(f) = area(shape.input_face(f));
      }
    }
    const std::lock_guard lock(mutex_);
    images_.emplace(shape.name, std::move(pics));
    if (sc.predicted.size() > 0) scored_.emplace(shape.name, std::move(sc));
    render_seconds_ += took.count();
  }

  const std::map<std::string, ShapeImages>& images() const { return images_; }
  const std::map<std::string, ScoredShape>& scored() const { return scored_; }
  double render_seconds() const { return render_seconds_; }

 private:
  ShapeImageParams params_;
  bool scoring_;
  std::mutex mutex_;
  std::map<std::string, ShapeImages> images_;
  std::map<std::string, ScoredShape> scored_;
  double render_seconds_ = 0.0;  // summed over shapes
};

void write_report_html(const std::filesystem::path& out, const FamilyResult& result,
                       const ReportPictures& pictures, const PipelineParams& params,
                       ReportParams& report_params, const std::string& truth) {
  if (!truth.empty()) score(truth, pictures.scored(), report_params);
  const auto start = std::chrono::steady_clock::now();
  write_report(out / "report.html", result, pictures.images(), params, report_params);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  std::cout << "cosk run: report.html " << std::filesystem::file_size(out / "report.html") / 1024
            << " KiB; renders " << pictures.render_seconds() << " s (summed over shapes), page "
            << took.count() << " s\n";
}

// One shape as a finished run left it in `out` (its mesh re-read from its input file): what the
// report draws. Used by rank 0 of an MPI run, which never held the other ranks' shapes.
ShapeOutcome load_finished_shape(const std::filesystem::path& out, const nlohmann::json& entry,
                                 const PipelineParams& params) {
  ShapeOutcome shape;
  shape.name = entry.at("name").get<std::string>();
  shape.path = entry.at("path").get<std::string>();
  const Mesh raw = read_mesh(shape.path, params.read);
  shape.mesh = share(validate_mesh(raw, shape.path.filename().string(), params.validate));
  shape.input_face = input_face_map(raw, *shape.mesh);
  shape.vertices = static_cast<int>(shape.mesh->V.rows());
  shape.faces = static_cast<int>(shape.mesh->F.rows());
  const std::filesystem::path dir = out / shape.name;
  SkeletonGraph initial = read_skeleton_graph(dir / "skeleton.ply");  // drawn only: no correspondence
  shape.skeleton = share(Skeleton{.nodes = std::move(initial.nodes), .edges = std::move(initial.edges)});
  shape.coskeleton = share(read_coskeleton(dir / "coskeleton.json", shape.vertices, shape.faces));
  const Eigen::VectorXi input_labels = read_segmentation(dir / "labels.seg", {.expected_faces = raw.F.rows()});
  Segmentation segmentation{.face_label = Eigen::VectorXi::Zero(shape.faces)};
  for (Eigen::Index f = 0; f < input_labels.size(); ++f)
    segmentation.face_label(shape.input_face(f)) = input_labels(f);
  shape.segmentation = share(std::move(segmentation));
  return shape;
}

// Rank 0 of an MPI run: the whole family's report from the merged family.json, the files every
// rank wrote, and the family clustering rank 0 computed.
void write_mpi_report(const std::filesystem::path& out, const nlohmann::json& family,
                      const MpiFamilyResult& mpi, const PipelineParams& params, const RunOptions& options,
                      double wall_seconds) {
  FamilyResult result;
  result.expected_shapes = mpi.local.expected_shapes;
  result.clustering = mpi.family_clustering;
  result.clustering.alpha = mpi.local.clustering.alpha;
  result.wall_seconds = wall_seconds;
  for (const auto& [stage, seconds] : family.at("timings").items())
    if (stage != "wall") result.stage_seconds[stage] = seconds.get<double>();
  for (const auto& f : family.at("failures"))
    result.failures.push_back({.name = f.at("name").get<std::string>(),
                               .path = f.at("path").get<std::string>(),
                               .stage = f.at("stage").get<std::string>(),
                               .error = f.at("error").get<std::string>(),
                               .message = f.at("message").get<std::string>()});
  ReportParams report_params{};
  ReportPictures pictures(report_params.images, !options.truth.empty());
  for (const auto& entry : family.at("shapes")) {
    try {
      ShapeOutcome shape = load_finished_shape(out, entry, params);
      pictures.add(shape);
      shape.mesh.reset();
      result.shapes.push_back(std::move(shape));
    } catch (const std::exception& e) {  // the shape's files are there; only its picture is lost
      std::cerr << "cosk run: report: " << entry.value("name", std::string("?")) << ": " << e.what() << '\n';
    }
  }
  write_report_html(out, result, pictures, params, report_params, options.truth);
}

// `cosk run --mpi` under mpirun: every rank runs its share of the shapes; rank 0 writes
// family.json for the whole family.
int run_mpi(const RunOptions& options, const PipelineParams& params,
            const std::vector<std::filesystem::path>& files) {
  MpiSession session;
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path out = options.out;
  Tracer tracer;
  GraphOptions graph{.threads = options.threads,
                     .max_in_flight = options.max_in_flight,
                     .retain_meshes = false,
                     .tracer = options.trace.empty() ? nullptr : &tracer};
  graph.on_shape_done = [&out](const ShapeOutcome& shape) { write_shape_outputs(out, shape); };
  const MpiFamilyResult result = run_family_mpi(files, params, graph);
  for (const ShapeFailure& failure : result.local.failures) std::cerr << failure_line(failure) << '\n';
  nlohmann::json local = family_json(result.local, params);
  local["engine"] = "mpi";
  const std::string merged = gather_family_json(local.dump());
  if (session.rank() == 0) {
    std::filesystem::create_directories(out);
    std::ofstream(out / "family.json") << merged;
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    write_mpi_report(out, nlohmann::json::parse(merged), result, params, options, wall.count());
    std::cout << "cosk run: " << result.ranks << " ranks, " << result.total_failures
              << " failed, C = " << result.local.clustering.parts << ", results in " << options.out << "\n";
  }
  if (!options.trace.empty())
    tracer.write(session.rank() == 0 ? options.trace : options.trace + ".rank" + std::to_string(session.rank()));
  return result.total_failures == 0 ? ExitCode::ok : ExitCode::invalid_input;
}

// Draws "cosk run: analysed 7/20, finished 3/20, failed 1" on one terminal line.
void draw_progress(const Progress& p) {
  std::fprintf(stderr, "\rcosk run: analysed %d/%d, finished %d/%d, failed %d ", p.analysed, p.total,
               p.finished, p.total, p.failed);
  std::fflush(stderr);
}

int run(const RunOptions& options) {
  PipelineParams params;
  params.method = options.method == "contraction" ? SkeletonMethod::contraction : SkeletonMethod::mcf;
  params.parts = options.parts;
  params.seed = options.seed;
  params.error_policy = options.fail_fast ? ErrorPolicy::fail_fast : ErrorPolicy::skip_shape;
  params.shape_time_budget = options.time_budget;
  params.histograms.branch_context = options.branch_context;
  if (options.up == "none") {
    params.descriptors.gb.mode = BaseMode::geodesic_centre;
  } else {
    const int axis = options.up.back() - 'x';  // validated by the option's check
    params.descriptors.gb.axis = Vec3::Unit(axis) * (options.up.front() == '-' ? -1.0 : 1.0);
  }
  params.cluster.refine = !options.no_refine;
  params.cluster.refine_covariate = options.refine_covariate == "tip"    ? RefineCovariate::tip_distance
                                    : options.refine_covariate == "none" ? RefineCovariate::none
                                                                         : RefineCovariate::automatic;
  params.cluster.refinement.covariance_pooling = options.covariance_pooling;
  params.cache_dir = options.cache;
  if (options.max_faces > 0) params.read.max_faces = options.max_faces;

  std::vector<std::filesystem::path> inputs(options.inputs.begin(), options.inputs.end());
  const auto files = collect_mesh_files(inputs);
  if (files.empty()) {
    std::cerr << "cosk run: no mesh files (.off .obj .ply .stl) in the inputs\n";
    return ExitCode::invalid_input;
  }
  if (options.mpi) return run_mpi(options, params, files);
  const std::filesystem::path out = options.out;
  FamilyResult result;
  Tracer tracer;
  ReportParams report_params{};
  ReportPictures pictures(report_params.images, !options.truth.empty());
  auto keep_images = [&pictures](const ShapeOutcome& shape) { pictures.add(shape); };
  if (options.engine == "sequential") {
    result = run_family_sequential(files, params);
    for (const ShapeOutcome& shape : result.shapes) {
      write_shape_outputs(out, shape);
      keep_images(shape);
    }
  } else {
    GraphOptions graph{.threads = options.threads,
                       .max_in_flight = options.max_in_flight,
                       .retain_meshes = false,  // outputs are written as shapes finish
                       .tracer = options.trace.empty() ? nullptr : &tracer};
    graph.on_shape_done = [&out, &keep_images](const ShapeOutcome& shape) {
      write_shape_outputs(out, shape);
      keep_images(shape);
    };
    if (isatty(STDERR_FILENO)) graph.on_progress = draw_progress;
    result = run_family_pipeline(files, params, graph);
    if (graph.on_progress) std::fputc('\n', stderr);
  }
  for (const ShapeFailure& failure : result.failures) std::cerr << failure_line(failure) << '\n';
  nlohmann::json extra = {{"engine", options.engine}};
  write_family_json(out, result, params, extra);
  write_report_html(out, result, pictures, params, report_params, options.truth);
  if (!options.trace.empty()) tracer.write(options.trace);
  if (!options.dot.empty()) {
    std::ofstream dot(options.dot);
    dot << pipeline_dot();
    if (!dot) throw IoError(options.dot + ": cannot write");
  }
  if (result.clustering.parts_suggested)
    std::cerr << "cosk run: --parts not given; using C = " << result.clustering.parts
              << " suggested by the eigengap\n";
  if (!options.cache.empty())
    std::cout << "cosk run: cache " << options.cache << ": " << result.cache_hits << " of "
              << result.expected_shapes << " shapes reused, " << result.cache_write_failures
              << " entries not written\n";
  std::cout << "cosk run: " << result.shapes.size() << " shapes done, " << result.failures.size()
            << " failed, C = " << result.clustering.parts << ", results in " << options.out << "\n";
  return result.failures.empty() ? ExitCode::ok : ExitCode::invalid_input;
}

}  // namespace

void register_run(CLI::App& app, Action& selected) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "co-skeletons, co-segmentation and report for a family");
  sub->add_option("inputs", options->inputs, "mesh files or folders of them (OFF, OBJ, PLY, STL)")
      ->required();
  sub->add_option("--out", options->out, "output folder")->required();
  sub->add_option("--parts", options->parts, "number of parts C (default: suggested by the eigengap)")
      ->check(CLI::Range(1, 64));
  sub->add_option("--method", options->method, "skeletoniser")
      ->check(CLI::IsMember({"mcf", "contraction"}));
  sub->add_option("--seed", options->seed, "seed of the randomised steps (k-means)");
  sub->add_option("--trace", options->trace, "write a Chrome trace-event JSON of the run");
  sub->add_option("--cache", options->cache,
                  "folder of per-shape results keyed by mesh bytes + parameters: a re-run (another "
                  "--parts, say) skips to clustering");
  sub->add_flag("--fail-fast", options->fail_fast, "stop at the first failing shape");
  sub->add_option("--time-budget", options->time_budget, "seconds per shape (0: unlimited)")
      ->check(finite_number_in(0.0));
  sub->add_option("--max-faces", options->max_faces, "largest accepted mesh, in faces");
  sub->add_option("--branch-context", options->branch_context,
                  "mix each edge's histograms with its skeleton branch's, 0 (paper) .. 1 (whole "
                  "branch): for families whose parts are whole branches (bench/ACCURACY.md)")
      ->check(finite_number_in(0.0, 1.0));
  sub->add_option("--up", options->up,
                  "the family's up axis: the base of the geodesic-distance-to-base descriptor is "
                  "the lowest part along it; 'none' for families not consistently oriented "
                  "(orientation-free geodesic centre instead)")
      ->check(CLI::IsMember({"x", "y", "z", "-x", "-y", "-z", "none"}))
      ->capture_default_str();
  sub->add_flag("--no-refine", options->no_refine,
                "cluster as the paper does (AASC + k-means), without the Gaussian refinement of "
                "the clusters (refine_clusters, bench/ACCURACY.md)");
  sub->add_option("--refine-covariate", options->refine_covariate,
                  "'tip': the refinement's cluster means drift with each edge's skeleton distance "
                  "to the nearest tip (limbs); 'auto': tip when at most a quarter of the "
                  "skeletons have a loop (chair frames: there a leg and the seat would merge); "
                  "'none': plain Gaussians (bench/ACCURACY.md)")
      ->check(CLI::IsMember({"auto", "none", "tip"}))
      ->capture_default_str();
  sub->add_option("--covariance-pooling", options->covariance_pooling,
                  "shrink each cluster's covariance in the refinement toward the pooled one, by "
                  "this many mean-sized clusters of pseudo-rows (0: own covariances; small parts "
                  "then need more edges than the features have dimensions)")
      ->check(finite_number_in(0.0))
      ->capture_default_str();
  sub->add_option("--max-in-flight", options->max_in_flight,
                  "shapes in their per-shape stages at once (0: unbounded)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--mpi", options->mpi, "spread the shapes over MPI ranks (run under mpirun)");
  sub->add_option("--dot", options->dot, "write the flow graph as Graphviz DOT");
  sub->add_option("--engine", options->engine, "flow graph, or the sequential reference")
      ->check(CLI::IsMember({"graph", "sequential"}));
  sub->add_option("--truth", options->truth,
                  "folder of true labels (<name>.seg or <name>_labels.txt): accuracy in report.html")
      ->check(CLI::ExistingDirectory);
  add_threads_option(*sub, options->threads);
  sub->callback([options, &selected] {
    selected = [options] { return with_threads(options->threads, [&] { return run(*options); }); };
  });
}

}  // namespace cosk::cli
