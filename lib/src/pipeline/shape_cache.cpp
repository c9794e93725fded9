#include <cosk/pipeline/shape_cache.h>

#include <cosk/core/errors.h>
#include <cosk/skeleton/skeleton_topology.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <system_error>
#include <thread>
#include <type_traits>

#include <unistd.h>

namespace fs = std::filesystem;

namespace cosk {
namespace {

constexpr std::uint32_t kFormatVersion = 2;  // 2: skeletons keep handles, nodes kept inside
constexpr std::array<char, 8> kMagic = {'C', 'O', 'S', 'K', 'C', 'A', 'C', 'H'};

// FNV-1a, 64 bit: stable across platforms and runs (std::hash is neither).
struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  }
};

// Every parameter of the per-shape stages, as "name=value;" text (doubles to 17 digits).
class ParamText {
 public:
  template <class T>
  ParamText& operator()(const char* name, const T& v) {
    out_ << name << '=';
    if constexpr (std::is_enum_v<T>) out_ << static_cast<long long>(v);
    else if constexpr (std::is_same_v<T, Vec3>) out_ << v.x() << ',' << v.y() << ',' << v.z();
    else out_ << v;
    out_ << ';';
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_ = [] {
    std::ostringstream o;
    o << std::setprecision(17);
    return o;
  }();
};

std::string per_shape_params(const PipelineParams& p) {
  // A new field in one of these structs must be added below (and kFormatVersion bumped when the
  // stored data change); the size checks make the compiler point here when a struct grows.
  static_assert(sizeof(ReadMeshParams) == 3 * sizeof(std::int64_t), "update per_shape_params");
  static_assert(sizeof(ResampleParams) == sizeof(int), "update per_shape_params");
  ParamText t;
  t("cache_tag", p.cache_tag)("method", p.method);
  t("read.max_faces", p.read.max_faces)("read.max_vertices", p.read.max_vertices)(
      "read.max_file_bytes", p.read.max_file_bytes);
  t("validate.max_faces", p.validate.max_faces)(
      "validate.merge", p.validate.merge_coincident_vertices)(
      "validate.largest", p.validate.keep_largest_component)(
      "validate.holes", p.validate.max_hole_edges);
  if (p.method == SkeletonMethod::mcf) {
    const McfParams& m = p.mcf;
    t("mcf.omega_h", m.omega_h)("mcf.omega_p", m.omega_p)("mcf.min_edge", m.min_edge_length)(
        "mcf.max_angle", m.max_triangle_angle)("mcf.area_variation", m.area_variation)(
        "mcf.iterations", m.max_iterations)("mcf.medial", m.medially_centred)(
        "mcf.separation", m.separation_angle)("mcf.max_cosine", m.max_cosine)(
        "mcf.degeneracy_delay", m.degeneracy_delay);
  } else {
    const ContractionParams& c = p.contraction;
    t("c.wl", c.laplacian_weight)("c.sl", c.laplacian_scale)("c.wl_max", c.max_laplacian_weight)(
        "c.wh", c.attraction_weight)("c.wh_max", c.max_attraction_weight)(
        "c.area_stop", c.area_ratio_stop)("c.iterations", c.max_iterations)(
        "c.cot_clamp", c.cotangent_clamp)("c.shape_w", c.shape_weight)(
        "c.sampling_w", c.sampling_weight)("c.densify", c.densify_nodes)(
        "c.refine", c.refine_embedding)("c.inside", c.keep_nodes_inside)(
        "c.spur", c.spur_ball_factor);
  }
  t("resample.target", p.resample.target_edges);
  const FaceDescriptorParams& d = p.descriptors;
  t("sdf.rays", d.sdf.rays)("sdf.cone", d.sdf.cone_angle)("sdf.offset", d.sdf.offset)(
      "sdf.outliers", d.sdf.reject_outliers)("sdf.rings", d.sdf.smoothing_rings);
  t("cf.clamp", d.cf.clamp_cotangent);
  t("sc.samples", d.sc.sample_count)("sc.dbins", d.sc.distance_bins)("sc.abins", d.sc.angle_bins)(
      "sc.rmin", d.sc.min_radius)("sc.rmax", d.sc.max_radius)("sc.unit", d.sc.radius_unit)(
      "sc.reduction", d.sc.reduction)("sc.time", d.sc.time_factor);
  t("agd.samples", d.agd.sample_count)("agd.time", d.agd.time_factor);
  t("gb.mode", d.gb.mode)("gb.axis", d.gb.axis)("gb.fraction", d.gb.base_fraction)("gb.contacts", d.gb.contact_band)(
      "gb.centres", d.gb.centre_sample_count)("gb.time", d.gb.time_factor);
  t("norm.lo", d.normalize.lower_percentile)("norm.hi", d.normalize.upper_percentile);
  t("hist.bins", p.histograms.bins)("hist.branch", p.histograms.branch_context);
  return t.str();
}

// --- entry format: magic, version, then little-endian-as-stored PODs and arrays ---------------

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class Matrix>
  void matrix(const Matrix& m) {
    pod<std::int64_t>(m.rows());
    pod<std::int64_t>(m.cols());
    for (Eigen::Index j = 0; j < m.cols(); ++j)  // column by column: independent of storage order
      for (Eigen::Index i = 0; i < m.rows(); ++i) pod(m(i, j));
  }

