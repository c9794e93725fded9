#include <cosk/synth/synth_family.h>

#include "synth/detail/part_model.h"
#include "synth/detail/random.h"

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>
#include <cosk/synth/polygonize.h>

#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace cosk {

namespace {

using synth_detail::capsule;
using synth_detail::ellipsoid;
using synth_detail::PartModel;
using synth_detail::Random;

constexpr double deg = std::numbers::pi / 180.0;

// Local frame whose first axis is `forward` and whose third is as close to +z as possible.
Eigen::Matrix3d frame_facing(const Vec3& forward) {
  const Vec3 f = forward.normalized();
  Vec3 left = Vec3::UnitZ().cross(f);
  if (left.norm() < 1e-9) left = Vec3::UnitY();
  left.normalize();
  Eigen::Matrix3d frame;
  frame.col(0) = f;
  frame.col(1) = left;
  frame.col(2) = f.cross(left);
  return frame;
}

// Direction with elevation `el` above the xy plane and azimuth `az` from +x.
Vec3 direction(double az, double el) {
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// `d` turned by `angle` towards `towards` (in the plane they span).
Vec3 bend(const Vec3& d, const Vec3& towards, double angle) {
  Vec3 perp = towards - towards.dot(d) * d;
  if (perp.norm() < 1e-9) return d;
  perp.normalize();
  return (std::cos(angle) * d + std::sin(angle) * perp).normalized();
}

// Quadruped, x forward, z up, y left. Parts: 0 torso, 1 neck, 2 head, 3 leg, 4 tail.
PartModel draw_quadruped(Random& r, double h) {
  PartModel m;
  m.blend = 0.06;
  const double L = r.range(1.6, 2.2);  // torso length
  const double ry = r.range(0.24, 0.34), rz = r.range(0.27, 0.37);
  const double leg_len = r.range(0.8, 1.15), leg_r = r.range(0.085, 0.13);
  const double zc = leg_len + 0.3 * rz;
  m.primitives.push_back(ellipsoid({0, 0, zc}, {L / 2, ry, rz}, Eigen::Matrix3d::Identity(), 0));

  for (int k = 0; k < 4; ++k) {
    const bool front = k < 2;
    const double side = (k % 2 == 0) ? 1.0 : -1.0;
    const Vec3 hip(front ? 0.3 * L : -0.3 * L, side * 0.55 * ry, zc - 0.35 * rz);
    const double swing = r.range(-20, 20) * deg, splay = r.range(4, 12) * deg;
    const double knee = r.range(0, 30) * deg;
    const Vec3 d1 = Vec3(std::sin(swing), side * std::sin(splay), -std::cos(swing)).normalized();
    const double swing2 = swing + (front ? -knee : knee);
    const Vec3 d2 =
        Vec3(std::sin(swing2), side * std::sin(splay), -std::cos(swing2)).normalized();
    const Vec3 knee_p = hip + 0.5 * leg_len * d1, foot = knee_p + 0.5 * leg_len * d2;
    m.primitives.push_back(capsule(hip, knee_p, 1.15 * leg_r, 0.85 * leg_r, 3));
    m.primitives.push_back(capsule(knee_p, foot, 0.85 * leg_r, std::max(0.7 * leg_r, 1.6 * h), 3));
  }

  const double neck_len = r.range(0.35, 0.6), neck_r = r.range(0.1, 0.15);
  const double neck_el = r.range(30, 65) * deg, yaw = r.range(-20, 20) * deg;
  const Vec3 neck_a(0.4 * L, 0, zc + 0.3 * rz);
  const Vec3 neck_b = neck_a + neck_len * direction(yaw, neck_el);
  m.primitives.push_back(capsule(neck_a, neck_b, 1.2 * neck_r, 0.85 * neck_r, 1));

  const Vec3 head_radii(r.range(0.22, 0.32), r.range(0.12, 0.17), r.range(0.13, 0.18));
  const Vec3 facing = direction(yaw + r.range(-10, 10) * deg, r.range(-35, 5) * deg);
  m.primitives.push_back(
      ellipsoid(neck_b + 0.55 * head_radii.x() * facing, head_radii, frame_facing(facing), 2));

  const double tail_len = r.range(0.45, 0.9), tail_r = r.range(0.06, 0.09);
  double el = r.range(-50, 15) * deg;
  double az = std::numbers::pi + r.range(-20, 20) * deg;
  const double curl = r.range(-20, 20) * deg;
  Vec3 p(-0.47 * L, 0, zc + 0.2 * rz);
  constexpr int tail_segments = 3;
  for (int s = 0; s < tail_segments; ++s) {
    const double t0 = double(s) / tail_segments, t1 = double(s + 1) / tail_segments;
    const double r0 = std::max(tail_r * (1 - 0.5 * t0), 1.6 * h);
    const double r1 = std::max(tail_r * (1 - 0.5 * t1), 1.6 * h);
    const Vec3 q = p + tail_len / tail_segments * direction(az, el);
    m.primitives.push_back(capsule(p, q, r0, r1, 4));
    p = q;
    el += curl;
  }
  return m;
}

// Humanoid, x forward, z up, y left. Parts: 0 torso, 1 head, 2 arm, 3 leg.
PartModel draw_humanoid(Random& r, double h) {
  PartModel m;
  m.blend = 0.04;
  const double rx = r.range(0.14, 0.2), ry = r.range(0.24, 0.32), rz = r.range(0.33, 0.42);
  const double zt = 1.2;
  m.primitives.push_back(ellipsoid({0, 0, zt}, {rx, ry, rz}, Eigen::Matrix3d::Identity(), 0));
  const Vec3 pelvis(0, 0, zt - 0.8 * rz);
  m.primitives.push_back(
      ellipsoid(pelvis, {0.95 * rx, 0.85 * ry, 0.45 * rz}, Eigen::Matrix3d::Identity(), 0));

  const double thigh = r.range(0.4, 0.5), shin = r.range(0.38, 0.48), leg_r = r.range(0.07, 0.1);
  const double foot_len = r.range(0.14, 0.2);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;
    const Vec3 hip = pelvis + Vec3(0, side * 0.45 * ry, -0.1 * rz);
    const double flex = r.range(-25, 30) * deg, abduct = r.range(3, 12) * deg;
    const double knee = r.range(0, 45) * deg;
    const Vec3 d1 =
        Vec3(std::sin(flex), side * std::sin(abduct), -std::cos(flex)).normalized();
    const Vec3 d2 = bend(d1, -Vec3::UnitX(), knee);
    const Vec3 knee_p = hip + thigh * d1, ankle = knee_p + shin * d2;
    m.primitives.push_back(capsule(hip, knee_p, 1.2 * leg_r, 0.8 * leg_r, 3));
    m.primitives.push_back(capsule(knee_p, ankle, 0.8 * leg_r, 0.6 * leg_r, 3));
    const Vec3 toe = ankle + foot_len * bend(Vec3::UnitX(), -d2, 15 * deg);
    m.primitives.push_back(
        capsule(ankle, toe, std::max(0.6 * leg_r, 1.6 * h), std::max(0.45 * leg_r, 1.6 * h), 3));
  }

  const double upper = r.range(0.27, 0.34), fore = r.range(0.24, 0.3), arm_r = r.range(0.05, 0.07);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;
    const Vec3 shoulder(0, side * 0.85 * ry, zt + 0.6 * rz);
    const double abduct = r.range(20, 80) * deg, flex = r.range(-30, 40) * deg;
    const double elbow = r.range(0, 70) * deg;
    const Vec3 d1 = Vec3(std::sin(flex) * std::cos(abduct), side * std::sin(abduct),
                         -std::cos(flex) * std::cos(abduct))
                        .normalized();
    const Vec3 d2 = bend(d1, Vec3::UnitX(), elbow);
    const Vec3 elbow_p = shoulder + upper * d1, wrist = elbow_p + fore * d2;
    const double wrist_r = std::max(0.75 * arm_r, 1.6 * h);
    m.primitives.push_back(capsule(shoulder, elbow_p, 1.1 * arm_r, 0.85 * arm_r, 2));
    m.primitives.push_back(capsule(elbow_p, wrist, 0.85 * arm_r, wrist_r, 2));
    m.primitives.push_back(ellipsoid(wrist + 0.9 * arm_r * d2,
                                     Vec3(1.5 * arm_r, 0.8 * arm_r, 1.2 * arm_r).cwiseMax(1.6 * h),
                                     frame_facing(d2), 2));
  }

