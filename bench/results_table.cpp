// cosk_results: co-segmentation accuracy per category beside the paper's Table 1, and ablations.
//
//   cosk_results [--data DIR] [--work DIR] [--families a,b,...] [--max-shapes N]
//                [--method mcf|contraction] [--kernel squared|paper_linear|local_scaling]
//                [--ablation [--only PREFIX]] [--diagnose | --diagnose-variant NAME]
//                [--synth-count N] [--synth-seed S] [--synth-variation V]
//
// Families: plier (PSB Plier + labelled-PSB labels, C = 3), quadruped (synthetic, C = 5),
// humanoid (synthetic, C = 4), chairs and tele-aliens (COSEG partial set, consistent gt,
// C = #gt labels),
// and PSB proxies FourLeg Human Ant Octopus Teddy Glasses Airplane Chair Table Hand Fish Bird
// Armadillo (per-shape best-matching accuracy against the first human segmentation and Rand
// index against all of them, C = the median segment count of the first human segmentations).
// Per-shape stages (skeleton, descriptors) run once per family; clustering, pruning and the
// graph cut run once per variant, so an ablation costs little more than one run.
// A measurement tool, not a timing benchmark: it prints tables on stdout.

#include <cosk/cosk.h>

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace cosk;

struct Shape {
  std::string name;
  Mesh mesh;
  Eigen::VectorXd area;
  Skeleton skeleton;
  FaceDescriptors descriptors;
  Eigen::VectorXi truth;                // consistent truth on validated faces (-1 unlabelled)
  std::vector<Eigen::VectorXi> humans;  // PSB human segmentations on validated faces
};

struct Family {
  std::string name;
  double paper = -1.0;  // Table 1 accuracy (percent), -1 unknown
  int parts = 0;
  bool consistent = true;  // truth labels are consistent across the family
  std::vector<Shape> shapes;
  std::vector<std::string> failures;
};

struct Scores {
  double family = 0.0;        // Eq. 8, one matching (consistent truth) or mean per-shape best
  double before_cut = 0.0;    // same, with faces labelled by their skeleton edge's label
  double baseline = 0.0;      // all faces one label
  double rand_index = -1.0;   // 1 - RI against the human segmentations (proxy), -1 n/a
  std::array<double, descriptor_count> alpha{};
};

const std::map<std::string, double> paper_table = {
    {"Plier", 80.9},   {"FourLeg", 92.1}, {"Human", 83.2},  {"Glasses", 95.8},
    {"Airplane", 80.2}, {"Ant", 88.1},    {"Chair", 93.8},  {"Octopus", 92.4},
    {"Table", 98.6},   {"Teddy", 89.8},   {"Hand", 83.4},   {"Fish", 80.3},
    {"Bird", 76.9},    {"Armadillo", 67.6}};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

Eigen::VectorXi to_validated(const Eigen::VectorXi& input_labels, const Eigen::VectorXi& map,
                             int faces) {
  Eigen::VectorXi out = Eigen::VectorXi::Constant(faces, -1);
  for (Eigen::Index f = 0; f < map.size() && f < input_labels.size(); ++f)
    if (map(f) >= 0) out(map(f)) = input_labels(f);
  return out;
}

// Per-shape stages: validation, skeleton, feature transform, descriptors.
bool prepare(Shape& shape, const Mesh& input, const PipelineParams& params, const PipelineSteps& steps,
             Eigen::VectorXi& face_map, std::vector<std::string>& failures) {
  try {
    shape.mesh = steps.validate(input, shape.name);
    face_map = input_face_map(input, shape.mesh);
    shape.area = face_areas(shape.mesh);
    shape.skeleton = steps.refine_skeleton(shape.mesh, steps.skeletonize(shape.mesh));
    shape.descriptors.values.resize(shape.mesh.F.rows(), descriptor_count);
    for (int k = 0; k < descriptor_count; ++k)
      shape.descriptors.values.col(k) = steps.descriptors[static_cast<size_t>(k)](shape.mesh);
    (void)params;
    return true;
  } catch (const std::exception& e) {
    failures.push_back(shape.name + ": " + e.what());
    return false;
  }
}

Family load_synth(SynthFamily which, int count, std::uint64_t seed, double variation,
                  const PipelineParams& params) {
  const PipelineSteps steps = default_pipeline_steps(params);
  Family fam;
  fam.name = std::string(to_string(which));
  const std::vector<SynthShape> members = synth_family({.family = which, .count = count, .seed = seed, .variation = variation});
  fam.parts = static_cast<int>(members.front().part_names.size());
  for (const SynthShape& m : members) {
    Shape s;
    s.name = m.name;
    Eigen::VectorXi map;
    if (!prepare(s, m.mesh, params, steps, map, fam.failures)) continue;
    s.truth = to_validated(m.face_label, map, static_cast<int>(s.mesh.F.rows()));
    fam.shapes.push_back(std::move(s));
  }
  return fam;
}

