#include <cosk/descriptors/compute_sdf.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>

#include "descriptors/detail/check_mesh.h"

#include <embree3/rtcore.h>
#include <oneapi/tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

namespace cosk {

namespace {

constexpr float no_hit = -1.0f;

/// Owns an Embree device and a scene holding one triangle geometry.
class EmbreeScene {
 public:
  EmbreeScene(const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>& V, const MatX3i& F,
              const std::string& name)
      : name_(name) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw SolverError(with_context(name_, "SDF: cannot create an Embree device"));
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        static_cast<size_t>(V.rows())));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
        static_cast<size_t>(F.rows())));
    if (!vertices || !indices) {
      rtcReleaseGeometry(geometry);
      fail("cannot allocate Embree buffers");
    }
    std::copy(V.data(), V.data() + V.size(), vertices);
    for (Eigen::Index i = 0; i < F.size(); ++i) indices[i] = static_cast<unsigned>(F.data()[i]);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) fail("Embree scene build failed");
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
  }
  RTCScene scene() const { return scene_; }

 private:
  [[noreturn]] void fail(const std::string& what) {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
    scene_ = nullptr;
    device_ = nullptr;
    throw SolverError(with_context(name_, "SDF: " + what));
  }
  std::string name_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

/// A ray direction in the face frame: `axis` weight (cosine to the cone axis) and the
/// coefficients on (-n, t1, t2).
struct ConeRay {
  double along = 1, t1 = 0, t2 = 0;  ///< direction = along * (-n) + t1 * tangent + t2 * bitangent
};

/// Fibonacci spiral on the spherical cap of half-angle `half`: uniform in solid angle, fixed.
std::vector<ConeRay> cone_pattern(int rays, double half) {
  std::vector<ConeRay> pattern(static_cast<size_t>(rays));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double cos_half = std::cos(half);
  for (int i = 0; i < rays; ++i) {
    const double c = 1.0 - (i + 0.5) / rays * (1.0 - cos_half);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double phi = golden * i;
    pattern[static_cast<size_t>(i)] = {c, s * std::cos(phi), s * std::sin(phi)};
  }
  return pattern;
}

/// CGAL-style robust mean: median, deviation around it, weighted mean of the lengths within one
/// deviation of the median. `hits` holds (length, weight) pairs; it is reordered.
double robust_mean(std::vector<std::pair<double, double>>& hits, bool reject_outliers) {
  if (!reject_outliers || hits.size() < 3) {
    double sum = 0, weight = 0;
    for (const auto& [d, w] : hits) sum += d * w, weight += w;
    return sum / weight;
  }
  std::sort(hits.begin(), hits.end());
  const size_t n = hits.size();
  const double median =
      n % 2 ? hits[n / 2].first : 0.5 * (hits[n / 2 - 1].first + hits[n / 2].first);
  double deviation = 0;
  for (const auto& h : hits) deviation += (h.first - median) * (h.first - median);
  deviation = std::sqrt(deviation / static_cast<double>(n));
  double sum = 0, weight = 0;
  for (const auto& [d, w] : hits)
    if (std::abs(d - median) <= deviation) sum += d * w, weight += w;
  return weight > 0 ? sum / weight : median;
}

/// Fills faces without a value (< 0) with the mean of their valued neighbours, round by round.
void fill_missing(Eigen::VectorXd& sdf, const std::vector<std::vector<int>>& adjacency,
                  const std::string& name) {
  std::vector<int> missing;
  for (Eigen::Index f = 0; f < sdf.size(); ++f)
    if (sdf(f) < 0) missing.push_back(static_cast<int>(f));
  if (missing.size() == static_cast<size_t>(sdf.size()))
    throw SolverError(with_context(
        name, "SDF: no ray reached the far side of the surface (is the mesh closed and "
              "oriented outwards?)"));
  while (!missing.empty()) {
    std::vector<int> still;
    std::vector<std::pair<int, double>> fills;
    for (int f : missing) {
      double sum = 0;
      int count = 0;
      for (int g : adjacency[static_cast<size_t>(f)])
        if (sdf(g) >= 0) sum += sdf(g), ++count;
      if (count > 0)
        fills.emplace_back(f, sum / count);
      else
        still.push_back(f);
    }
    if (fills.empty()) {
      // A component without any hit: give it the median of all valued faces.
      std::vector<double> valued;
      for (Eigen::Index f = 0; f < sdf.size(); ++f)
        if (sdf(f) >= 0) valued.push_back(sdf(f));
      std::nth_element(valued.begin(), valued.begin() + valued.size() / 2, valued.end());
      const double fallback = valued[valued.size() / 2];
      for (int f : still) sdf(f) = fallback;
      return;
    }
    for (const auto& [f, value] : fills) sdf(f) = value;
    missing.swap(still);
  }
}

