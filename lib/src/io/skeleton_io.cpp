#include <cosk/io/skeleton_io.h>

#include <cosk/core/errors.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cosk {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr long long max_count = 100'000'000;  // no skeleton or mesh file is larger than this

std::string label_of(const fs::path& path) { return path.string(); }

void check_labels(const fs::path& path, const Skeleton& s, const Eigen::VectorXi* labels) {
  if (labels && labels->size() != s.edges.rows())
    throw InvalidInput(with_context(label_of(path), "edge labels: " +
                                                        std::to_string(labels->size()) +
                                                        " values for " +
                                                        std::to_string(s.edges.rows()) + " edges"));
}

std::ofstream open_out(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw IoError(with_context(label_of(path), "cannot open for writing"));
  out << std::setprecision(17);
  return out;
}

void finish(std::ofstream& out, const fs::path& path) {
  out.flush();
  if (!out) throw IoError(with_context(label_of(path), "write failed"));
}

/// Checks a skeleton assembled from a file; `what` names the file.
void validate(const std::string& what, const Skeleton& s, int expected_v, int expected_f) {
  const auto n = s.nodes.rows();
  if (n < 1) throw InvalidInput(with_context(what, "skeleton has no nodes"));
  if (!s.nodes.allFinite()) throw InvalidInput(with_context(what, "non-finite node coordinates"));
  std::set<std::pair<int, int>> seen;
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    if (a < 0 || b < 0 || a >= n || b >= n)
      throw InvalidInput(with_context(what, "edge " + std::to_string(e) + " has node index out of range"));
    if (a == b) throw InvalidInput(with_context(what, "edge " + std::to_string(e) + " is a self-loop"));
    if (!seen.emplace(std::min(a, b), std::max(a, b)).second)
      throw InvalidInput(with_context(what, "edge " + std::to_string(e) + " is repeated"));
  }
  if (s.vertex_to_node.size() == 0)
    throw InvalidInput(with_context(what, "no vertex_to_node correspondence"));
  if (expected_v >= 0 && s.vertex_to_node.size() != expected_v)
    throw InvalidInput(with_context(what, "vertex_to_node has " + std::to_string(s.vertex_to_node.size()) +
                                              " entries, the mesh has " + std::to_string(expected_v) +
                                              " vertices"));
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v)
    if (s.vertex_to_node(v) < 0 || s.vertex_to_node(v) >= n)
      throw InvalidInput(with_context(what, "vertex_to_node[" + std::to_string(v) + "] out of range"));
  if (s.face_to_edge.size() > 0) {
    if (expected_f >= 0 && s.face_to_edge.size() != expected_f)
      throw InvalidInput(with_context(what, "face_to_edge has " + std::to_string(s.face_to_edge.size()) +
                                                " entries, the mesh has " + std::to_string(expected_f) +
                                                " faces"));
    for (Eigen::Index f = 0; f < s.face_to_edge.size(); ++f)
      if (s.face_to_edge(f) < 0 || s.face_to_edge(f) >= s.edges.rows())
        throw InvalidInput(with_context(what, "face_to_edge[" + std::to_string(f) + "] out of range"));
  }
}

// ---- JSON ------------------------------------------------------------------------------

template <class T>
T json_number(const json& j, const std::string& what, const char* field) {
  if (!j.is_number()) throw InvalidInput(with_context(what, std::string(field) + ": not a number"));
  if constexpr (std::is_integral_v<T>) {
    if (!j.is_number_integer())
      throw InvalidInput(with_context(what, std::string(field) + ": not an integer"));
    const long long v = j.get<long long>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      throw InvalidInput(with_context(what, std::string(field) + ": integer out of range"));
    return static_cast<T>(v);
  } else {
    return j.get<T>();
  }
}

Eigen::VectorXi json_ints(const json& j, const std::string& what, const char* field) {
  if (!j.is_array()) throw InvalidInput(with_context(what, std::string(field) + ": not an array"));
  Eigen::VectorXi v(static_cast<Eigen::Index>(j.size()));
  for (size_t i = 0; i < j.size(); ++i) v(static_cast<Eigen::Index>(i)) = json_number<int>(j[i], what, field);
  return v;
}