void unpack(const fs::path& tarball, const fs::path& work) {
  fs::create_directories(work);
  const std::string cmd = "tar xzf '" + tarball.string() + "' -C '" + work.string() + "'";
  if (std::system(cmd.c_str()) != 0) throw IoError(tarball.string() + ": could not unpack");
}

std::vector<fs::path> sorted_meshes(const fs::path& dir, int max_shapes) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    const std::string sa = a.stem().string(), sb = b.stem().string();
    return sa.size() != sb.size() ? sa.size() < sb.size() : sa < sb;
  });
  if (max_shapes > 0 && static_cast<int>(files.size()) > max_shapes) files.resize(max_shapes);
  return files;
}

// PSB category: Plier with labelled-PSB labels (consistent), others with human segmentations.
Family load_psb(const std::string& category, const fs::path& data, const fs::path& work,
                int max_shapes, const PipelineParams& params) {
  const PipelineSteps steps = default_pipeline_steps(params);
  Family fam;
  fam.name = category;
  fam.paper = paper_table.count(category) ? paper_table.at(category) : -1.0;
  const fs::path root = work / category;
  if (!fs::exists(root / "off")) unpack(data / "psb" / (category + ".tar.gz"), work);
  const fs::path labels_dir = data / "labels" / category;
  fam.consistent = fs::exists(labels_dir);
  std::vector<int> segment_counts;
  std::map<std::string, int> label_ids;  // label name -> family id (files list names in any order)
  for (const fs::path& file : sorted_meshes(root / "off", max_shapes)) {
    Shape s;
    s.name = file.stem().string();
    try {
      const Mesh input = read_mesh(file);
      Eigen::VectorXi map;
      if (!prepare(s, input, params, steps, map, fam.failures)) continue;
      const int faces = static_cast<int>(s.mesh.F.rows());
      const int input_faces = static_cast<int>(input.F.rows());
      if (fam.consistent) {
        const FaceLabels fl = read_face_labels(labels_dir / (s.name + "_labels.txt"),
                                               {.face_count = input_faces});
        Eigen::VectorXi ids = fl.face_label;
        for (Eigen::Index f = 0; f < ids.size(); ++f) {
          if (ids(f) < 0) continue;
          const std::string& label = fl.names[static_cast<size_t>(ids(f))];
          ids(f) = label_ids.emplace(label, static_cast<int>(label_ids.size())).first->second;
        }
        s.truth = to_validated(ids, map, faces);
      }
      for (int k = 0;; ++k) {
        const fs::path seg = root / "seg" / s.name / (s.name + "_" + std::to_string(k) + ".seg");
        if (!fs::exists(seg)) break;
        s.humans.push_back(
            to_validated(read_segmentation(seg, {.expected_faces = input_faces}), map, faces));
      }
      if (!s.humans.empty()) {
        std::vector<int> ids(s.humans[0].data(), s.humans[0].data() + s.humans[0].size());
        std::sort(ids.begin(), ids.end());
        segment_counts.push_back(
            static_cast<int>(std::unique(ids.begin(), ids.end()) - ids.begin()));
        if (!fam.consistent) s.truth = s.humans[0];
      }
      fam.shapes.push_back(std::move(s));
    } catch (const std::exception& e) {
      fam.failures.push_back(s.name + ": " + e.what());
    }
  }
  if (category == "Plier") {
    fam.parts = 3;
  } else if (!segment_counts.empty()) {
    std::sort(segment_counts.begin(), segment_counts.end());
    fam.parts = std::clamp(segment_counts[segment_counts.size() / 2], 2, 8);
  }
  return fam;
}

Family load_coseg(const std::string& set, const fs::path& data, const fs::path& work,
                  int max_shapes, const PipelineParams& params) {
  const PipelineSteps steps = default_pipeline_steps(params);
  Family fam;
  fam.name = "coseg-" + set;
  const fs::path root = work / set;
  if (!fs::exists(root / "shapes")) unpack(data / "coseg" / "coseg-partial.tar.gz", work);
  std::vector<int> all_labels;
  for (const fs::path& file : sorted_meshes(root / "shapes", max_shapes)) {
    Shape s;
    s.name = file.stem().string();
    const fs::path gt = root / "gt" / (s.name + ".seg");
    if (!fs::exists(gt)) continue;
    try {
      const Mesh input = read_mesh(file);
      Eigen::VectorXi map;
      if (!prepare(s, input, params, steps, map, fam.failures)) continue;
      const Eigen::VectorXi truth =
          read_segmentation(gt, {.expected_faces = static_cast<long long>(input.F.rows())});
      s.truth = to_validated(truth, map, static_cast<int>(s.mesh.F.rows()));
      for (Eigen::Index f = 0; f < truth.size(); ++f) all_labels.push_back(truth(f));
      fam.shapes.push_back(std::move(s));
    } catch (const std::exception& e) {
      fam.failures.push_back(s.name + ": " + e.what());
    }
  }
  std::sort(all_labels.begin(), all_labels.end());
  fam.parts = static_cast<int>(std::unique(all_labels.begin(), all_labels.end()) -
                               all_labels.begin());
  return fam;
}