  const double neck_r = r.range(0.055, 0.075);
  const Vec3 neck_a(0, 0, zt + 0.85 * rz), neck_b(0, 0, zt + rz + 0.08);
  m.primitives.push_back(capsule(neck_a, neck_b, neck_r, neck_r, 1));
  const Vec3 head_radii(r.range(0.11, 0.14), r.range(0.1, 0.13), r.range(0.13, 0.16));
  const Vec3 facing = direction(r.range(-25, 25) * deg, r.range(-20, 15) * deg);
  Eigen::Matrix3d frame = frame_facing(facing);
  m.primitives.push_back(
      ellipsoid(neck_b + Vec3(0, 0, 0.8 * head_radii.z()), head_radii, frame, 1));
  return m;
}

// Octopus, z up. Parts: 0 body (mantle), 1 tentacle.
PartModel draw_octopus(Random& r, double h) {
  PartModel m;
  m.blend = 0.06;
  const double rxy = r.range(0.3, 0.4);
  const Vec3 mantle_radii(rxy * r.range(0.9, 1.1), rxy, r.range(0.4, 0.55));
  const Vec3 mantle_centre(0, 0, 0.55);
  const Vec3 tilt = direction(r.range(0, 360) * deg, (90 - r.range(0, 20)) * deg);
  Eigen::Matrix3d frame;  // third axis along the tilted up direction
  {
    const Eigen::Matrix3d f = frame_facing(tilt);
    frame.col(0) = f.col(1);
    frame.col(1) = f.col(2);
    frame.col(2) = f.col(0);
    if (frame.determinant() < 0) frame.col(1) = -frame.col(1);
  }
  m.primitives.push_back(ellipsoid(mantle_centre, mantle_radii, frame, 0));

  const double length = r.range(0.9, 1.4), tent_r = r.range(0.09, 0.12);
  const double phase = r.range(0, 45) * deg;
  constexpr int tentacles = 8, segments = 5;
  for (int k = 0; k < tentacles; ++k) {
    double az = phase + 2 * std::numbers::pi * k / tentacles + r.range(-8, 8) * deg;
    double el = r.range(-60, -30) * deg;
    const double curl = r.range(5, 25) * deg, drift = r.range(-4, 4) * deg;
    Vec3 p(0.22 * std::cos(az), 0.22 * std::sin(az), 0.25);
    for (int s = 0; s < segments; ++s) {
      const double t0 = double(s) / segments, t1 = double(s + 1) / segments;
      const Vec3 q = p + length / segments * direction(az, el);
      m.primitives.push_back(capsule(p, q, std::max(tent_r * (1 - 0.5 * t0), 1.6 * h),
                                     std::max(tent_r * (1 - 0.5 * t1), 1.6 * h), 1));
      p = q;
      el += curl;
      az += drift;
    }
  }
  return m;
}