 private:
  std::ofstream& out_;
};

class Reader {
 public:
  Reader(std::ifstream& in, std::uintmax_t size) : in_(in), left_(size) {}
  template <class T>
  bool pod(T& v) {
    if (left_ < sizeof(T)) return false;
    left_ -= sizeof(T);
    return static_cast<bool>(in_.read(reinterpret_cast<char*>(&v), sizeof(T)));
  }
  // Never allocates more than the bytes left in the file can fill.
  template <class Matrix>
  bool matrix(Matrix& m, Eigen::Index fixed_cols = -1) {
    std::int64_t rows = 0, cols = 0;
    if (!pod(rows) || !pod(cols) || rows < 0 || cols < 0) return false;
    if (fixed_cols >= 0 && cols != fixed_cols) return false;
    using Scalar = typename Matrix::Scalar;
    if (cols > 0 && static_cast<std::uintmax_t>(rows) > left_ / sizeof(Scalar) / static_cast<std::uintmax_t>(cols))
      return false;
    m.resize(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i)
        if (!pod(m(i, j))) return false;
    return true;
  }
  bool at_end() const { return left_ == 0; }

 private:
  std::ifstream& in_;
  std::uintmax_t left_;
};

fs::path entry_path(const fs::path& dir, const std::string& key) { return dir / (key + ".coskcache"); }

bool consistent(const CachedShape& c) {
  const Skeleton& s = c.skeleton;
  const Eigen::Index nn = s.nodes.rows(), ne = s.edges.rows();
  if (c.faces < 0 || c.vertices < 0 || s.face_to_edge.size() != c.faces ||
      s.vertex_to_node.size() != c.vertices)
    return false;
  if (ne > 0 && (s.edges.minCoeff() < 0 || s.edges.maxCoeff() >= nn)) return false;
  if (c.faces > 0 && (s.face_to_edge.minCoeff() < 0 || s.face_to_edge.maxCoeff() >= ne)) return false;
  if (c.vertices > 0 && (s.vertex_to_node.minCoeff() < 0 || s.vertex_to_node.maxCoeff() >= nn))
    return false;
  if (c.input_face.size() > 0 && (c.input_face.minCoeff() < 0 || c.input_face.maxCoeff() >= c.faces))
    return false;
  const EdgeHistograms& h = c.histograms;
  return h.bins >= 1 && h.H.rows() == ne && h.H.cols() == descriptor_count * h.bins &&
         h.empty.size() == static_cast<size_t>(ne) && s.nodes.allFinite() && h.H.allFinite();
}

}  // namespace

std::string shape_cache_key(const fs::path& mesh_file, const PipelineParams& params) {
  std::ifstream in(mesh_file, std::ios::binary);
  if (!in) throw IoError(mesh_file.string() + ": cannot read (cache key)");
  Fnv1a hash;
  std::array<char, 1 << 16> buffer{};
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0)
    hash.add(buffer.data(), static_cast<size_t>(in.gcount()));
  const std::string text = per_shape_params(params);
  hash.add(text.data(), text.size());
  hash.add(&kFormatVersion, sizeof(kFormatVersion));
  std::ostringstream key;
  key << std::hex << std::setw(16) << std::setfill('0') << hash.h;
  return key.str();
}