// Clustering, pruning and graph cut of a prepared family under `params`; scores.
Scores evaluate(const Family& fam, const PipelineParams& params) {
  const PipelineSteps steps = default_pipeline_steps(params);
  const size_t n = fam.shapes.size();
  std::vector<EdgeHistograms> hist(n);
  for (size_t i = 0; i < n; ++i)
    hist[i] = steps.histograms(fam.shapes[i].mesh, fam.shapes[i].skeleton,
                               fam.shapes[i].descriptors);
  std::vector<std::string> names(n);
  for (size_t i = 0; i < n; ++i) names[i] = fam.shapes[i].name;
  const FamilyClustering clustering = steps.cluster(names, hist);
  std::vector<Eigen::VectorXi> cut(n), raw(n);
  tbb::parallel_for(size_t{0}, n, [&](size_t i) {
    const Shape& s = fam.shapes[i];
    const Eigen::VectorXi semantic = steps.prune_semantic(s.skeleton, clustering.edge_labels[i]);
    raw[i].resize(s.mesh.F.rows());
    for (Eigen::Index f = 0; f < raw[i].size(); ++f)
      raw[i](f) = std::max(0, semantic(s.skeleton.face_to_edge(f)));
    const CoSkeleton co = steps.prune_skeleton(s.skeleton, semantic);
    cut[i] = steps.cosegment(s.mesh, co, clustering.parts).face_label;
  });
  const auto score = [&](const std::vector<Eigen::VectorXi>& pred) {
    std::vector<LabelledShape> ls(n);
    for (size_t i = 0; i < n; ++i)
      ls[i] = {.name = fam.shapes[i].name, .predicted = pred[i], .truth = fam.shapes[i].truth,
               .face_area = fam.shapes[i].area};
    const FamilyAccuracy acc = family_accuracy(ls);
    return fam.consistent ? acc.accuracy : acc.mean_best_shape_accuracy;
  };
  Scores out;
  out.family = score(cut);
  out.before_cut = score(raw);
  std::vector<Eigen::VectorXi> one(n);
  for (size_t i = 0; i < n; ++i) one[i] = Eigen::VectorXi::Zero(fam.shapes[i].mesh.F.rows());
  out.baseline = score(one);
  out.alpha = clustering.alpha;
  if (!fam.consistent) {
    double ri = 0.0;
    int counted = 0;
    for (size_t i = 0; i < n; ++i) {
      if (fam.shapes[i].humans.empty()) continue;
      ri += benchmark_metrics(fam.shapes[i].mesh, cut[i], fam.shapes[i].humans).rand_index;
      ++counted;
    }
    out.rand_index = counted > 0 ? ri / counted : -1.0;
  }
  return out;
}