double default_cell_size(SynthFamily family) {
  switch (family) {
    case SynthFamily::quadruped: return 0.05;
    case SynthFamily::humanoid: return 0.035;
    case SynthFamily::octopus: return 0.053;
  }
  return 0.03;
}

PartModel draw(SynthFamily family, Random& r, double h) {
  switch (family) {
    case SynthFamily::quadruped: return draw_quadruped(r, h);
    case SynthFamily::humanoid: return draw_humanoid(r, h);
    case SynthFamily::octopus: return draw_octopus(r, h);
  }
  throw InvalidInput("synth_family: unknown family");
}

std::string member_name(SynthFamily family, int index, int count) {
  std::string digits = std::to_string(index);
  const size_t width = std::max<size_t>(2, std::to_string(count - 1).size());
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return std::string(to_string(family)) + "_" + digits;
}

SynthShape make_member(const SynthFamilyParams& params, int index, double h) {
  const std::uint64_t stream = synth_detail::splitmix64(
      synth_detail::splitmix64(synth_detail::splitmix64(params.seed) +
                               static_cast<std::uint64_t>(params.family)) +
      static_cast<std::uint64_t>(index));
  Random rng(stream, params.variation);
  SynthShape shape;
  shape.name = member_name(params.family, index, params.count);
  shape.part_names = synth_part_names(params.family);
  const int parts = static_cast<int>(shape.part_names.size());
  for (int attempt = 0; attempt < params.max_attempts; ++attempt) {
    const PartModel model = draw(params.family, rng, h);
    Mesh mesh = polygonize([&model](const Vec3& p) { return model(p); }, model.bounds(),
                           {.cell_size = h});
    if (mesh.F.rows() == 0 || component_count(mesh) != 1 || euler_characteristic(mesh) != 2)
      continue;
    mesh = synth_detail::smooth_on_surface(mesh, model, params.smoothing_iterations, h);
    const MatX3d centroids = face_centroids(mesh);
    Eigen::VectorXi label(mesh.F.rows());
    std::vector<bool> seen(static_cast<size_t>(parts), false);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      label(f) = model.part_at(centroids.row(f).transpose());
      seen[static_cast<size_t>(label(f))] = true;
    }
    if (std::find(seen.begin(), seen.end(), false) != seen.end()) continue;
    // Built z up; written y up (x forward, z right), the Princeton benchmark's convention, which
    // the axis-based descriptors (geodesic distance to the base) default to. A proper rotation
    // about x: orientation and labels are unchanged.
    const MatX3d z_up = mesh.V;
    mesh.V.col(1) = z_up.col(2);
    mesh.V.col(2) = -z_up.col(1);
    shape.mesh = std::move(mesh);
    shape.face_label = std::move(label);
    return shape;
  }
  throw SolverError(shape.name + ": no closed genus-0 surface with every part in " +
                    std::to_string(params.max_attempts) + " draws");
}

}  // namespace

