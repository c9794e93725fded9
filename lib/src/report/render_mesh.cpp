#include <cosk/report/render_mesh.h>

#include <cosk/core/errors.h>
#include <cosk/report/palette.h>

#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosk {

namespace {

using Rgb = std::array<std::uint8_t, 3>;

constexpr int kBandRows = 16;
constexpr Rgb kOutline{25, 25, 25};
constexpr Rgb kUnlabelledEdge{70, 70, 70};
constexpr Rgb kNode{20, 20, 20};

struct Camera {
  Vec3 right, up, toward;  // toward: from the scene to the camera; depth = p . toward
};

Camera camera_for(ViewDirection view) {
  Vec3 toward, up;
  switch (view) {
    case ViewDirection::front: toward = {0, 0, 1}; up = {0, 1, 0}; break;
    case ViewDirection::side: toward = {1, 0, 0}; up = {0, 1, 0}; break;
    case ViewDirection::top: toward = {0, 1, 0}; up = {0, 0, -1}; break;
    case ViewDirection::three_quarter:
    case ViewDirection::best_axis:  // resolved by the caller
      toward = Vec3(1.0, 0.6, 1.0).normalized();
      up = (Vec3(0, 1, 0) - toward.y() * toward).normalized();
      break;
  }
  return {up.cross(toward), up, toward};
}

std::uint8_t to_byte(double x) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
}

Rgb scaled(const Rgb& c, double s) { return {to_byte(c[0] * s), to_byte(c[1] * s), to_byte(c[2] * s)}; }

// One projected point: pixel coordinates (x right, y down) and depth (larger is nearer).
struct Projected {
  double x, y, z;
};

}  // namespace

ViewDirection best_axis_view(const Mesh& mesh) {
  if (mesh.V.rows() == 0) return ViewDirection::front;
  const Vec3 e = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).transpose();
  const double front = e.x() * e.y(), side = e.z() * e.y(), top = e.x() * e.z();
  if (front >= side && front >= top) return ViewDirection::front;
  return side >= top ? ViewDirection::side : ViewDirection::top;
}

ViewDirection parse_view_direction(const std::string& name) {
  if (name == "auto") return ViewDirection::best_axis;
  if (name == "front") return ViewDirection::front;
  if (name == "side") return ViewDirection::side;
  if (name == "top") return ViewDirection::top;
  if (name == "three-quarter" || name == "three_quarter" || name == "34")
    return ViewDirection::three_quarter;
  throw InvalidInput("unknown view direction '" + name + "' (front, side, top, three-quarter, auto)");
}

std::string view_direction_name(ViewDirection view) {
  switch (view) {
    case ViewDirection::front: return "front";
    case ViewDirection::side: return "side";
    case ViewDirection::top: return "top";
    case ViewDirection::three_quarter: return "three-quarter";
    case ViewDirection::best_axis: return "auto";
  }
  return "front";
}

Image render_mesh(const Mesh& mesh, const RenderParams& params) { return render_mesh(mesh, {}, params); }

