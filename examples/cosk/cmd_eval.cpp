// cosk eval: scores predicted segmentations against ground truth, per shape and per family.
//
//   pred DIR/<name>/labels.seg | DIR/<name>.seg ─┐
//   truth <name>_labels.txt | <name>.seg ────────┼─> family_accuracy (Eq. 8, one matching)
//   truth [seg/]<name>/<name>_<k>.seg (humans) ──┼─> benchmark_metrics (Chen et al. 2009)
//   meshes <name>.off | off/<name>.off (areas) ──┘        -> table on stdout, --json FILE
//
// Truth folders are searched in the order given (--truth may repeat), meshes in --meshes and
// then the truth folders. Exit 0 when every predicted shape was scored, 3 when some could not be
// (one line each on stderr; the others are still scored), 2 on usage errors.

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/io/labels_io.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/segmentation_io.h>
#include <cosk/mesh/measures.h>
#include <cosk/segment/benchmark_metrics.h>
#include <cosk/segment/evaluate_segmentation.h>

#include <nlohmann/json.hpp>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace cosk::cli {
namespace {

namespace fs = std::filesystem;

/// Everything known about one predicted shape.
struct EvalShape {
  std::string name{};
  fs::path pred_file{};
  Eigen::VectorXi predicted{};
  std::optional<fs::path> mesh_file{};
  Eigen::VectorXd face_area{};  // empty: no mesh found
  std::optional<Mesh> mesh{};
  std::optional<fs::path> truth_file{};       // consistent truth (.seg or _labels.txt)
  Eigen::VectorXi truth{};                    // family ids (labels.txt names mapped later)
  std::vector<std::string> truth_names{};     // from _labels.txt, file order
  std::vector<fs::path> human_files{};        // Princeton human segmentations
  std::vector<Eigen::VectorXi> humans{};
  std::optional<BenchmarkScores> benchmark{};
  std::string error{};  // non-empty: the shape could not be scored
};

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

/// Predicted shapes: DIR/<name>/labels.seg (cosk run layout) or DIR/<name>.seg, by name.
std::vector<EvalShape> find_predictions(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InvalidInput(with_context(dir.string(), "prediction folder not found"));
  std::map<std::string, fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path p = entry.path();
    if (entry.is_directory(ec) && is_file(p / "labels.seg"))
      found.emplace(p.filename().string(), p / "labels.seg");
    else if (entry.is_regular_file(ec) && p.extension() == ".seg")
      found.emplace(p.stem().string(), p);
  }
  if (found.empty())
    throw InvalidInput(with_context(dir.string(),
                                    "no predictions (<name>/labels.seg or <name>.seg) found"));
  std::vector<EvalShape> shapes;
  for (const auto& [name, file] : found) shapes.push_back({.name = name, .pred_file = file});
  return shapes;
}

/// Princeton human segmentations <name>_<k>.seg in `dir`, ordered by k.
std::vector<fs::path> human_segmentations(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  std::map<int, fs::path> by_k;
  const std::regex pattern(std::regex_replace(name, std::regex(R"([.^$|()\[\]{}*+?\\])"),
                                              R"(\$&)") +
                           R"(_(\d+)\.seg)");
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (entry.is_regular_file(ec) && std::regex_match(file, m, pattern))
      by_k.emplace(std::stoi(m[1].str()), entry.path());
  }
  std::vector<fs::path> out;
  for (const auto& [k, p] : by_k) out.push_back(p);
  return out;
}

void locate(EvalShape& s, const std::vector<fs::path>& truth_dirs,
            const std::vector<fs::path>& mesh_dirs) {
  for (const fs::path& d : truth_dirs) {
    if (!s.truth_file) {
      if (is_file(d / (s.name + "_labels.txt")))
        s.truth_file = d / (s.name + "_labels.txt");
      else if (is_file(d / (s.name + ".seg")))
        s.truth_file = d / (s.name + ".seg");
    }
    if (s.human_files.empty()) s.human_files = human_segmentations(d / "seg" / s.name, s.name);
    if (s.human_files.empty()) s.human_files = human_segmentations(d / s.name, s.name);
  }
  for (const fs::path& d : mesh_dirs)
    for (const fs::path& candidate : {d / (s.name + ".off"), d / "off" / (s.name + ".off")})
      if (!s.mesh_file && is_file(candidate)) s.mesh_file = candidate;
}