Skeleton skeleton_from_json(const json& j, const std::string& what, bool need_correspondence = true) {
  if (!j.is_object()) throw InvalidInput(with_context(what, "top level is not a JSON object"));
  for (const char* k : {"nodes", "edges", "vertex_to_node"})
    if (!j.contains(k) && (need_correspondence || std::string(k) != "vertex_to_node"))
      throw InvalidInput(with_context(what, std::string("missing \"") + k + "\""));
  Skeleton s;
  const json& nodes = j["nodes"];
  if (!nodes.is_array()) throw InvalidInput(with_context(what, "nodes: not an array"));
  s.nodes.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i].is_array() || nodes[i].size() != 3)
      throw InvalidInput(with_context(what, "nodes[" + std::to_string(i) + "]: expected [x, y, z]"));
    for (size_t c = 0; c < 3; ++c)
      s.nodes(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) =
          json_number<double>(nodes[i][c], what, "nodes");
  }
  const json& edges = j["edges"];
  if (!edges.is_array()) throw InvalidInput(with_context(what, "edges: not an array"));
  s.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    if (!edges[e].is_array() || edges[e].size() != 2)
      throw InvalidInput(with_context(what, "edges[" + std::to_string(e) + "]: expected [a, b]"));
    for (size_t c = 0; c < 2; ++c)
      s.edges(static_cast<Eigen::Index>(e), static_cast<Eigen::Index>(c)) =
          json_number<int>(edges[e][c], what, "edges");
  }
  if (j.contains("vertex_to_node")) s.vertex_to_node = json_ints(j["vertex_to_node"], what, "vertex_to_node");
  if (j.contains("face_to_edge")) s.face_to_edge = json_ints(j["face_to_edge"], what, "face_to_edge");
  return s;
}

json parse_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw IoError(with_context(label_of(path), "cannot open for reading"));
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InvalidInput(with_context(label_of(path), "not valid JSON"));
  return j;
}

// ---- PLY -------------------------------------------------------------------------------

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<std::string> props;  // scalar property names (lists are rejected)
};

bool is_scalar_type(const std::string& t) {
  static const std::set<std::string> types = {"char",  "uchar",  "short",  "ushort", "int",
                                              "uint",  "float",  "double", "int8",   "uint8",
                                              "int16", "uint16", "int32",  "uint32", "float32",
                                              "float64"};
  return types.count(t) > 0;
}

struct PlyData {
  MatX3d nodes;
  MatX2i edges;
  Eigen::VectorXi labels;  // per edge when the edge element has a `label` property, else empty
};

