#include <cosk/core/errors.h>
#include <cosk/report/write_report.h>
#include <cosk/synth/shapes.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

namespace cosk {
namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// A capsule along x with a straight 6-edge skeleton, labelled in thirds.
ShapeOutcome capsule_shape(const std::string& name, double half_length) {
  ShapeOutcome s;
  s.name = name;
  Mesh mesh = make_capsule(half_length, 0.3, 0.08);
  s.vertices = static_cast<int>(mesh.V.rows());
  s.faces = static_cast<int>(mesh.F.rows());
  Skeleton skel;
  skel.nodes.resize(7, 3);
  skel.edges.resize(6, 2);
  for (int i = 0; i < 7; ++i) skel.nodes.row(i) << -half_length + half_length * i / 3.0, 0, 0;
  for (int e = 0; e < 6; ++e) skel.edges.row(e) << e, e + 1;
  Eigen::VectorXi edge_label(6);
  edge_label << 0, 0, 1, 1, 2, 2;
  Segmentation seg;
  seg.face_label.resize(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const double x = mesh.V(mesh.F(f, 0), 0);
    seg.face_label(f) = x < -half_length / 3 ? 0 : (x < half_length / 3 ? 1 : 2);
  }
  s.mesh = share(std::move(mesh));
  s.skeleton = share(skel);
  s.coskeleton = share(CoSkeleton{skel, edge_label});
  s.segmentation = share(std::move(seg));
  return s;
}

FamilyResult family(int shapes) {
  FamilyResult r;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < shapes; ++i) r.shapes.push_back(capsule_shape("capsule_0" + std::to_string(i), 0.8 + 0.1 * i));
  r.expected_shapes = shapes + 1;
  r.failures.push_back({"broken", "broken.off", "validate", "InvalidInput", "broken.off: open mesh, 12 boundary edges"});
  r.clustering.parts = 3;
  r.clustering.iterations = 4;
  r.clustering.alpha = {0.31, 0.12, 0.07, 0.29, 0.21};
  r.clustering.embedding.resize(6 * shapes, 3);
  for (int i = 0; i < shapes; ++i) {
    r.clustering.edge_labels.push_back(r.shapes[static_cast<size_t>(i)].coskeleton->edge_label);
    for (int e = 0; e < 6; ++e)
      for (int c = 0; c < 3; ++c) r.clustering.embedding(6 * i + e, c) = (c == e / 2 ? 1.0 : 0.0) + noise(rng);
  }
  r.stage_seconds = {{"skeleton", 1.5}, {"descriptors", 3.25}, {"cluster", 0.5}};
  r.wall_seconds = 4.0;
  return r;
}

TEST(ReportHtml, IsOneSelfContainedFileWithEveryShapePlotsAndWeights) {
  const FamilyResult r = family(3);
  const std::string html = report_html(r, {}, PipelineParams{}, {.embedding = {.iterations = 100}});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  for (const ShapeOutcome& s : r.shapes) EXPECT_GE(count(html, s.name), 2u) << s.name;
  EXPECT_NE(html.find("id=\"embedding\""), std::string::npos);
  EXPECT_EQ(count(html, "<circle"), 18u);  // every skeleton edge of the family
  EXPECT_NE(html.find("id=\"alpha-weights\""), std::string::npos);
  for (const char* a : {"0.3100", "0.1200", "0.0700", "0.2900", "0.2100"}) EXPECT_NE(html.find(a), std::string::npos) << a;
  for (const char* d : {">sdf<", ">cf<", ">sc<", ">agd<", ">gb<"}) EXPECT_NE(html.find(d), std::string::npos) << d;
  EXPECT_NE(html.find("descriptors"), std::string::npos);  // timings
  EXPECT_NE(html.find("broken.off: open mesh, 12 boundary edges"), std::string::npos);  // failures
  // Two views x (skeleton, co-skeleton) per shape, all inline PNGs.
  EXPECT_EQ(count(html, "<img "), 12u);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,"), 12u);
  EXPECT_NE(html.find("7 nodes / 6 edges"), std::string::npos);
  EXPECT_EQ(html.find("Accuracy"), std::string::npos) << "no truth, no accuracy section";
  EXPECT_EQ(html.find("tip distance"), std::string::npos);  // plain Gaussians here
  FamilyResult tip = family(3);
  tip.clustering.tip_covariate = true;  // what RefineCovariate::automatic chose is shown
  EXPECT_NE(report_html(tip, {}, PipelineParams{}, {.embedding = {.iterations = 10}})
                .find("clusters follow the tip distance"),
            std::string::npos);
}