/// One bilateral pass over `rings` rings of edge-adjacent faces (spatial Gaussian on centroid
/// distance, range Gaussian on value difference; CGAL's post-processing in spirit).
Eigen::VectorXd bilateral_smooth(const Eigen::VectorXd& sdf, const MatX3d& centroids,
                                 const std::vector<std::vector<int>>& adjacency, int rings) {
  Eigen::VectorXd out(sdf.size());
  cosk::parallel_for(
      oneapi::tbb::blocked_range<Eigen::Index>(0, sdf.size(), 256),
      [&](const oneapi::tbb::blocked_range<Eigen::Index>& range) {
        std::vector<int> window, frontier, next;
        std::vector<int> seen;
        for (Eigen::Index f = range.begin(); f != range.end(); ++f) {
          window.assign(1, static_cast<int>(f));
          frontier.assign(1, static_cast<int>(f));
          for (int r = 0; r < rings; ++r) {
            next.clear();
            for (int g : frontier)
              for (int h : adjacency[static_cast<size_t>(g)])
                if (std::find(window.begin(), window.end(), h) == window.end()) {
                  window.push_back(h);
                  next.push_back(h);
                }
            frontier.swap(next);
          }
          const Vec3 c = centroids.row(f).transpose();
          double spatial = 0, mean = 0;
          for (int g : window) {
            spatial = std::max(spatial, (centroids.row(g).transpose() - c).norm());
            mean += sdf(g);
          }
          mean /= static_cast<double>(window.size());
          double var = 0;
          for (int g : window) var += (sdf(g) - mean) * (sdf(g) - mean);
          const double sigma_s = std::max(spatial / 2.0, 1e-300);
          const double sigma_r = std::max(std::sqrt(var / static_cast<double>(window.size())),
                                          1e-12 * std::abs(mean) + 1e-300);
          double sum = 0, weight = 0;
          for (int g : window) {
            const double ds = (centroids.row(g).transpose() - c).norm();
            const double dr = sdf(g) - sdf(f);
            const double w = std::exp(-ds * ds / (2 * sigma_s * sigma_s) -
                                      dr * dr / (2 * sigma_r * sigma_r));
            sum += w * sdf(g);
            weight += w;
          }
          out(f) = sum / weight;
        }
      });
  return out;
}

}  // namespace

Eigen::VectorXd compute_sdf(const Mesh& mesh, const SdfParams& params) {
  detail::check_descriptor_input(mesh, params.name, "SDF");
  if (params.rays < 1 || params.rays > 4096)
    throw InvalidInput(with_context(params.name, "SDF: rays must be in [1, 4096]"));
  if (!(params.cone_angle > 0 && params.cone_angle < 180))
    throw InvalidInput(with_context(params.name, "SDF: cone_angle must be in (0, 180) degrees"));
  if (!(params.offset >= 0 && params.offset < 0.1))
    throw InvalidInput(with_context(params.name, "SDF: offset must be in [0, 0.1)"));
  if (params.smoothing_rings < 0 || params.smoothing_rings > 16)
    throw InvalidInput(with_context(params.name, "SDF: smoothing_rings must be in [0, 16]"));

  // Embree works in float: centre and scale the mesh to a unit bounding-box diagonal first, so
  // precision does not depend on where the mesh sits or how large it is.
  const Eigen::AlignedBox3d box = bounding_box(mesh);
  const double diagonal = box.diagonal().norm();
  if (!(diagonal > 0))
    throw InvalidInput(with_context(params.name, "SDF: all vertices coincide"));
  const Eigen::RowVector3d centre = box.center().transpose();
  MatX3d unit(mesh.V.rows(), 3);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) unit.row(v) = (mesh.V.row(v) - centre) / diagonal;
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> unit_f = unit.cast<float>();
  const EmbreeScene embree(unit_f, mesh.F, params.name);

  const Mesh unit_mesh{unit, mesh.F};
  const MatX3d normals = face_normals(unit_mesh);
  const MatX3d centroids = face_centroids(unit_mesh);
  const std::vector<ConeRay> pattern =
      cone_pattern(params.rays, 0.5 * params.cone_angle * std::numbers::pi / 180.0);

  Eigen::VectorXd sdf(mesh.F.rows());
  cosk::parallel_for(
      oneapi::tbb::blocked_range<Eigen::Index>(0, mesh.F.rows(), 64),
      [&](const oneapi::tbb::blocked_range<Eigen::Index>& range) {
        std::vector<std::pair<double, double>> hits;
        hits.reserve(pattern.size());
        RTCIntersectContext context;
        for (Eigen::Index f = range.begin(); f != range.end(); ++f) {
          const Vec3 n = normals.row(f).transpose();
          if (n.squaredNorm() == 0) {
            sdf(f) = no_hit;
            continue;
          }
          const Vec3 edge = (unit.row(mesh.F(f, 1)) - unit.row(mesh.F(f, 0))).transpose();
          const Vec3 tangent = (edge - edge.dot(n) * n).normalized();
          const Vec3 bitangent = n.cross(tangent);
          const Vec3 origin = centroids.row(f).transpose() - params.offset * n;
          hits.clear();
          for (const ConeRay& cone : pattern) {
            const Vec3 dir = -cone.along * n + cone.t1 * tangent + cone.t2 * bitangent;
            RTCRayHit rh{};
            rh.ray.org_x = static_cast<float>(origin.x());
            rh.ray.org_y = static_cast<float>(origin.y());
            rh.ray.org_z = static_cast<float>(origin.z());
            rh.ray.dir_x = static_cast<float>(dir.x());
            rh.ray.dir_y = static_cast<float>(dir.y());
            rh.ray.dir_z = static_cast<float>(dir.z());
            rh.ray.tnear = 0.0f;
            rh.ray.tfar = std::numeric_limits<float>::infinity();
            rh.ray.mask = ~0u;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcInitIntersectContext(&context);
            rtcIntersect1(embree.scene(), &context, &rh);
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
            const auto g = static_cast<Eigen::Index>(rh.hit.primID);
            if (g == f) continue;
            // The far side: the hit face must look away from the ray's origin.
            if (dir.dot(normals.row(g).transpose()) <= 0) continue;
            hits.emplace_back(static_cast<double>(rh.ray.tfar), cone.along);
          }
          sdf(f) = hits.empty() ? no_hit : robust_mean(hits, params.reject_outliers);
        }
      });

  const std::vector<std::vector<int>> adjacency = face_adjacency(mesh);
  fill_missing(sdf, adjacency, params.name);
  if (params.smoothing_rings > 0)
    sdf = bilateral_smooth(sdf, centroids, adjacency, params.smoothing_rings);
  return sdf * diagonal;
}

}  // namespace cosk