PlyData read_ply(const fs::path& path) {
  const std::string what = label_of(path);
  std::ifstream in(path);
  if (!in) throw IoError(with_context(what, "cannot open for reading"));
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply")
    throw InvalidInput(with_context(what, "not a PLY file (no 'ply' magic)"));
  std::vector<PlyElement> elements;
  bool ascii = false, ended = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      std::string f;
      ls >> f;
      if (f != "ascii") throw InvalidInput(with_context(what, "only ascii PLY skeletons are supported"));
      ascii = true;
    } else if (kw == "element") {
      PlyElement e;
      if (!(ls >> e.name >> e.count) || e.count < 0 || e.count > max_count)
        throw InvalidInput(with_context(what, "bad element line: " + line));
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) throw InvalidInput(with_context(what, "property before any element"));
      std::string type, name;
      ls >> type;
      if (type == "list") {
        if (elements.back().count > 0)
          throw InvalidInput(with_context(what, "list property in element '" + elements.back().name +
                                                    "' is not supported"));
        continue;
      }
      if (!is_scalar_type(type) || !(ls >> name))
        throw InvalidInput(with_context(what, "bad property line: " + line));
      elements.back().props.push_back(name);
    } else if (kw == "end_header") {
      ended = true;
      break;
    } else {
      throw InvalidInput(with_context(what, "unknown header line: " + line));
    }
  }
  if (!ended) throw InvalidInput(with_context(what, "PLY header has no end_header"));
  if (!ascii) throw InvalidInput(with_context(what, "PLY header has no ascii format line"));

  PlyData d;
  bool have_vertex = false, have_edge = false;
  for (const PlyElement& e : elements) {
    auto index_of = [&](const std::string& p) {
      auto it = std::find(e.props.begin(), e.props.end(), p);
      return it == e.props.end() ? -1 : static_cast<int>(it - e.props.begin());
    };
    std::vector<double> row(e.props.size());
    auto read_row = [&](long long r) {
      for (double& x : row) {
        std::string tok;
        if (!(in >> tok))
          throw InvalidInput(with_context(what, "element '" + e.name + "': file ends at row " +
                                                    std::to_string(r) + " of " + std::to_string(e.count)));
        try {
          size_t used = 0;
          x = std::stod(tok, &used);
          if (used != tok.size()) throw std::invalid_argument(tok);
        } catch (const std::exception&) {
          throw InvalidInput(with_context(what, "element '" + e.name + "': bad number '" + tok + "'"));
        }
      }
    };
    if (e.name == "vertex") {
      const int ix = index_of("x"), iy = index_of("y"), iz = index_of("z");
      if (ix < 0 || iy < 0 || iz < 0) throw InvalidInput(with_context(what, "vertex element lacks x y z"));
      std::vector<Vec3> pts;
      pts.reserve(static_cast<size_t>(std::min<long long>(e.count, 1 << 20)));
      for (long long r = 0; r < e.count; ++r) {
        read_row(r);
        pts.emplace_back(row[static_cast<size_t>(ix)], row[static_cast<size_t>(iy)],
                         row[static_cast<size_t>(iz)]);
      }
      d.nodes.resize(static_cast<Eigen::Index>(pts.size()), 3);
      for (size_t i = 0; i < pts.size(); ++i) d.nodes.row(static_cast<Eigen::Index>(i)) = pts[i];
      have_vertex = true;
    } else if (e.name == "edge") {
      const int i1 = index_of("vertex1"), i2 = index_of("vertex2"), il = index_of("label");
      if (i1 < 0 || i2 < 0) throw InvalidInput(with_context(what, "edge element lacks vertex1 vertex2"));
      std::vector<int> labels;
      std::vector<std::array<int, 2>> es;
      es.reserve(static_cast<size_t>(std::min<long long>(e.count, 1 << 20)));
      for (long long r = 0; r < e.count; ++r) {
        read_row(r);
        std::array<int, 2> ab{};
        for (int c = 0; c < 2; ++c) {
          const double x = row[static_cast<size_t>(c == 0 ? i1 : i2)];
          if (x != std::floor(x) || std::abs(x) > 1e9)
            throw InvalidInput(with_context(what, "edge " + std::to_string(r) + ": non-integer vertex index"));
          ab[static_cast<size_t>(c)] = static_cast<int>(x);
        }
        es.push_back(ab);
        if (il >= 0) {
          const double x = row[static_cast<size_t>(il)];
          if (x != std::floor(x) || std::abs(x) > 1e9)
            throw InvalidInput(with_context(what, "edge " + std::to_string(r) + ": non-integer label"));
          labels.push_back(static_cast<int>(x));
        }
      }
      if (il >= 0) d.labels = Eigen::Map<Eigen::VectorXi>(labels.data(), static_cast<Eigen::Index>(labels.size()));
      d.edges.resize(static_cast<Eigen::Index>(es.size()), 2);
      for (size_t i = 0; i < es.size(); ++i)
        d.edges.row(static_cast<Eigen::Index>(i)) << es[i][0], es[i][1];
      have_edge = true;
    } else {
      for (long long r = 0; r < e.count; ++r) read_row(r);  // skip unknown elements
    }
  }
  if (!have_vertex) throw InvalidInput(with_context(what, "no vertex element"));
  if (!have_edge) d.edges.resize(0, 2);
  return d;
}

