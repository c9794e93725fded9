#include <cosk/core/errors.h>
#include <cosk/report/palette.h>
#include <cosk/report/render_mesh.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <numbers>

namespace cosk {
namespace {

bool is_background(const Image& im, size_t p) {
  return im.rgb[3 * p] == 255 && im.rgb[3 * p + 1] == 255 && im.rgb[3 * p + 2] == 255;
}

size_t covered_pixels(const Image& im) {
  size_t n = 0;
  for (size_t p = 0; p < static_cast<size_t>(im.width) * im.height; ++p) n += !is_background(im, p);
  return n;
}

// A straight skeleton along the capsule's axis (x), inside the surface.
Skeleton axis_skeleton(double half_length, int edges) {
  Skeleton s;
  s.nodes.resize(edges + 1, 3);
  s.edges.resize(edges, 2);
  for (int i = 0; i <= edges; ++i) s.nodes.row(i) << -half_length + 2 * half_length * i / edges, 0, 0;
  for (int e = 0; e < edges; ++e) s.edges.row(e) << e, e + 1;
  return s;
}

TEST(RenderMesh, SphereCoversDiscOfExpectedArea) {
  const Mesh sphere = make_icosphere(4, 1.0);
  for (const ViewDirection view : {ViewDirection::front, ViewDirection::side, ViewDirection::top,
                                   ViewDirection::three_quarter}) {
    const RenderParams params{.width = 240, .height = 240, .view = view, .margin = 0.1};
    const Image im = render_mesh(sphere, params);
    ASSERT_EQ(im.rgb.size(), 240u * 240u * 3u);
    // The bounding box of the projection spans 80 % of the side; the disc inscribed in it.
    // (A subdivided icosahedron is a polyhedron: its silhouette is slightly inside the circle.)
    const double radius = 0.5 * 240 * 0.8;
    const double expected = std::numbers::pi * radius * radius;
    EXPECT_NEAR(static_cast<double>(covered_pixels(im)), expected, 0.03 * expected)
        << view_direction_name(view);
    // Centre pixel covered, corners background.
    EXPECT_FALSE(is_background(im, 120 * 240 + 120));
    EXPECT_TRUE(is_background(im, 0));
    EXPECT_TRUE(is_background(im, 240 * 240 - 1));
  }
}

TEST(RenderMesh, SameBytesAtAnyThreadCount) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.06);
  Eigen::VectorXi labels(capsule.F.rows());
  for (Eigen::Index f = 0; f < labels.size(); ++f) labels(f) = capsule.V(capsule.F(f, 0), 0) > 0 ? 1 : 0;
  const Skeleton skel = axis_skeleton(1.0, 10);
  Eigen::VectorXi edge_labels = Eigen::VectorXi::LinSpaced(10, 0, 9);
  const RenderLayers layers{.face_labels = &labels, .skeleton = &skel, .edge_labels = &edge_labels};
  const RenderParams params{.width = 200, .height = 150, .view = ViewDirection::three_quarter, .mesh_opacity = 0.6};
  Image one;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = render_mesh(capsule, layers, params);
  }
  for (int threads : {2, 4}) {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, threads);
    const Image again = render_mesh(capsule, layers, params);
    EXPECT_EQ(again.rgb, one.rgb) << threads << " threads";
  }
  EXPECT_EQ(render_mesh(capsule, layers, params).rgb, one.rgb);
}

TEST(RenderMesh, ColoursComeFromThePaletteTimesShading) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.06);
  Eigen::VectorXi labels(capsule.F.rows());
  for (Eigen::Index f = 0; f < labels.size(); ++f)
    labels(f) = std::min(3, static_cast<int>(std::floor((capsule.V(capsule.F(f, 0), 0) + 1.3) / 0.65)));  // 0..3
  const RenderParams params{.width = 160, .height = 160, .view = ViewDirection::three_quarter, .ambient = 0.35};
  const Image im = render_mesh(capsule, {.face_labels = &labels}, params);
  size_t checked = 0;
  std::array<int, 4> seen{};
  for (size_t p = 0; p < static_cast<size_t>(im.width) * im.height; ++p) {
    if (is_background(im, p)) continue;
    bool matched = false;
    for (int l = 0; l < 4 && !matched; ++l) {
      const auto c = label_color(l);
      // s from the brightest channel, then every channel must agree to rounding.
      int k = 0;
      for (int j = 1; j < 3; ++j)
        if (c[j] > c[k]) k = j;
      const double s = im.rgb[3 * p + k] / static_cast<double>(c[k]);
      if (s < 0.35 - 0.01 || s > 1.0 + 0.01) continue;
      matched = true;
      for (int j = 0; j < 3; ++j)
        if (std::abs(im.rgb[3 * p + j] - s * c[j]) > 1.5) matched = false;
      if (matched) ++seen[l];
    }
    EXPECT_TRUE(matched) << "pixel " << p << " (" << int(im.rgb[3 * p]) << "," << int(im.rgb[3 * p + 1]) << ","
                         << int(im.rgb[3 * p + 2]) << ") is no shaded palette colour";
    ++checked;
    if (!matched) break;
  }
  EXPECT_GT(checked, 1000u);
  for (int l = 0; l < 4; ++l) EXPECT_GT(seen[l], 0) << "label " << l << " never drawn";
}