TEST(ReportHtml, UsesGivenImagesWhenTheMeshWasNotKept) {
  FamilyResult r = family(2);
  std::map<std::string, ShapeImages> images;
  images["capsule_00"] = render_shape_images(r.shapes[0], {.views = {ViewDirection::top}, .size = 64});
  for (ShapeOutcome& s : r.shapes) s.mesh.reset();
  const std::string html = report_html(r, images, PipelineParams{}, {.embedding = {.iterations = 50}});
  EXPECT_EQ(count(html, "<img "), 2u);  // capsule_00 from the map; capsule_01 has no mesh
  EXPECT_NE(html.find("co-skeleton, top"), std::string::npos);
  EXPECT_NE(html.find("capsule_01"), std::string::npos);
  EXPECT_NE(html.find("the mesh was not kept"), std::string::npos);
}

TEST(ReportHtml, ShowsAccuracyWhenGivenAndEscapesNames) {
  FamilyResult r = family(2);
  r.failures[0].message = "<b>&\"bad\"";
  const std::string html = report_html(
      r, {}, PipelineParams{},
      {.accuracy = {{"capsule_00", 0.925}, {"capsule_01", 0.5}}, .family_accuracy = 0.71, .embedding = {.iterations = 50},
       .images = {.views = {ViewDirection::front}, .size = 48}});
  EXPECT_NE(html.find("Accuracy"), std::string::npos);
  EXPECT_NE(html.find("92.5 %"), std::string::npos);
  EXPECT_NE(html.find("71.0 %"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;&amp;&quot;bad&quot;"), std::string::npos);
  EXPECT_EQ(html.find("<b>&"), std::string::npos);
  EXPECT_THROW(report_html(r, {}, PipelineParams{}, {.accuracy = {{"capsule_00", 1.5}}}), InvalidInput);
}

TEST(ReportHtml, WriteReportWritesTheSameHtml) {
  const FamilyResult r = family(2);
  const ReportParams params{.embedding = {.iterations = 50}, .images = {.size = 48}};
  const auto path = test::scratch_dir() / "report.html";
  write_report(path, r, {}, PipelineParams{}, params);
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, report_html(r, {}, PipelineParams{}, params));
  EXPECT_THROW(write_report(path.parent_path() / "missing" / "r.html", r, {}, PipelineParams{}, params), IoError);
}

TEST(RenderShapeImages, RendersEveryViewAndNeedsTheMesh) {
  ShapeOutcome s = capsule_shape("c", 1.0);
  const ShapeImages pics = render_shape_images(s, {.views = {ViewDirection::front, ViewDirection::three_quarter}, .size = 80});
  ASSERT_EQ(pics.views.size(), 2u);
  EXPECT_EQ(pics.name, "c");
  for (const ShapeView& v : pics.views) {
    EXPECT_EQ(v.skeleton_png.substr(1, 3), "PNG");
    EXPECT_EQ(v.coskeleton_png.substr(1, 3), "PNG");
    EXPECT_NE(v.skeleton_png, v.coskeleton_png);
  }
  s.mesh.reset();
  EXPECT_THROW(render_shape_images(s), InvalidInput);
}

}  // namespace
}  // namespace cosk