std::optional<CachedShape> read_cached_shape(const fs::path& dir, const std::string& key) {
  const fs::path path = entry_path(dir, key);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  Reader r(in, size);
  std::array<char, 8> magic{};
  std::uint32_t version = 0;
  for (char& c : magic)
    if (!r.pod(c)) return std::nullopt;
  if (magic != kMagic || !r.pod(version) || version != kFormatVersion) return std::nullopt;
  CachedShape c;
  std::int32_t vertices = 0, faces = 0, bins = 0;
  Eigen::VectorXi empty;
  if (!r.pod(vertices) || !r.pod(faces) || !r.pod(bins) || !r.matrix(c.input_face, 1) ||
      !r.matrix(c.skeleton.nodes, 3) || !r.matrix(c.skeleton.edges, 2) ||
      !r.matrix(c.skeleton.vertex_to_node, 1) || !r.matrix(c.skeleton.face_to_edge, 1) ||
      !r.matrix(c.histograms.H) || !r.matrix(empty, 1) || !r.at_end())
    return std::nullopt;
  c.vertices = vertices;
  c.faces = faces;
  c.histograms.bins = bins;
  c.histograms.empty.assign(static_cast<size_t>(empty.size()), false);
  for (Eigen::Index e = 0; e < empty.size(); ++e) c.histograms.empty[static_cast<size_t>(e)] = empty(e) != 0;
  if (!consistent(c)) return std::nullopt;
  try {  // derived from the skeleton, not stored
    c.histograms.tip_distance = edge_tip_distance(c.skeleton);
    c.histograms.skeleton_cycles = skeleton_topology(c.skeleton).cycles;
  } catch (const InvalidInput&) {
    return std::nullopt;  // a self-loop: not an entry we wrote
  }
  return c;
}

void write_cached_shape(const fs::path& dir, const std::string& key, const ShapeOutcome& shape) {
  if (!shape.skeleton || !shape.histograms)
    throw InvalidInput(shape.name + ": no skeleton or histograms to cache");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path path = entry_path(dir, key);
  // unique per writer (process and thread): the same entry may be written by two runs at once
  std::ostringstream unique;
  unique << key << ".tmp." << ::getpid() << '.' << std::this_thread::get_id();
  const fs::path tmp = dir / unique.str();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(tmp.string() + ": cannot write cache entry");
    Writer w(out);
    for (char c : kMagic) w.pod(c);
    w.pod(kFormatVersion);
    w.pod(static_cast<std::int32_t>(shape.vertices));
    w.pod(static_cast<std::int32_t>(shape.faces));
    w.pod(static_cast<std::int32_t>(shape.histograms->bins));
    w.matrix(shape.input_face);
    w.matrix(shape.skeleton->nodes);
    w.matrix(shape.skeleton->edges);
    w.matrix(shape.skeleton->vertex_to_node);
    w.matrix(shape.skeleton->face_to_edge);
    w.matrix(shape.histograms->H);
    Eigen::VectorXi empty(static_cast<Eigen::Index>(shape.histograms->empty.size()));
    for (Eigen::Index e = 0; e < empty.size(); ++e) empty(e) = shape.histograms->empty[static_cast<size_t>(e)];
    w.matrix(empty);
    if (!out.flush()) throw IoError(tmp.string() + ": cannot write cache entry");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(path.string() + ": cannot store cache entry");
  }
}

std::string cache_key_or_empty(const fs::path& mesh_file, const PipelineParams& params) {
  if (params.cache_dir.empty()) return {};
  try {
    return shape_cache_key(mesh_file, params);
  } catch (const IoError&) {
    return {};
  }
}

bool store_in_cache(const fs::path& dir, const std::string& key, const ShapeOutcome& shape) {
  try {
    write_cached_shape(dir, key, shape);
    return true;
  } catch (const IoError&) {
    return false;
  }
}

void restore_cached_shape(ShapeOutcome& shape, CachedShape cached) {
  shape.vertices = cached.vertices;
  shape.faces = cached.faces;
  shape.input_face = std::move(cached.input_face);
  shape.skeleton = share(std::move(cached.skeleton));
  shape.histograms = share(std::move(cached.histograms));
}

}  // namespace cosk
