#pragma once
/// \file
/// The value types that flow between cosk's steps. Plain aggregates, returned by value and never
/// mutated once shared (`Shared<T>` on graph edges). Shapes of matrices are given as `#rows x cols`.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cosk {

/// An immutable value shared between pipeline stages.
template <class T>
using Shared = std::shared_ptr<const T>;

/// Wraps a value into a `Shared<T>`.
template <class T>
Shared<std::decay_t<T>> share(T&& value) {
  return std::make_shared<const std::decay_t<T>>(std::forward<T>(value));
}

using Vec3 = Eigen::Vector3d;
using MatX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatX2i = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// Index of a shape in a family: its position in the family's name-sorted order. Family results
/// are keyed and ordered by it, never by arrival.
using ShapeId = int;

/// A triangle mesh. After `validate_mesh` it is closed, 2-manifold, one component, consistently
/// oriented (outward normals), without degenerate or unused vertices.
struct Mesh {
  MatX3d V;  ///< `#V x 3` vertex positions
  MatX3i F;  ///< `#F x 3` vertex indices per triangle, counter-clockwise seen from outside
};

/// A curve skeleton with its correspondence to the mesh it was computed from.
struct Skeleton {
  MatX3d nodes;                  ///< `#N x 3` node positions
  MatX2i edges;                  ///< `#E x 2` node indices, each edge once, `edges(e,0) != edges(e,1)`
  Eigen::VectorXi vertex_to_node{};  ///< `#V` skeleton node of every mesh vertex
  Eigen::VectorXi face_to_edge{};    ///< `#F` skeleton edge of every face (the feature transform);
                                   ///< empty until `feature_transform` ran
};

/// The five per-face descriptors of the paper, each normalised to [0, 1] per shape.
enum class Descriptor : int { sdf = 0, cf = 1, sc = 2, agd = 3, gb = 4 };
inline constexpr int descriptor_count = 5;
inline constexpr std::array<const char*, descriptor_count> descriptor_names = {"sdf", "cf", "sc",
                                                                               "agd", "gb"};

/// Per-face descriptor values.
struct FaceDescriptors {
  Eigen::Matrix<double, Eigen::Dynamic, descriptor_count> values;  ///< `#F x 5`: sdf cf sc agd gb
};

/// Normalised, area-weighted histograms of every descriptor over the faces of every skeleton edge.
struct EdgeHistograms {
  int bins = 50;        ///< bins per descriptor
  Eigen::MatrixXd H;    ///< `#E x (5 * bins)`: row e, column `k * bins + b`; each block sums to 1
                        ///< (an edge without faces has all-zero rows and is flagged in `empty`)
  std::vector<bool> empty;  ///< `#E` true where the edge has no faces
  Eigen::VectorXd tip_distance{};  ///< `#E` `edge_tip_distance` of the skeleton, in [0, 1]
                                   ///< (empty when the histograms were made without a skeleton)
  int skeleton_cycles = -1;  ///< independent cycles of the skeleton (`SkeletonTopology::cycles`);
                             ///< -1: unknown (histograms made without a skeleton)
};

/// The family-wide result of affinity-aggregation spectral clustering.
struct FamilyClustering {
  std::array<double, descriptor_count> alpha{};  ///< weight of each descriptor's affinity
  Eigen::MatrixXd embedding;        ///< `#E_total x C` spectral embedding (rows in family order)
  std::vector<Eigen::VectorXi> edge_labels;  ///< per shape (ShapeId order): `#E_s` label in [0, C)
  int parts = 0;                    ///< C
  int iterations = 0;               ///< AASC iterations run
  bool parts_suggested = false;     ///< true when C came from the eigengap, not from the user
  bool tip_covariate = false;       ///< the refinement modelled each cluster's drift along the
                                    ///< tip distance (`RefineCovariate`)
};

/// A pruned skeleton whose every edge carries a family-consistent part label.
struct CoSkeleton {
  Skeleton skeleton;           ///< pruned skeleton; `face_to_edge` refers to its edges
  Eigen::VectorXi edge_label;  ///< `#E` part label in [0, C)
};

/// A labelling of a mesh's faces.
struct Segmentation {
  Eigen::VectorXi face_label;  ///< `#F` part label in [0, C)
};

/// An 8-bit RGB raster image, rows top to bottom, pixels left to right.
struct Image {
  int width = 0;                  ///< pixels
  int height = 0;                 ///< pixels
  std::vector<std::uint8_t> rgb;  ///< `height * width * 3` bytes, row-major, R G B per pixel
};

}  // namespace cosk