void read_corr(const fs::path& path, Skeleton& s) {
  const std::string what = label_of(path);
  std::ifstream in(path);
  if (!in) throw IoError(with_context(what, "cannot open for reading"));
  auto read_block = [&](Eigen::VectorXi& out, const char* name, bool optional) {
    long long n = 0;
    if (!(in >> n)) {
      if (optional && in.eof()) return;
      throw InvalidInput(with_context(what, std::string("missing ") + name + " count"));
    }
    if (n < 0 || n > max_count) throw InvalidInput(with_context(what, std::string("bad ") + name + " count"));
    std::vector<int> v;
    v.reserve(static_cast<size_t>(std::min<long long>(n, 1 << 20)));
    for (long long i = 0; i < n; ++i) {
      long long x = 0;
      if (!(in >> x))
        throw InvalidInput(with_context(what, std::string(name) + ": file ends at entry " + std::to_string(i)));
      if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
        throw InvalidInput(with_context(what, std::string(name) + ": index out of range"));
      v.push_back(static_cast<int>(x));
    }
    out = Eigen::Map<Eigen::VectorXi>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  read_block(s.vertex_to_node, "vertex_to_node", false);
  read_block(s.face_to_edge, "face_to_edge", true);
  std::string rest;
  if (in >> rest) throw InvalidInput(with_context(what, "unexpected trailing content '" + rest + "'"));
}

// Checks nodes and edges of a skeleton read without correspondence; `what` names the file.
void validate_graph(const std::string& what, const MatX3d& nodes, const MatX2i& edges) {
  Skeleton s;
  s.nodes = nodes;
  s.edges = edges;
  s.vertex_to_node = Eigen::VectorXi::Zero(1);  // the graph check only
  validate(what, s, -1, -1);
}

// Starlab/CGAL polyline skeleton: "# D:3 NV:n NE:m", then "v x y z" and "e i j" (1-based).
PlyData read_cg(const fs::path& path) {
  const std::string what = label_of(path);
  std::ifstream in(path);
  if (!in) throw IoError(with_context(what, "cannot open for reading"));
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 2>> edges;
  long long nv = -1, ne = -1;
  std::string line;
  long long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string kw;
    if (!(ls >> kw)) continue;
    const std::string at = "line " + std::to_string(line_no) + ": ";
    if (kw[0] == '#') {
      std::string tok;
      while (ls >> tok) {
        if (tok.rfind("NV:", 0) == 0) nv = std::atoll(tok.c_str() + 3);
        if (tok.rfind("NE:", 0) == 0) ne = std::atoll(tok.c_str() + 3);
      }
    } else if (kw == "v") {
      Vec3 p;
      if (!(ls >> p.x() >> p.y() >> p.z())) throw InvalidInput(with_context(what, at + "expected 'v x y z'"));
      if (nodes.size() >= static_cast<size_t>(max_count)) throw InvalidInput(with_context(what, "too many nodes"));
      nodes.push_back(p);
    } else if (kw == "e") {
      long long a = 0, b = 0;
      if (!(ls >> a >> b)) throw InvalidInput(with_context(what, at + "expected 'e i j'"));
      if (a < 1 || b < 1 || a > max_count || b > max_count)
        throw InvalidInput(with_context(what, at + "edge index out of range (1-based)"));
      if (edges.size() >= static_cast<size_t>(max_count)) throw InvalidInput(with_context(what, "too many edges"));
      edges.push_back({static_cast<int>(a - 1), static_cast<int>(b - 1)});
    } else {
      throw InvalidInput(with_context(what, at + "unknown record '" + kw + "'"));
    }
  }
  if (nv >= 0 && nv != static_cast<long long>(nodes.size()))
    throw InvalidInput(with_context(what, "header says NV:" + std::to_string(nv) + ", file has " +
                                              std::to_string(nodes.size()) + " vertices"));
  if (ne >= 0 && ne != static_cast<long long>(edges.size()))
    throw InvalidInput(with_context(what, "header says NE:" + std::to_string(ne) + ", file has " +
                                              std::to_string(edges.size()) + " edges"));
  PlyData d;
  d.nodes.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (size_t i = 0; i < nodes.size(); ++i) d.nodes.row(static_cast<Eigen::Index>(i)) = nodes[i];
  d.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t i = 0; i < edges.size(); ++i) d.edges.row(static_cast<Eigen::Index>(i)) << edges[i][0], edges[i][1];
  return d;
}

}  // namespace

void write_skeleton_cg(const fs::path& path, const Skeleton& s) {
  std::ofstream out = open_out(path);
  out << "# D:3 NV:" << s.nodes.rows() << " NE:" << s.edges.rows() << '\n';
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i)
    out << "v " << s.nodes(i, 0) << ' ' << s.nodes(i, 1) << ' ' << s.nodes(i, 2) << '\n';
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e)
    out << "e " << s.edges(e, 0) + 1 << ' ' << s.edges(e, 1) + 1 << '\n';
  finish(out, path);
}

SkeletonGraph read_skeleton_graph(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string what = label_of(path);
  SkeletonGraph g;
  if (ext == ".json") {
    const json j = parse_json_file(path);
    Skeleton s = skeleton_from_json(j, what, false);
    g.nodes = std::move(s.nodes);
    g.edges = std::move(s.edges);
    if (j.contains("edge_labels")) g.edge_labels = json_ints(j["edge_labels"], what, "edge_labels");
  } else if (ext == ".ply" || ext == ".cg") {
    PlyData d = ext == ".ply" ? read_ply(path) : read_cg(path);
    g.nodes = std::move(d.nodes);
    g.edges = std::move(d.edges);
    g.edge_labels = std::move(d.labels);
  } else {
    throw InvalidInput(with_context(what, "unknown skeleton format (expected .ply, .json or .cg)"));
  }
  validate_graph(what, g.nodes, g.edges);
  if (g.edge_labels.size() > 0 && g.edge_labels.size() != g.edges.rows())
    throw InvalidInput(with_context(what, "edge_labels: " + std::to_string(g.edge_labels.size()) +
                                              " values for " + std::to_string(g.edges.rows()) + " edges"));
  if (g.edge_labels.size() > 0 && g.edge_labels.minCoeff() < 0)
    throw InvalidInput(with_context(what, "negative edge label"));
  return g;
}

