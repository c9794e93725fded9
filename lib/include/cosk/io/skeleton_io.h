#pragma once
/// \file
/// Reading and writing skeletons with their mesh correspondence.
///
/// PLY (ascii): `element vertex N` with `property double x y z`, `element edge E` with
/// `property int vertex1`, `property int vertex2` and optionally `property int label`. The
/// correspondence travels beside it in `<stem>.corr` (ascii: `#V`, then one node index per
/// mesh vertex; optionally `#F` and one edge per face) or in the JSON format.
/// JSON: {"nodes": [[x,y,z],...], "edges": [[a,b],...], "vertex_to_node": [...],
///        "face_to_edge": [...], "edge_labels": [...] (optional)}.

#include <cosk/core/types.h>

#include <filesystem>

namespace cosk {

/// Writes `skeleton` as an ascii PLY (nodes and edges, plus a per-edge `label` when
/// `edge_labels` is given, `#E`). \throws IoError when the file cannot be written,
/// InvalidInput when `edge_labels` has the wrong size.
void write_skeleton_ply(const std::filesystem::path& path, const Skeleton& skeleton,
                        const Eigen::VectorXi* edge_labels = nullptr);

/// Writes `skeleton` as JSON: nodes, edges, vertex_to_node, face_to_edge (and edge_labels when
/// given, `#E`). \throws IoError, InvalidInput as `write_skeleton_ply`.
void write_skeleton_json(const std::filesystem::path& path, const Skeleton& skeleton,
                         const Eigen::VectorXi* edge_labels = nullptr);

/// Writes the correspondence file `<stem>.corr` read by `read_skeleton` beside a PLY:
/// vertex_to_node and, when present, face_to_edge. \throws IoError.
void write_skeleton_corr(const std::filesystem::path& path, const Skeleton& skeleton);

/// Writes `skeleton` in the Starlab/CGAL `.cg` polyline format: a `# D:3 NV:n NE:m` header,
/// `v x y z` per node, `e i j` per edge (1-based node indices). Nodes and edges only.
/// \throws IoError when the file cannot be written.
void write_skeleton_cg(const std::filesystem::path& path, const Skeleton& skeleton);

/// Nodes and edges of a skeleton file, with its per-edge labels when it has them.
struct SkeletonGraph {
  MatX3d nodes;                 ///< `#N x 3`
  MatX2i edges;                 ///< `#E x 2` node indices (0-based)
  Eigen::VectorXi edge_labels;  ///< `#E` (PLY `label` property, JSON "edge_labels"), or empty
};

/// Reads only the graph of a skeleton file (no correspondence needed): `.ply` (format above),
/// `.json` (format above, vertex_to_node optional) or `.cg`. Indices, counts and numbers are
/// checked as in `read_skeleton`. \throws IoError when the file cannot be opened, InvalidInput
/// (naming the file) when its content is malformed.
SkeletonGraph read_skeleton_graph(const std::filesystem::path& path);

/// Reads an external skeleton with its correspondence: a `.json` file (format above), or a
/// `.ply` file (format above) whose vertex_to_node comes from `<stem>.corr` or `<stem>.json`
/// beside it. Every count, index and number is checked: node indices of edges and of
/// vertex_to_node in range, no self-loop or repeated edge, finite coordinates; when
/// `expected_vertices` / `expected_faces` are >= 0 the correspondence must have those sizes.
/// `face_to_edge` is filled when the file has it (edge indices in range), else left empty.
/// \throws IoError when a file cannot be opened, InvalidInput (naming the file) when its
/// content is malformed.
Skeleton read_skeleton(const std::filesystem::path& path, int expected_vertices = -1,
                       int expected_faces = -1);

/// Reads a co-skeleton as `cosk run` writes it (`coskeleton.json`): `read_skeleton` with the same
/// checks, plus its per-edge labels. \throws as `read_skeleton`, and InvalidInput when the file
/// has no edge labels.
CoSkeleton read_coskeleton(const std::filesystem::path& path, int expected_vertices = -1,
                           int expected_faces = -1);

}  // namespace cosk