Image render_mesh(const Mesh& mesh, const RenderLayers& layers, const RenderParams& params) {
  const int W = params.width, H = params.height;
  if (W < 1 || H < 1 || W > 8192 || H > 8192)
    throw InvalidInput("render_mesh: image size " + std::to_string(W) + "x" + std::to_string(H) +
                       " not in [1, 8192]");
  if (!(params.mesh_opacity > 0.0 && params.mesh_opacity <= 1.0) ||
      !(params.ambient >= 0.0 && params.ambient <= 1.0) || !(params.margin >= 0.0 && params.margin < 0.5) ||
      !(params.line_width >= 0.0) || !(params.node_radius >= 0.0))
    throw InvalidInput("render_mesh: opacity, ambient, margin, line width or node radius out of range");
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  if (!mesh.V.allFinite()) throw InvalidInput("render_mesh: mesh has non-finite vertex coordinates");
  if (nf > 0 && (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= nv))
    throw InvalidInput("render_mesh: face indices out of range");
  if (layers.face_labels && layers.face_labels->size() != nf)
    throw InvalidInput("render_mesh: " + std::to_string(layers.face_labels->size()) +
                       " face labels for " + std::to_string(nf) + " faces");
  const Skeleton* skel = layers.skeleton;
  if (skel) {
    if (!skel->nodes.allFinite()) throw InvalidInput("render_mesh: skeleton has non-finite nodes");
    if (skel->edges.rows() > 0 &&
        (skel->edges.minCoeff() < 0 || skel->edges.maxCoeff() >= skel->nodes.rows()))
      throw InvalidInput("render_mesh: skeleton edge indices out of range");
    if (layers.edge_labels && layers.edge_labels->size() != skel->edges.rows())
      throw InvalidInput("render_mesh: " + std::to_string(layers.edge_labels->size()) +
                         " edge labels for " + std::to_string(skel->edges.rows()) + " edges");
  }

  // Fit the view to the projected bounding box of the mesh and the skeleton nodes.
  const Camera cam =
      camera_for(params.view == ViewDirection::best_axis ? best_axis_view(mesh) : params.view);
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
  double zmin = umin, zmax = -umin;
  auto extend = [&](const Vec3& p) {
    const double u = p.dot(cam.right), v = p.dot(cam.up), z = p.dot(cam.toward);
    umin = std::min(umin, u), umax = std::max(umax, u);
    vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    zmin = std::min(zmin, z), zmax = std::max(zmax, z);
  };
  for (Eigen::Index i = 0; i < nv; ++i) extend(mesh.V.row(i).transpose());
  if (skel)
    for (Eigen::Index i = 0; i < skel->nodes.rows(); ++i) extend(skel->nodes.row(i).transpose());

  Image image{W, H, std::vector<std::uint8_t>(static_cast<size_t>(W) * H * 3)};
  for (size_t p = 0; p < static_cast<size_t>(W) * H; ++p)
    for (int c = 0; c < 3; ++c) image.rgb[3 * p + c] = params.background[static_cast<size_t>(c)];
  if (!(umax >= umin)) return image;  // nothing to draw

  const double du = umax - umin, dv = vmax - vmin;
  const double avail_w = W * (1.0 - 2.0 * params.margin), avail_h = H * (1.0 - 2.0 * params.margin);
  double scale = 1.0;
  if (du > 0 && dv > 0) scale = std::min(avail_w / du, avail_h / dv);
  else if (du > 0) scale = avail_w / du;
  else if (dv > 0) scale = avail_h / dv;
  const double uc = 0.5 * (umin + umax), vc = 0.5 * (vmin + vmax);
  auto project = [&](const Vec3& p) {
    return Projected{0.5 * W + (p.dot(cam.right) - uc) * scale, 0.5 * H - (p.dot(cam.up) - vc) * scale,
                     p.dot(cam.toward)};
  };
  const double depth_bias = 1e-4 * std::max(zmax - zmin, 1e-12);

  // Per-vertex projection and per-face shaded colour and screen rows.
  std::vector<Projected> pv(static_cast<size_t>(nv));
  for (Eigen::Index i = 0; i < nv; ++i) pv[static_cast<size_t>(i)] = project(mesh.V.row(i).transpose());
  const Vec3 light = (cam.toward + 0.35 * cam.up + 0.2 * cam.right).normalized();
  std::vector<Rgb> face_rgb(static_cast<size_t>(nf));
  std::vector<std::array<int, 2>> face_rows(static_cast<size_t>(nf));
  const Rgb bg = params.background;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)).transpose(), b = mesh.V.row(mesh.F(f, 1)).transpose(),
               c = mesh.V.row(mesh.F(f, 2)).transpose();
    const Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    const double lambert = len > 0 ? std::abs(n.dot(light)) / len : 0.0;
    const double s = params.ambient + (1.0 - params.ambient) * lambert;
    const int label = layers.face_labels ? (*layers.face_labels)(f) : -1;
    Rgb rgb = scaled(label_color(label), s);
    if (params.mesh_opacity < 1.0)
      for (int k = 0; k < 3; ++k)
        rgb[static_cast<size_t>(k)] = to_byte(bg[static_cast<size_t>(k)] +
                                              params.mesh_opacity * (rgb[static_cast<size_t>(k)] -
                                                                     bg[static_cast<size_t>(k)]));
    face_rgb[static_cast<size_t>(f)] = rgb;
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (int k = 0; k < 3; ++k) {
      ylo = std::min(ylo, pv[static_cast<size_t>(mesh.F(f, k))].y);
      yhi = std::max(yhi, pv[static_cast<size_t>(mesh.F(f, k))].y);
    }
    face_rows[static_cast<size_t>(f)] = {static_cast<int>(std::floor(ylo - 0.5)),
                                         static_cast<int>(std::ceil(yhi - 0.5))};
  }

  // Skeleton overlay, projected; element colours in drawing order.
  struct Segment {
    Projected a, b;
    Rgb fill;
  };
  std::vector<Segment> segments;
  std::vector<Projected> nodes;
  if (skel) {
    std::vector<Projected> pn(static_cast<size_t>(skel->nodes.rows()));
    for (Eigen::Index i = 0; i < skel->nodes.rows(); ++i)
      pn[static_cast<size_t>(i)] = project(skel->nodes.row(i).transpose());
    for (Eigen::Index e = 0; e < skel->edges.rows(); ++e) {
      const Rgb fill = layers.edge_labels ? scaled(label_color((*layers.edge_labels)(e)), 0.7) : kUnlabelledEdge;
      segments.push_back({pn[static_cast<size_t>(skel->edges(e, 0))], pn[static_cast<size_t>(skel->edges(e, 1))], fill});
    }
    if (params.node_radius > 0) nodes = pn;
  }
  const double inner = 0.5 * params.line_width, outer = inner + (params.line_width > 0 ? 1.0 : 0.0);
  const double node_r = params.node_radius;

  const int bands = (H + kBandRows - 1) / kBandRows;
  cosk::parallel_for(0, bands, [&](int band) {
    const int y0 = band * kBandRows, y1 = std::min(H, y0 + kBandRows);
    const size_t band_pixels = static_cast<size_t>(y1 - y0) * W;
    constexpr double none = -std::numeric_limits<double>::infinity();
    std::vector<double> zbuf(band_pixels, none);
    std::vector<int> face_at(band_pixels, -1);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const auto& rows = face_rows[static_cast<size_t>(f)];
      if (rows[1] < y0 || rows[0] >= y1) continue;
      const Projected& p0 = pv[static_cast<size_t>(mesh.F(f, 0))];
      const Projected& p1 = pv[static_cast<size_t>(mesh.F(f, 1))];
      const Projected& p2 = pv[static_cast<size_t>(mesh.F(f, 2))];
      const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
      if (std::abs(area) < 1e-12) continue;
      const int xa = std::max(0, static_cast<int>(std::floor(std::min({p0.x, p1.x, p2.x}) - 0.5)));
      const int xb = std::min(W - 1, static_cast<int>(std::ceil(std::max({p0.x, p1.x, p2.x}) - 0.5)));
      const int ya = std::max(y0, rows[0]), yb = std::min(y1 - 1, rows[1]);
      for (int y = ya; y <= yb; ++y) {
        const double py = y + 0.5;
        for (int x = xa; x <= xb; ++x) {
          const double px = x + 0.5;
          const double w0 = ((p2.x - p1.x) * (py - p1.y) - (px - p1.x) * (p2.y - p1.y)) / area;
          const double w1 = ((p0.x - p2.x) * (py - p2.y) - (px - p2.x) * (p0.y - p2.y)) / area;
          const double w2 = 1.0 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const double z = w0 * p0.z + w1 * p1.z + w2 * p2.z;
          const size_t i = static_cast<size_t>(y - y0) * W + x;
          if (z > zbuf[i]) zbuf[i] = z, face_at[i] = static_cast<int>(f);
        }
      }
    }
    // Overlay: its own depth buffer; a fill beats an outline at the same depth.
    std::vector<double> ozbuf(band_pixels, none);
    std::vector<Rgb> orgb(band_pixels);
    auto plot = [&](int x, int y, double z, double bonus, const Rgb& rgb) {
      const size_t i = static_cast<size_t>(y - y0) * W + x;
      if (!params.skeleton_on_top && face_at[i] >= 0 && z < zbuf[i] - 10 * depth_bias) return;
      if (z + bonus > ozbuf[i]) ozbuf[i] = z + bonus, orgb[i] = rgb;
    };
    for (const Segment& s : segments) {
      const int xa = std::max(0, static_cast<int>(std::floor(std::min(s.a.x, s.b.x) - outer - 0.5)));
      const int xb = std::min(W - 1, static_cast<int>(std::ceil(std::max(s.a.x, s.b.x) + outer - 0.5)));
      const int ya = std::max(y0, static_cast<int>(std::floor(std::min(s.a.y, s.b.y) - outer - 0.5)));
      const int yb = std::min(y1 - 1, static_cast<int>(std::ceil(std::max(s.a.y, s.b.y) + outer - 0.5)));
      const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, len2 = dx * dx + dy * dy;
      for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
          const double px = x + 0.5 - s.a.x, py = y + 0.5 - s.a.y;
          const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
          const double ex = px - t * dx, ey = py - t * dy, d = std::sqrt(ex * ex + ey * ey);
          if (d > outer) continue;
          const double z = s.a.z + t * (s.b.z - s.a.z);
          if (d <= inner) plot(x, y, z, depth_bias, s.fill);
          else plot(x, y, z, 0.0, kOutline);
        }
    }
    for (const Projected& n : nodes) {
      const int xa = std::max(0, static_cast<int>(std::floor(n.x - node_r - 0.5)));
      const int xb = std::min(W - 1, static_cast<int>(std::ceil(n.x + node_r - 0.5)));
      const int ya = std::max(y0, static_cast<int>(std::floor(n.y - node_r - 0.5)));
      const int yb = std::min(y1 - 1, static_cast<int>(std::ceil(n.y + node_r - 0.5)));
      for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
          const double ex = x + 0.5 - n.x, ey = y + 0.5 - n.y;
          if (ex * ex + ey * ey <= node_r * node_r) plot(x, y, n.z, 2 * depth_bias, kNode);
        }
    }
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const size_t i = static_cast<size_t>(y - y0) * W + x;
        const Rgb* rgb = nullptr;
        if (ozbuf[i] > none) rgb = &orgb[i];
        else if (face_at[i] >= 0) rgb = &face_rgb[static_cast<size_t>(face_at[i])];
        if (!rgb) continue;
        std::uint8_t* out = &image.rgb[(static_cast<size_t>(y) * W + x) * 3];
        out[0] = (*rgb)[0], out[1] = (*rgb)[1], out[2] = (*rgb)[2];
      }
  });
  return image;
}

}  // namespace cosk