std::string_view to_string(SynthFamily family) {
  switch (family) {
    case SynthFamily::quadruped: return "quadruped";
    case SynthFamily::humanoid: return "humanoid";
    case SynthFamily::octopus: return "octopus";
  }
  return "unknown";
}

std::optional<SynthFamily> synth_family_from_string(std::string_view name) {
  for (SynthFamily family : synth_families)
    if (to_string(family) == name) return family;
  return std::nullopt;
}

std::vector<std::string> synth_part_names(SynthFamily family) {
  switch (family) {
    case SynthFamily::quadruped: return {"torso", "neck", "head", "leg", "tail"};
    case SynthFamily::humanoid: return {"torso", "head", "arm", "leg"};
    case SynthFamily::octopus: return {"body", "tentacle"};
  }
  return {};
}

std::vector<SynthShape> synth_family(const SynthFamilyParams& params) {
  if (params.count < 1 || params.count > 1000)
    throw InvalidInput("synth_family: count must be in [1, 1000], got " +
                       std::to_string(params.count));
  if (!(params.variation >= 0 && params.variation <= 1.5))
    throw InvalidInput("synth_family: variation must be in [0, 1.5]");
  if (!(params.cell_size >= 0) || (params.cell_size > 0 && (params.cell_size < 0.01 ||
                                                            params.cell_size > 0.08)))
    throw InvalidInput("synth_family: cell_size must be 0 (default) or in [0.01, 0.08]");
  if (params.max_attempts < 1) throw InvalidInput("synth_family: max_attempts must be >= 1");
  if (params.smoothing_iterations < 0)
    throw InvalidInput("synth_family: smoothing_iterations must be >= 0");
  if (!synth_family_from_string(to_string(params.family)))
    throw InvalidInput("synth_family: unknown family");
  const double h = params.cell_size > 0 ? params.cell_size : default_cell_size(params.family);
  std::vector<SynthShape> shapes(static_cast<size_t>(params.count));
  cosk::parallel_for(0, params.count, [&](int i) {
    shapes[static_cast<size_t>(i)] = make_member(params, i, h);
  });
  return shapes;
}

}  // namespace cosk