// Search or model? The refinement's objective (mixture log-likelihood per edge) of the true
// partition, of the chosen one and of the refinement run from the truth; then, per chosen and
// per true cluster, its edges, mean tip distance and descriptor medians. On the features of all
// five descriptors (cluster_family uses those of `use_descriptor` and `refine_descriptor`).
// `edge_truth` / `edge_area`: per shape and edge, its majority truth label and its share of the
// shape's area (as `diagnose` computes them).
void explain_refinement(const Family& fam, const std::vector<EdgeHistograms>& hist,
                        const std::vector<Eigen::VectorXi>& edge_truth,
                        const std::vector<Eigen::VectorXd>& edge_share, const FamilyClustering& cl,
                        const PipelineParams& params, int truth_labels) {
  const size_t n = fam.shapes.size();
  Eigen::Index used = 0;
  for (size_t i = 0; i < n; ++i) used += static_cast<Eigen::Index>(
      std::count(hist[i].empty.begin(), hist[i].empty.end(), false));
  Eigen::MatrixXd H(used, hist.front().H.cols());
  Eigen::MatrixXd tip(cl.tip_covariate ? used : 0, cl.tip_covariate ? 1 : 0);
  Eigen::VectorXi truth(used), chosen(used);
  Eigen::VectorXd edge_area(used);
  Eigen::Index r = 0;
  for (size_t i = 0; i < n; ++i)
    for (Eigen::Index e = 0; e < hist[i].H.rows(); ++e) {
      if (hist[i].empty[static_cast<size_t>(e)]) continue;
      H.row(r) = hist[i].H.row(e);
      if (cl.tip_covariate) tip(r, 0) = hist[i].tip_distance(e);
      truth(r) = edge_truth[i](e);
      edge_area(r) = edge_share[i](e);
      chosen(r) = cl.edge_labels[i](e);
      ++r;
    }
  const int bins = hist.front().bins;
  const Eigen::MatrixXd features = params.cluster.refine_features == RefineFeatures::quartiles
      ? histogram_quantiles(H, descriptor_count, bins, {0.25, 0.5, 0.75})
      : histogram_means(H, descriptor_count, bins);
  const Eigen::Index per = features.cols() / descriptor_count;  // quartiles or the mean
  RefineClustersParams score = params.cluster.refinement;
  score.mixture_iterations = 0;
  const auto purity = [&](const Eigen::VectorXi& labels) {
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(truth_labels, truth_labels);
    for (Eigen::Index i = 0; i < used; ++i) t(labels(i), truth(i)) += edge_area(i);
    return t.rowwise().maxCoeff().sum() / t.sum();
  };
  const double ll_truth = mixture_em(features, truth, truth_labels, score, tip).log_likelihood;
  const double ll_chosen = mixture_em(features, chosen, truth_labels, score, tip).log_likelihood;
  const Eigen::VectorXi from_truth =
      refine_clusters(features, truth, truth_labels, params.cluster.refinement, tip);
  const MixtureFit mix = mixture_em(features, from_truth, truth_labels, params.cluster.refinement, tip);
  const double ll_from = mixture_em(features, mix.labels, truth_labels, score, tip).log_likelihood;
  for (int c = 0; c < 2 * truth_labels; ++c) {  // each chosen, then true cluster: edges, mean tip distance, medians
    double count = 0, t = 0;
    Eigen::RowVectorXd med = Eigen::RowVectorXd::Zero(descriptor_count);
    for (Eigen::Index i = 0; i < used; ++i) {
      if ((c < truth_labels ? chosen(i) : truth(i) + truth_labels) != c) continue;
      count += 1;
      if (cl.tip_covariate) t += tip(i, 0);
      for (int k = 0; k < descriptor_count; ++k) med(k) += features(i, k * per + per / 2);
    }
    if (count == 0) continue;
    std::printf("%-12s   cluster %d: %4.0f edges, tip %.3f, medians", fam.name.c_str(), c, count, t / count);
    for (int k = 0; k < descriptor_count; ++k) std::printf(" %.3f", med(k) / count);
    std::printf("\n");
  }
  std::printf("%-12s objective per edge: truth %.3f, chosen %.3f; refined from truth %.3f "
              "(purity %.3f, chosen %.3f, truth edges %.3f)\n",
              fam.name.c_str(), ll_truth / used, ll_chosen / used, ll_from / used,
              purity(mix.labels), purity(chosen), purity(truth));
}