/// Reads everything of one shape; records the first problem in `s.error`.
void load(EvalShape& s) {
  try {
    if (s.mesh_file) {
      s.mesh = read_mesh(*s.mesh_file);
      s.face_area = face_areas(*s.mesh);
    }
    const long long faces = s.mesh ? static_cast<long long>(s.mesh->F.rows()) : -1;
    s.predicted = read_segmentation(s.pred_file, {.expected_faces = faces});
    const long long n = s.predicted.size();
    if (s.truth_file) {
      if (s.truth_file->extension() == ".txt") {
        FaceLabels labels = read_face_labels(*s.truth_file, {.face_count = static_cast<int>(n)});
        s.truth = labels.face_label;
        s.truth_names = labels.names;
      } else {
        s.truth = read_segmentation(*s.truth_file, {.expected_faces = n});
      }
    }
    for (const fs::path& h : s.human_files)
      s.humans.push_back(read_segmentation(h, {.expected_faces = n}));
    if (!s.truth_file && s.humans.empty())
      throw InvalidInput(with_context(s.name, "no ground truth found"));
    if (s.mesh && !s.humans.empty()) s.benchmark = benchmark_metrics(*s.mesh, s.predicted, s.humans);
  } catch (const std::exception& e) {
    s.error = e.what();
  }
}

