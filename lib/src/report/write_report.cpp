#include <cosk/report/write_report.h>

#include <cosk/core/errors.h>
#include <cosk/report/palette.h>

#include "io/detail/base64.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace cosk {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string css_color(int label) {
  const auto c = label_color(label);
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

std::string method_name(SkeletonMethod m) { return m == SkeletonMethod::contraction ? "contraction" : "mcf"; }

constexpr const char* kCss = R"(
body{font-family:sans-serif;margin:24px;color:#222;background:#fff}
h1{font-size:22px;margin:0 0 6px} h2{font-size:18px;margin:28px 0 8px;border-bottom:1px solid #ccc}
h3{font-size:15px;margin:0 0 6px}
table{border-collapse:collapse;font-size:13px} td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}
th{background:#f2f2f2} td.num{text-align:right;font-variant-numeric:tabular-nums}
.summary{font-size:14px;color:#444}
.plots{display:flex;flex-wrap:wrap;gap:24px;align-items:flex-start}
.plot{border:1px solid #ddd;padding:8px}
.shapes{display:flex;flex-wrap:wrap;gap:16px}
.shape{border:1px solid #ccc;padding:10px;border-radius:4px;width:min-content}
.views{display:grid;grid-template-columns:repeat(2,auto);gap:4px}
.views figure{margin:0} .views img{display:block;border:1px solid #eee}
figcaption{font-size:11px;color:#555;text-align:center}
.legend span{display:inline-block;margin-right:10px;font-size:12px}
.legend i{display:inline-block;width:12px;height:12px;margin-right:4px;vertical-align:middle}
.counts{font-size:12px;color:#333;margin:4px 0 8px}
.fail{color:#a00}
)";

void legend(std::ostringstream& h, int parts) {
  h << "<div class=\"legend\">";
  for (int c = 0; c < parts; ++c)
    h << "<span><i style=\"background:" << css_color(c) << "\"></i>part " << c << "</span>";
  h << "</div>\n";
}

void alpha_chart(std::ostringstream& h, const FamilyClustering& cl) {
  const int W = 360, H = 220, left = 40, bottom = 30, top = 20;
  double amax = 0.0;
  for (const double a : cl.alpha) amax = std::max(amax, a);
  if (!(amax > 0)) amax = 1.0;
  h << "<svg id=\"alpha-weights\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H
    << "\" role=\"img\" aria-label=\"alpha weights\">\n";
  h << "<line x1=\"" << left << "\" y1=\"" << H - bottom << "\" x2=\"" << W - 10 << "\" y2=\"" << H - bottom
    << "\" stroke=\"#444\"/>\n";
  const double slot = (W - left - 20) / static_cast<double>(descriptor_count);
  for (int k = 0; k < descriptor_count; ++k) {
    const double a = cl.alpha[static_cast<size_t>(k)];
    const double bh = std::max(0.0, a) / amax * (H - bottom - top);
    const double x = left + k * slot + 0.15 * slot;
    h << "<rect x=\"" << fmt("%.1f", x) << "\" y=\"" << fmt("%.1f", H - bottom - bh) << "\" width=\""
      << fmt("%.1f", 0.7 * slot) << "\" height=\"" << fmt("%.1f", bh) << "\" fill=\"#4a7ab5\"/>\n";
    h << "<text x=\"" << fmt("%.1f", x + 0.35 * slot) << "\" y=\"" << H - bottom + 16
      << "\" font-size=\"12\" text-anchor=\"middle\">" << descriptor_names[static_cast<size_t>(k)] << "</text>\n";
    h << "<text x=\"" << fmt("%.1f", x + 0.35 * slot) << "\" y=\"" << fmt("%.1f", H - bottom - bh - 4)
      << "\" font-size=\"11\" text-anchor=\"middle\">" << fmt("%.3f", a) << "</text>\n";
  }
  h << "</svg>\n";
}

void embedding_plot(std::ostringstream& h, const FamilyResult& result, const Embedding2dParams& ep) {
  const FamilyClustering& cl = result.clustering;
  std::vector<int> label_of_row;
  for (const Eigen::VectorXi& labels : cl.edge_labels)
    for (Eigen::Index e = 0; e < labels.size(); ++e) label_of_row.push_back(labels(e));
  const bool coloured = static_cast<Eigen::Index>(label_of_row.size()) == cl.embedding.rows();
  const Embedding2d emb = embedding_2d(cl.embedding, ep);
  const int W = 480, H = 400, pad = 14;
  h << "<svg id=\"embedding\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H
    << "\" role=\"img\" aria-label=\"2-D embedding of skeleton edges\">\n"
    << "<rect x=\"0.5\" y=\"0.5\" width=\"" << W - 1 << "\" height=\"" << H - 1
    << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
  const Eigen::Index n = emb.points.rows();
  if (n > 0) {
    const Eigen::RowVector2d lo = emb.points.colwise().minCoeff(), hi = emb.points.colwise().maxCoeff();
    const double sx = hi(0) > lo(0) ? (W - 2 * pad) / (hi(0) - lo(0)) : 0.0;
    const double sy = hi(1) > lo(1) ? (H - 2 * pad) / (hi(1) - lo(1)) : 0.0;
    const double s = std::min(sx > 0 ? sx : sy, sy > 0 ? sy : sx);
    const double cx = 0.5 * (lo(0) + hi(0)), cy = 0.5 * (lo(1) + hi(1));
    for (Eigen::Index i = 0; i < n; ++i) {
      const int label = coloured ? label_of_row[static_cast<size_t>(emb.rows[static_cast<size_t>(i)])] : -1;
      h << "<circle cx=\"" << fmt("%.1f", W / 2.0 + (emb.points(i, 0) - cx) * s) << "\" cy=\""
        << fmt("%.1f", H / 2.0 - (emb.points(i, 1) - cy) * s) << "\" r=\"2.6\" fill=\"" << css_color(label)
        << "\" fill-opacity=\"0.8\"/>\n";
    }
  }
  h << "</svg>\n<div class=\"counts\">" << n << " of " << cl.embedding.rows() << " skeleton edges ("
    << (ep.method == EmbeddingMethod::tsne ? "t-SNE" : "PCA") << " of the " << cl.embedding.cols()
    << "-D spectral embedding)</div>\n";
}

std::string img(const std::string& png, const std::string& alt) {
  return "<img alt=\"" + escape(alt) + "\" src=\"data:image/png;base64," + detail::base64_encode(png) + "\">";
}

}  // namespace

std::string report_html(const FamilyResult& result, const std::map<std::string, ShapeImages>& images,
                        const PipelineParams& pipeline, const ReportParams& params) {
  for (const auto& [name, a] : params.accuracy)
    if (!(a >= 0.0 && a <= 1.0)) throw InvalidInput("report: accuracy of " + name + " not in [0, 1]");
  if (params.family_accuracy > 1.0) throw InvalidInput("report: family accuracy not in [0, 1]");
  const FamilyClustering& cl = result.clustering;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(params.title)
    << "</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n";
  h << "<h1>" << escape(params.title) << "</h1>\n<p class=\"summary\">" << result.shapes.size() << " of "
    << result.expected_shapes << " shapes done, " << result.failures.size() << " failed"
    << (result.cancelled ? " (run cancelled)" : "") << "; C = " << cl.parts
    << (cl.parts_suggested ? " (suggested by the eigengap)" : "") << ", AASC iterations " << cl.iterations
    << (cl.tip_covariate ? ", clusters follow the tip distance" : "")
    << "; skeletons: " << method_name(pipeline.method) << ", seed " << pipeline.seed << "; wall time "
    << fmt("%.1f", result.wall_seconds) << " s";
  if (params.family_accuracy >= 0) h << "; family accuracy " << fmt("%.1f", 100 * params.family_accuracy) << " %";
  h << ".</p>\n";
  legend(h, cl.parts);

  h << "<h2>Family</h2>\n<div class=\"plots\">\n";
  h << "<div class=\"plot\"><h3>Skeleton edges in the spectral embedding, coloured by cluster</h3>\n";
  embedding_plot(h, result, params.embedding);
  h << "</div>\n<div class=\"plot\"><h3>Descriptor weights (alpha)</h3>\n";
  alpha_chart(h, cl);
  h << "<table><tr>";
  for (const char* name : descriptor_names) h << "<th>" << name << "</th>";
  h << "</tr><tr>";
  for (const double a : cl.alpha) h << "<td class=\"num\">" << fmt("%.4f", a) << "</td>";
  h << "</tr></table>\n</div>\n";
  h << "<div class=\"plot\"><h3>Stage timings (busy seconds, summed over shapes)</h3>\n<table>"
       "<tr><th>stage</th><th>seconds</th></tr>\n";
  for (const auto& [stage, seconds] : result.stage_seconds)
    h << "<tr><td>" << escape(stage) << "</td><td class=\"num\">" << fmt("%.2f", seconds) << "</td></tr>\n";
  h << "<tr><th>wall clock</th><th class=\"num\">" << fmt("%.2f", result.wall_seconds) << "</th></tr></table>\n</div>\n";
  if (!params.accuracy.empty()) {
    h << "<div class=\"plot\"><h3>Accuracy (Eq. 8, one matching for the family)</h3>\n"
         "<table><tr><th>shape</th><th>accuracy</th></tr>\n";
    for (const auto& [name, a] : params.accuracy)
      h << "<tr><td>" << escape(name) << "</td><td class=\"num\">" << fmt("%.1f", 100 * a) << " %</td></tr>\n";
    if (params.family_accuracy >= 0)
      h << "<tr><th>family</th><th class=\"num\">" << fmt("%.1f", 100 * params.family_accuracy) << " %</th></tr>\n";
    h << "</table>\n</div>\n";
  }
  h << "</div>\n";

  h << "<h2>Failures</h2>\n";
  if (result.failures.empty()) {
    h << "<p>None.</p>\n";
  } else {
    h << "<table><tr><th>shape</th><th>stage</th><th>error</th><th>message</th></tr>\n";
    for (const ShapeFailure& f : result.failures)
      h << "<tr class=\"fail\"><td>" << escape(f.name) << "</td><td>" << escape(f.stage) << "</td><td>"
        << escape(f.error) << "</td><td>" << escape(f.message) << "</td></tr>\n";
    h << "</table>\n";
  }


  h << "<h2>Shapes</h2>\n<div class=\"shapes\">\n";
  for (const ShapeOutcome& shape : result.shapes) {
    h << "<div class=\"shape\" id=\"shape-" << escape(shape.name) << "\">\n<h3>" << escape(shape.name) << "</h3>\n";
    h << "<div class=\"counts\">" << shape.vertices << " vertices, " << shape.faces << " faces";
    if (shape.skeleton)
      h << "; skeleton " << shape.skeleton->nodes.rows() << " nodes / " << shape.skeleton->edges.rows() << " edges";
    if (shape.coskeleton)
      h << "; co-skeleton " << shape.coskeleton->skeleton.nodes.rows() << " nodes / "
        << shape.coskeleton->skeleton.edges.rows() << " edges";
    if (const auto it = params.accuracy.find(shape.name); it != params.accuracy.end())
      h << "; accuracy " << fmt("%.1f", 100 * it->second) << " %";
    h << "</div>\n";
    ShapeImages rendered;
    const ShapeImages* pics = nullptr;
    if (const auto it = images.find(shape.name); it != images.end()) {
      pics = &it->second;
    } else if (shape.mesh) {
      rendered = render_shape_images(shape, params.images);
      pics = &rendered;
    }
    if (pics && !pics->views.empty()) {
      h << "<div class=\"views\">\n";
      for (const ShapeView& v : pics->views) {
        const std::string dir = view_direction_name(v.view);
        h << "<figure>" << img(v.skeleton_png, shape.name + " skeleton " + dir)
          << "<figcaption>initial skeleton, " << dir << "</figcaption></figure>\n";
        if (!v.coskeleton_png.empty())
          h << "<figure>" << img(v.coskeleton_png, shape.name + " co-skeleton " + dir)
            << "<figcaption>co-skeleton, " << dir << "</figcaption></figure>\n";
      }
      h << "</div>\n";
    } else {
      h << "<p class=\"counts\">(no renders: the mesh was not kept)</p>\n";
    }
    h << "</div>\n";
  }
  h << "</div>\n<p class=\"summary\">Generated by cosk. Faces are coloured by co-segmentation label, the same "
       "colour for the same part across the family; co-skeleton edges by their part label.</p>\n</body>\n</html>\n";
  return h.str();
}

void write_report(const std::filesystem::path& path, const FamilyResult& result,
                  const std::map<std::string, ShapeImages>& images, const PipelineParams& pipeline,
                  const ReportParams& params) {
  const std::string html = report_html(result, images, pipeline, params);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IoError(path.string() + ": cannot open for writing");
  out.write(html.data(), static_cast<std::streamsize>(html.size()));
  if (!out) throw IoError(path.string() + ": write failed");
}

}  // namespace cosk