void write_skeleton_ply(const fs::path& path, const Skeleton& s, const Eigen::VectorXi* labels) {
  check_labels(path, s, labels);
  std::ofstream out = open_out(path);
  out << "ply\nformat ascii 1.0\ncomment cosk skeleton\n"
      << "element vertex " << s.nodes.rows() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element edge " << s.edges.rows() << "\nproperty int vertex1\nproperty int vertex2\n";
  if (labels) out << "property int label\n";
  out << "end_header\n";
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i)
    out << s.nodes(i, 0) << ' ' << s.nodes(i, 1) << ' ' << s.nodes(i, 2) << '\n';
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    out << s.edges(e, 0) << ' ' << s.edges(e, 1);
    if (labels) out << ' ' << (*labels)(e);
    out << '\n';
  }
  finish(out, path);
}

void write_skeleton_json(const fs::path& path, const Skeleton& s, const Eigen::VectorXi* labels) {
  check_labels(path, s, labels);
  json j;
  j["nodes"] = json::array();
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i) j["nodes"].push_back({s.nodes(i, 0), s.nodes(i, 1), s.nodes(i, 2)});
  j["edges"] = json::array();
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) j["edges"].push_back({s.edges(e, 0), s.edges(e, 1)});
  auto ints = [](const Eigen::VectorXi& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
    return a;
  };
  j["vertex_to_node"] = ints(s.vertex_to_node);
  j["face_to_edge"] = ints(s.face_to_edge);
  if (labels) j["edge_labels"] = ints(*labels);
  std::ofstream out = open_out(path);
  out << j.dump(1) << '\n';
  finish(out, path);
}

void write_skeleton_corr(const fs::path& path, const Skeleton& s) {
  std::ofstream out = open_out(path);
  out << s.vertex_to_node.size() << '\n';
  for (Eigen::Index i = 0; i < s.vertex_to_node.size(); ++i) out << s.vertex_to_node(i) << '\n';
  if (s.face_to_edge.size() > 0) {
    out << s.face_to_edge.size() << '\n';
    for (Eigen::Index i = 0; i < s.face_to_edge.size(); ++i) out << s.face_to_edge(i) << '\n';
  }
  finish(out, path);
}

Skeleton read_skeleton(const fs::path& path, int expected_vertices, int expected_faces) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  Skeleton s;
  if (ext == ".json") {
    s = skeleton_from_json(parse_json_file(path), label_of(path));
  } else if (ext == ".ply") {
    PlyData d = read_ply(path);
    s.nodes = std::move(d.nodes);
    s.edges = std::move(d.edges);
    fs::path corr = path, side_json = path;
    corr.replace_extension(".corr");
    side_json.replace_extension(".json");
    if (fs::exists(corr)) {
      read_corr(corr, s);
    } else if (fs::exists(side_json)) {
      const std::string what = label_of(side_json);
      const json j = parse_json_file(side_json);
      if (!j.is_object() || !j.contains("vertex_to_node"))
        throw InvalidInput(with_context(what, "missing \"vertex_to_node\""));
      s.vertex_to_node = json_ints(j["vertex_to_node"], what, "vertex_to_node");
      if (j.contains("face_to_edge")) s.face_to_edge = json_ints(j["face_to_edge"], what, "face_to_edge");
    } else {
      throw InvalidInput(with_context(label_of(path), "no correspondence: expected " +
                                                          corr.filename().string() + " or " +
                                                          side_json.filename().string() + " beside it"));
    }
  } else {
    throw InvalidInput(with_context(label_of(path), "unknown skeleton format (expected .ply or .json)"));
  }
  validate(label_of(path), s, expected_vertices, expected_faces);
  return s;
}

CoSkeleton read_coskeleton(const fs::path& path, int expected_vertices, int expected_faces) {
  CoSkeleton c;
  c.skeleton = read_skeleton(path, expected_vertices, expected_faces);
  c.edge_label = read_skeleton_graph(path).edge_labels;  // checked against the edges there
  if (c.edge_label.size() == 0) throw InvalidInput(path.string() + ": no edge_labels");
  return c;
}

}  // namespace cosk