std::string fixed(double x, int digits = 3) {
  if (!std::isfinite(x)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

nlohmann::json benchmark_json(const BenchmarkScores& b) {
  return {{"cut_discrepancy", number_or_null(b.cut_discrepancy)},
          {"hamming", b.hamming},
          {"hamming_rm", b.hamming_rm},
          {"hamming_rf", b.hamming_rf},
          {"rand_index", b.rand_index},
          {"gce", b.gce},
          {"lce", b.lce},
          {"references", b.references}};
}

int evaluate(const std::string& pred_dir, const std::vector<std::string>& truth_dirs,
             const std::vector<std::string>& mesh_dirs_arg, const std::string& json_file) {
  std::vector<EvalShape> shapes = find_predictions(pred_dir);
  std::vector<fs::path> truth(truth_dirs.begin(), truth_dirs.end());
  std::vector<fs::path> meshes(mesh_dirs_arg.begin(), mesh_dirs_arg.end());
  for (const fs::path& t : truth) {
    std::error_code ec;
    if (!fs::is_directory(t, ec)) throw InvalidInput(with_context(t.string(), "truth folder not found"));
    meshes.push_back(t);
  }
  for (EvalShape& s : shapes) locate(s, truth, meshes);
  oneapi::tbb::parallel_for(size_t{0}, shapes.size(), [&](size_t i) { load(shapes[i]); });

  // Family-wide ids for named labels: names sorted, shared by every _labels.txt file.
  std::vector<std::string> names;
  for (const EvalShape& s : shapes)
    if (s.error.empty()) names.insert(names.end(), s.truth_names.begin(), s.truth_names.end());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  for (EvalShape& s : shapes) {
    if (!s.error.empty() || s.truth_names.empty()) continue;
    for (Eigen::Index f = 0; f < s.truth.size(); ++f)
      if (s.truth(f) >= 0) {
        const std::string& n = s.truth_names[static_cast<size_t>(s.truth(f))];
        s.truth(f) = static_cast<int>(std::lower_bound(names.begin(), names.end(), n) - names.begin());
      }
  }

  int failures = 0;
  for (const EvalShape& s : shapes)
    if (!s.error.empty()) {
      std::cerr << "cosk eval: " << s.error << '\n';
      ++failures;
    }

  // Eq. 8 over the shapes with a consistent truth.
  std::vector<LabelledShape> labelled, baseline;
  std::vector<size_t> labelled_index;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const EvalShape& s = shapes[i];
    if (!s.error.empty() || !s.truth_file) continue;
    labelled.push_back({.name = s.name, .predicted = s.predicted, .truth = s.truth,
                        .face_area = s.face_area});
    baseline.push_back({.name = s.name,
                        .predicted = Eigen::VectorXi::Zero(s.predicted.size()),
                        .truth = s.truth,
                        .face_area = s.face_area});
    labelled_index.push_back(i);
  }
  std::optional<FamilyAccuracy> family, trivial;
  if (!labelled.empty()) {
    try {
      family = family_accuracy(labelled);
      trivial = family_accuracy(baseline);
    } catch (const InvalidInput& e) {
      std::cerr << "cosk eval: " << e.what() << '\n';
      return ExitCode::invalid_input;
    }
  }
  std::map<size_t, size_t> row_of;
  for (size_t k = 0; k < labelled_index.size(); ++k) row_of[labelled_index[k]] = k;

  // Table.
  std::printf("%-16s %7s %8s %8s %7s %7s %7s %7s %7s %7s %7s %4s\n", "shape", "faces", "acc_fam",
              "acc_own", "CD", "HD", "Rm", "Rf", "1-RI", "GCE", "LCE", "refs");
  BenchmarkScores mean{};
  int bench_count = 0, cd_count = 0;
  nlohmann::json json_shapes = nlohmann::json::array();
  for (size_t i = 0; i < shapes.size(); ++i) {
    const EvalShape& s = shapes[i];
    nlohmann::json js = {{"name", s.name}, {"prediction", s.pred_file.string()}};
    if (!s.error.empty()) {
      js["error"] = s.error;
      json_shapes.push_back(js);
      continue;
    }
    js["faces"] = s.predicted.size();
    js["area_weighted"] = s.face_area.size() > 0;
    const auto row = row_of.find(i);
    double acc_fam = NAN, acc_own = NAN;
    if (row != row_of.end()) {
      acc_fam = family->shape_accuracy[row->second];
      acc_own = family->best_shape_accuracy[row->second];
      js["truth"] = s.truth_file->string();
      js["family_accuracy"] = acc_fam;
      js["shape_accuracy"] = acc_own;
    }
    BenchmarkScores b{};
    b.cut_discrepancy = b.hamming = b.hamming_rm = b.hamming_rf = b.rand_index = b.gce = b.lce =
        NAN;
    if (s.benchmark) {
      b = *s.benchmark;
      js["benchmark"] = benchmark_json(b);
      ++bench_count;
      mean.hamming += b.hamming;
      mean.hamming_rm += b.hamming_rm;
      mean.hamming_rf += b.hamming_rf;
      mean.rand_index += b.rand_index;
      mean.gce += b.gce;
      mean.lce += b.lce;
      if (std::isfinite(b.cut_discrepancy)) {
        mean.cut_discrepancy += b.cut_discrepancy;
        ++cd_count;
      }
    }
    std::printf("%-16s %7lld %8s %8s %7s %7s %7s %7s %7s %7s %7s %4d\n", s.name.c_str(),
                static_cast<long long>(s.predicted.size()), fixed(acc_fam).c_str(),
                fixed(acc_own).c_str(), fixed(b.cut_discrepancy).c_str(), fixed(b.hamming).c_str(),
                fixed(b.hamming_rm).c_str(), fixed(b.hamming_rf).c_str(),
                fixed(b.rand_index).c_str(), fixed(b.gce).c_str(), fixed(b.lce).c_str(),
                s.benchmark ? s.benchmark->references : 0);
    json_shapes.push_back(js);
  }
  if (bench_count > 0) {
    const double n = bench_count;
    mean.hamming /= n;
    mean.hamming_rm /= n;
    mean.hamming_rf /= n;
    mean.rand_index /= n;
    mean.gce /= n;
    mean.lce /= n;
    mean.cut_discrepancy = cd_count > 0 ? mean.cut_discrepancy / cd_count : NAN;
  } else {
    mean.cut_discrepancy = mean.hamming = mean.hamming_rm = mean.hamming_rf = mean.rand_index =
        mean.gce = mean.lce = NAN;
  }
  std::printf("%-16s %7s %8s %8s %7s %7s %7s %7s %7s %7s %7s %4d\n", "family (mean)", "",
              family ? fixed(family->accuracy).c_str() : "-",
              family ? fixed(family->mean_best_shape_accuracy).c_str() : "-",
              fixed(mean.cut_discrepancy).c_str(), fixed(mean.hamming).c_str(),
              fixed(mean.hamming_rm).c_str(), fixed(mean.hamming_rf).c_str(),
              fixed(mean.rand_index).c_str(), fixed(mean.gce).c_str(), fixed(mean.lce).c_str(),
              bench_count);
  if (trivial)
    std::printf("%-16s %7s %8s %8s\n", "baseline (1 lab)", "", fixed(trivial->accuracy).c_str(),
                fixed(trivial->mean_best_shape_accuracy).c_str());
  if (family) {
    std::printf("family matching (predicted -> truth):");
    for (size_t k = 0; k < family->predicted_labels.size(); ++k) {
      const int t = family->matched_truth[k];
      std::printf(" %d->%s", family->predicted_labels[k],
                  t < 0 ? "none"
                        : (names.empty() ? std::to_string(t) : names[static_cast<size_t>(t)]).c_str());
    }
    std::printf("\n");
  }
  std::printf("%zu shapes, %zu with consistent truth, %d with human segmentations, %d failed\n",
              shapes.size(), labelled.size(), bench_count, failures);

  if (!json_file.empty()) {
    nlohmann::json out = {{"prediction_dir", pred_dir}, {"shapes", json_shapes}};
    if (family) {
      nlohmann::json matching = nlohmann::json::object();
      for (size_t k = 0; k < family->predicted_labels.size(); ++k) {
        const int t = family->matched_truth[k];
        matching[std::to_string(family->predicted_labels[k])] =
            t < 0 ? nlohmann::json(nullptr)
                  : (names.empty() ? nlohmann::json(t) : nlohmann::json(names[static_cast<size_t>(t)]));
      }
      out["family"] = {{"accuracy", family->accuracy},
                       {"mean_shape_accuracy", family->mean_best_shape_accuracy},
                       {"baseline_accuracy", trivial->accuracy},
                       {"shapes", labelled.size()},
                       {"matching", matching}};
      if (!names.empty()) out["family"]["truth_label_names"] = names;
    }
    if (bench_count > 0) {
      out["benchmark_mean"] = benchmark_json(mean);
      out["benchmark_mean"]["references"] = nullptr;
      out["benchmark_mean"]["shapes"] = bench_count;
    }
    std::ofstream file(json_file);
    file << out.dump(2) << '\n';
    if (!file) throw IoError(with_context(json_file, "cannot write JSON"));
  }
  return failures > 0 ? ExitCode::invalid_input : ExitCode::ok;
}

}  // namespace

void register_eval(CLI::App& app, Action& selected) {
  struct Options {
    std::string pred;
    std::vector<std::string> truth;
    std::vector<std::string> meshes;
    std::string json;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "eval", "score segmentations: Eq. 8 accuracy per shape and per family, PSB metrics");
  sub->add_option("--pred", opt->pred, "predictions: DIR/<name>/labels.seg or DIR/<name>.seg")
      ->required();
  sub->add_option("--truth", opt->truth,
                  "truth folder(s): <name>_labels.txt, <name>.seg, or [seg/]<name>/<name>_<k>.seg")
      ->required();
  sub->add_option("--meshes", opt->meshes,
                  "mesh folder(s) with <name>.off or off/<name>.off (face areas, cut discrepancy)");
  sub->add_option("--json", opt->json, "also write the scores as JSON to FILE");
  add_threads_option(*sub, opt->threads);
  sub->callback([opt, &selected] {
    selected = [opt] {
      return with_threads(opt->threads,
                          [&] { return evaluate(opt->pred, opt->truth, opt->meshes, opt->json); });
    };
  });
}

}  // namespace cosk::cli