// What limits the family: the oracle (every edge labelled with the majority truth label of its
// faces, then no clustering error) bounds skeleton + feature-transform quality; the per-
// descriptor 1-NN accuracy (nearest edge of ANOTHER shape under that descriptor's EMD has the
// same majority truth label, area-weighted by the edge's faces) says how much each descriptor
// separates the parts across shapes.
void diagnose(const Family& fam, const PipelineParams& params) {
  const PipelineSteps steps = default_pipeline_steps(params);
  const size_t n = fam.shapes.size();
  std::vector<Eigen::VectorXi> oracle(n), edge_truths(n);
  std::vector<Eigen::VectorXd> edge_shares(n);
  struct EdgeRow { int shape; int truth; double area; Eigen::RowVectorXd cdf; };
  std::vector<EdgeRow> rows;
  int truth_labels = 0;
  for (size_t i = 0; i < n; ++i)
    truth_labels = std::max(truth_labels, fam.shapes[i].truth.maxCoeff() + 1);
  for (size_t i = 0; i < n; ++i) {
    const Shape& s = fam.shapes[i];
    const EdgeHistograms h = steps.histograms(s.mesh, s.skeleton, s.descriptors);
    const Eigen::Index E = s.skeleton.edges.rows();
    Eigen::MatrixXd votes = Eigen::MatrixXd::Zero(E, truth_labels);
    Eigen::VectorXd area = Eigen::VectorXd::Zero(E);
    for (Eigen::Index f = 0; f < s.mesh.F.rows(); ++f) {
      const int e = s.skeleton.face_to_edge(f);
      area(e) += s.area(f);
      if (s.truth(f) >= 0) votes(e, s.truth(f)) += s.area(f);
    }
    Eigen::VectorXi& edge_truth = edge_truths[i];
    edge_truth.resize(E);
    for (Eigen::Index e = 0; e < E; ++e) votes.row(e).maxCoeff(&edge_truth(e));
    edge_shares[i] = area / s.area.sum();
    oracle[i].resize(s.mesh.F.rows());
    for (Eigen::Index f = 0; f < s.mesh.F.rows(); ++f)
      oracle[i](f) = edge_truth(s.skeleton.face_to_edge(f));
    for (Eigen::Index e = 0; e < E; ++e) {
      if (h.empty[static_cast<size_t>(e)]) continue;
      Eigen::RowVectorXd cdf(h.H.cols());
      for (int k = 0; k < descriptor_count; ++k) {
        double acc = 0.0;
        for (int b = 0; b < h.bins; ++b) cdf(k * h.bins + b) = (acc += h.H(e, k * h.bins + b)) / h.bins;
      }
      rows.push_back({static_cast<int>(i), edge_truth(e), area(e), cdf});
    }
    if (const char* dump = std::getenv("COSK_DUMP_EDGES"); dump && *dump) {
      // research aid: shape, edge, end nodes, truth, area, then the five 50-bin CDFs
      FILE* out = std::fopen((std::string(dump) + "_" + fam.name + ".csv").c_str(), i == 0 ? "w" : "a");
      for (Eigen::Index e = 0; e < E; ++e) {
        if (h.empty[static_cast<size_t>(e)]) continue;
        std::fprintf(out, "%zu,%ld,%d,%d,%d,%.9g", i, static_cast<long>(e), s.skeleton.edges(e, 0),
                     s.skeleton.edges(e, 1), edge_truth(e), area(e));
        for (Eigen::Index b = 0; b < h.H.cols(); ++b) std::fprintf(out, ",%.6g", h.H(e, b));
        std::fprintf(out, "\n");
      }
      std::fclose(out);
    }
  }
  std::vector<LabelledShape> ls(n);
  for (size_t i = 0; i < n; ++i)
    ls[i] = {.name = fam.shapes[i].name, .predicted = oracle[i], .truth = fam.shapes[i].truth,
             .face_area = fam.shapes[i].area};
  const FamilyAccuracy acc = family_accuracy(ls);
  std::printf("%-12s oracle edge labels (skeleton + feature transform bound): %.1f\n",
              fam.name.c_str(), 100.0 * (fam.consistent ? acc.accuracy : acc.mean_best_shape_accuracy));
  {  // contingency of the default clustering: cluster x truth (area share) and shapes per cluster
    std::vector<EdgeHistograms> hist(n);
    for (size_t i = 0; i < n; ++i)
      hist[i] = steps.histograms(fam.shapes[i].mesh, fam.shapes[i].skeleton, fam.shapes[i].descriptors);
    std::vector<std::string> names(n);
    for (size_t i = 0; i < n; ++i) names[i] = fam.shapes[i].name;
    const FamilyClustering cl = steps.cluster(names, hist);
    Eigen::MatrixXd table = Eigen::MatrixXd::Zero(cl.parts, truth_labels);
    Eigen::MatrixXi shapes_in = Eigen::MatrixXi::Zero(cl.parts, static_cast<int>(n));
    for (size_t i = 0; i < n; ++i) {
      const Shape& s = fam.shapes[i];
      for (Eigen::Index f = 0; f < s.mesh.F.rows(); ++f) {
        const int c = cl.edge_labels[i](s.skeleton.face_to_edge(f));
        if (c < 0 || s.truth(f) < 0) continue;
        table(c, s.truth(f)) += s.area(f) / s.area.sum() / static_cast<double>(n);
        shapes_in(c, static_cast<int>(i)) = 1;
      }
    }
    for (int c = 0; c < cl.parts; ++c) {
      std::printf("%-12s cluster %d (in %d shapes):", fam.name.c_str(), c, shapes_in.row(c).sum());
      for (int t = 0; t < truth_labels; ++t) std::printf(" %.3f", table(c, t));
      std::printf("\n");
    }
    // purity (issue 5's test measure): area share of each cluster's majority truth label
    std::printf("%-12s cluster purity (area): %.3f\n", fam.name.c_str(),
                table.rowwise().maxCoeff().sum() / std::max(table.sum(), 1e-300));
    if (cl.parts == truth_labels && params.cluster.refine)
      explain_refinement(fam, hist, edge_truths, edge_shares, cl, params, truth_labels);
    int cyclic = 0;
    for (const EdgeHistograms& h : hist) cyclic += h.skeleton_cycles > 0 ? 1 : 0;
    std::printf("%-12s skeletons with a cycle: %d of %zu; tip covariate %s\n", fam.name.c_str(),
                cyclic, n, cl.tip_covariate ? "used" : "not used");
  }
  const int bins = static_cast<int>(rows.front().cdf.size() / descriptor_count);
  for (int k = 0; k <= descriptor_count; ++k) {  // k == 5: sum of the five EMDs
    std::vector<double> hit(rows.size(), 0.0);
    tbb::parallel_for(size_t{0}, rows.size(), [&](size_t a) {
      double best = 1e300;
      int label = -1;
      for (size_t b = 0; b < rows.size(); ++b) {
        if (rows[b].shape == rows[a].shape) continue;
        const double d = k < descriptor_count
            ? (rows[a].cdf.segment(k * bins, bins) - rows[b].cdf.segment(k * bins, bins)).lpNorm<1>()
            : (rows[a].cdf - rows[b].cdf).lpNorm<1>();
        if (d < best) { best = d; label = rows[b].truth; }
      }
      hit[a] = label == rows[a].truth ? rows[a].area : 0.0;
    });
    double h = 0.0, t = 0.0;
    for (size_t a = 0; a < rows.size(); ++a) { h += hit[a]; t += rows[a].area; }
    std::printf("%-12s 1-NN across shapes, %-4s: %.1f\n", fam.name.c_str(),
                k < descriptor_count ? descriptor_names[k] : "all", 100.0 * h / t);
  }
  std::fflush(stdout);
}