TEST(RenderMesh, ShadingVariesWithTheNormal) {
  const Image im = render_mesh(make_icosphere(3), {.width = 120, .height = 120});
  // Grey sphere: the centre faces the head light, the rim is darker.
  const size_t centre = 60 * 120 + 60, rim = 60 * 120 + 13;
  ASSERT_FALSE(is_background(im, rim));
  EXPECT_GT(im.rgb[3 * centre], im.rgb[3 * rim] + 20);
}

TEST(RenderMesh, SkeletonOnTopIsVisibleAndDepthTestedIsHidden) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.06);
  const Skeleton skel = axis_skeleton(1.0, 8);
  Eigen::VectorXi edge_labels = Eigen::VectorXi::Constant(8, 2);
  const auto line = label_color(2);
  auto count_line = [&](const Image& im) {
    size_t n = 0;
    for (size_t p = 0; p < static_cast<size_t>(im.width) * im.height; ++p) {
      bool same = true;
      for (int j = 0; j < 3; ++j) same = same && std::abs(im.rgb[3 * p + j] - 0.7 * line[j]) <= 1;
      n += same;
    }
    return n;
  };
  const RenderLayers layers{.skeleton = &skel, .edge_labels = &edge_labels};
  const Image top = render_mesh(capsule, layers, {.width = 200, .height = 200});
  const Image hidden = render_mesh(capsule, layers, {.width = 200, .height = 200, .skeleton_on_top = false});
  EXPECT_GT(count_line(top), 200u);  // a ~3 px line across most of the image
  EXPECT_EQ(count_line(hidden), 0u);
  // Without a mesh in front, a depth-tested skeleton is drawn.
  const Image alone = render_mesh(Mesh{}, layers, {.width = 200, .height = 200, .skeleton_on_top = false});
  EXPECT_GT(count_line(alone), 200u);
}

TEST(RenderMesh, ViewDirectionsShowDifferentSilhouettes) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.06);  // along x
  const RenderParams front{.width = 200, .height = 200, .view = ViewDirection::front};
  const RenderParams side{.width = 200, .height = 200, .view = ViewDirection::side};
  // Front: a long horizontal capsule fitted to the width; side: a disc filling the image.
  const size_t a = covered_pixels(render_mesh(capsule, front)), b = covered_pixels(render_mesh(capsule, side));
  EXPECT_GT(b, 2 * a);
  EXPECT_EQ(parse_view_direction("three-quarter"), ViewDirection::three_quarter);
  EXPECT_EQ(parse_view_direction(view_direction_name(ViewDirection::top)), ViewDirection::top);
}

TEST(RenderMesh, BestAxisViewShowsTheLargestBoundingBoxFace) {
  Mesh flat = make_capsule(1.0, 0.3, 0.06);  // along x
  EXPECT_EQ(best_axis_view(flat), ViewDirection::front);  // front and top tie: front
  flat.V.col(1) *= 0.1;                                    // flat in y: seen from the top
  EXPECT_EQ(best_axis_view(flat), ViewDirection::top);
  Mesh upright = make_capsule(1.0, 0.3, 0.06);
  upright.V.col(0).swap(upright.V.col(2));                 // along z, flat in x
  upright.V.col(0) *= 0.2;
  EXPECT_EQ(best_axis_view(upright), ViewDirection::side);
  EXPECT_EQ(best_axis_view(Mesh{}), ViewDirection::front);
  // Rendering with best_axis is rendering with the resolved direction.
  EXPECT_EQ(render_mesh(flat, {.width = 64, .height = 64, .view = ViewDirection::best_axis}).rgb,
            render_mesh(flat, {.width = 64, .height = 64, .view = ViewDirection::top}).rgb);
  EXPECT_EQ(parse_view_direction("auto"), ViewDirection::best_axis);
}

TEST(RenderMesh, RejectsBadInput) {
  const Mesh sphere = make_icosphere(1);
  EXPECT_THROW(render_mesh(sphere, {.width = 0}), InvalidInput);
  EXPECT_THROW(render_mesh(sphere, {.height = 9000}), InvalidInput);
  EXPECT_THROW(render_mesh(sphere, {.mesh_opacity = 0.0}), InvalidInput);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(sphere.F.rows() - 1);
  EXPECT_THROW(render_mesh(sphere, {.face_labels = &labels}), InvalidInput);
  Skeleton bad;
  bad.nodes = MatX3d::Zero(2, 3);
  bad.edges.resize(1, 2);
  bad.edges << 0, 5;
  EXPECT_THROW(render_mesh(sphere, {.skeleton = &bad}), InvalidInput);
  Mesh nan = sphere;
  nan.V(0, 0) = std::nan("");
  EXPECT_THROW(render_mesh(nan), InvalidInput);
  // An empty mesh is a white image.
  const Image blank = render_mesh(Mesh{}, {.width = 8, .height = 4});
  EXPECT_EQ(covered_pixels(blank), 0u);
}

}  // namespace
}  // namespace cosk