void print_row(const std::string& family, const std::string& variant, const Family& fam,
               const Scores& s) {
  std::printf("%-12s %-26s %4zu %2d  %6.1f  %6.1f  %6.1f  ", family.c_str(), variant.c_str(),
              fam.shapes.size(), fam.parts, 100.0 * s.family, 100.0 * s.before_cut,
              100.0 * s.baseline);
  if (fam.paper > 0) std::printf("%6.1f  ", fam.paper);
  else std::printf("%6s  ", "-");
  if (s.rand_index >= 0) std::printf("%6.3f  ", s.rand_index);
  else std::printf("%6s  ", "-");
  for (double a : s.alpha) std::printf(" %.3f", a);
  std::printf("\n");
  std::fflush(stdout);
}

// The variants of the ablation: name -> change of the default params.
std::vector<std::pair<std::string, std::function<void(PipelineParams&)>>> ablation_variants() {
  using P = PipelineParams;
  std::vector<std::pair<std::string, std::function<void(P&)>>> v;
  v.emplace_back("kernel=paper_linear",
                 [](P& p) { p.cluster.kernel = AffinityKernel::paper_linear; });
  v.emplace_back("kernel=squared", [](P& p) { p.cluster.kernel = AffinityKernel::squared; });
  for (int k : {7, 15, 30})
    v.emplace_back("kernel=local_scaling k=" + std::to_string(k), [k](P& p) {
      p.cluster.kernel = AffinityKernel::local_scaling;
      p.cluster.local_neighbour = k;
    });
  for (double f : {1.5, 2.0, 3.0})
    for (auto [name, l] : {std::pair{"average", MergeLinkage::average},
                           std::pair{"normalised", MergeLinkage::normalised},
                           std::pair{"single", MergeLinkage::single}})
      v.emplace_back("over=" + std::to_string(f).substr(0, 3) + " " + name, [f, l](P& p) {
        p.cluster.overcluster = f;
        p.cluster.linkage = l;
      });
  for (double f : {0.25, 0.5, 0.75})
    v.emplace_back("sigma=" + std::to_string(f).substr(0, 4), [f](P& p) { p.cluster.sigma_scale = f; });
  for (double b : {0.25, 0.5, 0.75, 1.0})
    v.emplace_back("branch=" + std::to_string(b).substr(0, 4), [b](P& p) { p.histograms.branch_context = b; });
  for (int k : {10, 20})
    v.emplace_back("knn=" + std::to_string(k), [k](P& p) {
      p.cluster.dense_max_rows = 0;
      p.cluster.neighbours = k;
    });
  for (int k : {5, 10, 20}) {
    v.emplace_back("knn=" + std::to_string(k) + " refine=off", [k](P& p) {
      p.cluster.dense_max_rows = 0;
      p.cluster.neighbours = k;
      p.cluster.refine = false;
    });
    v.emplace_back("knn=" + std::to_string(k) + " starts=0", [k](P& p) {
      p.cluster.dense_max_rows = 0;
      p.cluster.neighbours = k;
      p.cluster.refine_starts = 0;
    });
  }
  v.emplace_back("refine=off", [](P& p) { p.cluster.refine = false; });
  v.emplace_back("mixture=off", [](P& p) { p.cluster.refinement.mixture_iterations = 0; });
  for (double r : {1e-4, 3e-4, 3e-3, 1e-2})
    v.emplace_back("refine reg=" + std::to_string(r).substr(0, 6),
                   [r](P& p) { p.cluster.refinement.regularisation = r; });
  v.emplace_back("features=means", [](P& p) { p.cluster.refine_features = RefineFeatures::means; });
  for (int k : {0, 8})
    v.emplace_back("refine starts=" + std::to_string(k), [k](P& p) { p.cluster.refine_starts = k; });
  v.emplace_back("alpha=uniform", [](P& p) { p.cluster.max_iterations = 1; });
  for (int k = 0; k < descriptor_count; ++k)
    v.emplace_back(std::string("without ") + descriptor_names[k],
                   [k](P& p) { p.cluster.use_descriptor[static_cast<size_t>(k)] = false; });
  for (int k = 0; k < descriptor_count; ++k)
    v.emplace_back(std::string("refine without ") + descriptor_names[k],
                   [k](P& p) { p.cluster.refine_descriptor[static_cast<size_t>(k)] = false; });
  v.emplace_back("refine without agd+gb", [](P& p) {
    p.cluster.refine_descriptor[static_cast<size_t>(Descriptor::agd)] = false;
    p.cluster.refine_descriptor[static_cast<size_t>(Descriptor::gb)] = false;
  });
  v.emplace_back("without agd+gb", [](P& p) {
    p.cluster.use_descriptor[static_cast<size_t>(Descriptor::agd)] = false;
    p.cluster.use_descriptor[static_cast<size_t>(Descriptor::gb)] = false;
  });
  v.emplace_back("gb=lowest_along_axis",
                 [](P& p) { p.descriptors.gb.mode = BaseMode::lowest_along_axis; });
  for (double f : {0.05, 0.1, 0.2})
    v.emplace_back("gb=fraction " + std::to_string(f).substr(0, 4),
                   [f](P& p) { p.descriptors.gb.base_fraction = f; });
  for (double ridge : {0.0, 0.01, 0.03, 0.1})
    v.emplace_back("refine covariate=tip ridge " + std::to_string(ridge).substr(0, 4), [ridge](P& p) {
      p.cluster.refine_covariate = RefineCovariate::tip_distance;
      p.cluster.refinement.covariate_ridge = ridge;
    });
  for (int starts : {8, 16})
    v.emplace_back("pooling 2 starts=" + std::to_string(starts), [starts](P& p) {
      p.cluster.refine_starts = starts;
      p.cluster.refinement.covariance_pooling = 2;
    });
  for (double k : {0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0})
    v.emplace_back("pooling " + std::to_string(k).substr(0, 4), [k](P& p) { p.cluster.refinement.covariance_pooling = k; });
  v.emplace_back("refine covariate=none", [](P& p) { p.cluster.refine_covariate = RefineCovariate::none; });
  v.emplace_back("refine covariate=tip", [](P& p) { p.cluster.refine_covariate = RefineCovariate::tip_distance; });
  v.emplace_back("gb=contacts 0.00 + covariate none", [](P& p) {  // the defaults before 2026-12-22e
    p.descriptors.gb.contact_band = 0.0;
    p.cluster.refine_covariate = RefineCovariate::none;
  });
  for (double f : {0.0, 0.05, 0.25})
    v.emplace_back("gb=contacts " + std::to_string(f).substr(0, 4),
                   [f](P& p) { p.descriptors.gb.contact_band = f; });
  v.emplace_back("sc=peak", [](P& p) { p.descriptors.sc.reduction = ShapeContextReduction::peak; });
  v.emplace_back("sc=mean_cosine",
                 [](P& p) { p.descriptors.sc.reduction = ShapeContextReduction::mean_cosine; });
  for (int bins : {25, 100})
    v.emplace_back("bins=" + std::to_string(bins), [bins](P& p) { p.histograms.bins = bins; });
  for (double f : {0.0, 0.2})
    v.emplace_back("semantic_prune=" + std::to_string(f).substr(0, 4),
                   [f](P& p) { p.semantic_prune.fraction = f; });
  for (double f : {0.5, 0.9})
    v.emplace_back("skeleton_prune=" + std::to_string(f).substr(0, 4),
                   [f](P& p) { p.skeleton_prune.fraction = f; });
  for (double l : {0.5, 4.0, 8.0, 16.0})
    v.emplace_back("smoothness=" + std::to_string(l).substr(0, 4),
                   [l](P& p) { p.cosegment.smoothness = l; });
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data = std::getenv("COSK_SHARED_DATA") ? std::getenv("COSK_SHARED_DATA")
                                                  : "/work/shared/data";
  fs::path work = "/tmp/cosk_results";
  std::vector<std::string> families = {"Plier", "quadruped", "humanoid", "chairs"};
  int max_shapes = 0, synth_count = 6;
  std::uint64_t synth_seed = 7;
  double synth_variation = 1.0;  // SynthFamilyParams::variation
  bool ablation = false, diagnostics = false;
  std::function<void(PipelineParams&)> diagnose_change = [](PipelineParams&) {};  // --diagnose-variant
  std::string only;  // run only the ablation variants whose name starts with this
  PipelineParams base;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--data") data = next();
    else if (a == "--work") work = next();
    else if (a == "--families") families = split(next());
    else if (a == "--max-shapes") max_shapes = std::stoi(next());
    else if (a == "--synth-count") synth_count = std::stoi(next());
    else if (a == "--synth-seed") synth_seed = std::stoull(next());
    else if (a == "--synth-variation") synth_variation = std::stod(next());
    else if (a == "--ablation") ablation = true;
    else if (a == "--diagnose") diagnostics = true;
    else if (a == "--diagnose-variant") {
      diagnostics = true;
      const std::string name = next();
      const auto variants = ablation_variants();
      const auto found = std::find_if(variants.begin(), variants.end(),
                                      [&](const auto& v) { return v.first == name; });
      if (found == variants.end()) {
        std::fprintf(stderr, "cosk_results: no ablation variant called '%s'\n", name.c_str());
        return 2;
      }
      diagnose_change = found->second;
    }
    else if (a == "--kernel") {
      const std::string k = next();
      base.cluster.kernel = k == "paper_linear" ? AffinityKernel::paper_linear
                            : k == "local_scaling" ? AffinityKernel::local_scaling
                                                   : AffinityKernel::squared;
    } else if (a == "--only") only = next();
    else if (a == "--method") base.method = next() == "contraction" ? SkeletonMethod::contraction
                                                                     : SkeletonMethod::mcf;
    else {
      std::fprintf(stderr,
                   "usage: cosk_results [--data DIR] [--work DIR] [--families a,b] "
                   "[--max-shapes N] [--synth-count N] [--synth-seed S] [--synth-variation V] [--method mcf|contraction] [--kernel K] [--ablation [--only PREFIX]] "
                   "[--diagnose | --diagnose-variant NAME]\n");
      return 2;
    }
  }
  std::printf("%-12s %-26s %4s %2s  %6s  %6s  %6s  %6s  %6s   alpha (sdf cf sc agd gb)\n",
              "family", "variant", "n", "C", "ours", "precut", "1-lab", "paper", "1-RI");
  for (const std::string& name : families) {
    try {
      Family fam;
      if (name == "quadruped" || name == "humanoid") {
        fam = load_synth(*synth_family_from_string(name), synth_count, synth_seed, synth_variation,
                         base);
      } else if (name == "chairs" || name == "tele-aliens") {
        fam = load_coseg(name, data, work, max_shapes, base);
      } else {
        fam = load_psb(name, data, work, max_shapes, base);
      }
      for (const std::string& f : fam.failures) std::fprintf(stderr, "%s: %s\n", name.c_str(), f.c_str());
      if (fam.shapes.size() < 2 || fam.parts < 1) {
        std::fprintf(stderr, "%s: too few usable shapes\n", name.c_str());
        continue;
      }
      PipelineParams p = base;
      p.parts = fam.parts;
      if (diagnostics) {
        PipelineParams d = p;
        diagnose_change(d);
        diagnose(fam, d);
      }
      print_row(fam.name, fam.consistent ? "default" : "default (proxy)", fam, evaluate(fam, p));
      if (!ablation) continue;
      for (const auto& [variant, change] : ablation_variants()) {
        if (!only.empty() && variant.rfind(only, 0) != 0) continue;
        PipelineParams q = p;
        change(q);
        if (variant.rfind("gb=", 0) == 0 || variant.rfind("sc=", 0) == 0) {
          // a descriptor variant: recompute that descriptor of every shape
          const Descriptor which = variant[0] == 'g' ? Descriptor::gb : Descriptor::sc;
          Family changed = fam;
          for (Shape& sh : changed.shapes)
            sh.descriptors.values.col(static_cast<int>(which)) =
                compute_descriptor(sh.mesh, which, q.descriptors);
          if (diagnostics) diagnose(changed, q);
          print_row(fam.name, variant, changed, evaluate(changed, q));
          continue;
        }
        if (diagnostics) diagnose(fam, q);
        print_row(fam.name, variant, fam, evaluate(fam, q));
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    }
  }
  return 0;
}
