#pragma once
/// \file
/// A small deterministic software rasteriser for looking at results: orthographic view, z-buffer,
/// flat Lambert shading, per-face label colours (`label_color`) and an optional skeleton overlay.

#include <cosk/core/types.h>

#include <array>
#include <cstdint>
#include <string>

namespace cosk {

/// Orthographic view directions. Up is +y except for `top` (up is -z).
enum class ViewDirection {
  front,          ///< camera on +z looking towards -z
  side,           ///< camera on +x looking towards -x
  top,            ///< camera on +y looking down
  three_quarter,  ///< camera on (+1, +0.6, +1) looking at the centre
  best_axis,      ///< front, side or top: the one showing the largest bounding-box face of the
                  ///< mesh (Princeton shapes are not consistently upright)
};

/// `front`, `side` or `top`, whichever projects the axis-aligned bounding box of `mesh` to the
/// largest area (ties: in that order). An empty mesh gives `front`.
ViewDirection best_axis_view(const Mesh& mesh);

/// Parses "front", "side", "top", "three-quarter" (or "three_quarter", "34"), "auto" (best_axis).
/// \throws InvalidInput on anything else.
ViewDirection parse_view_direction(const std::string& name);

/// The name `parse_view_direction` accepts for `view`.
std::string view_direction_name(ViewDirection view);

/// What to draw besides the grey mesh; every pointer may be null (non-owning, read only).
struct RenderLayers {
  const Eigen::VectorXi* face_labels = nullptr;  ///< `#F` label per face (colour via
                                                 ///< `label_color`; < 0: grey); null: all grey
  const Skeleton* skeleton = nullptr;            ///< nodes + edges overlaid (only those are used)
  const Eigen::VectorXi* edge_labels = nullptr;  ///< `#E` label per skeleton edge; null: dark grey
};

struct RenderParams {
  int width = 320;                          ///< image width, pixels
  int height = 320;                         ///< image height, pixels
  ViewDirection view = ViewDirection::front;  ///< orthographic view direction
  double margin = 0.06;                     ///< empty border, fraction of the image side
  double ambient = 0.35;                    ///< shading floor in [0, 1] (1: no shading)
  double mesh_opacity = 1.0;                ///< in (0, 1]: < 1 blends face colours towards the
                                            ///< background (lets an overlay stand out)
  bool skeleton_on_top = true;              ///< true: overlay always visible; false: depth-tested
                                            ///< against the mesh
  double line_width = 3.0;                  ///< skeleton edge width, pixels (plus a 1 px outline)
  double node_radius = 2.5;                 ///< skeleton node disc radius, pixels (0: no nodes)
  std::array<std::uint8_t, 3> background{255, 255, 255};  ///< background colour, RGB
};

/// Renders `mesh` (with `layers`) into an RGB image. The view is fitted to the bounding box of
/// the mesh and the skeleton nodes, aspect kept. A face's colour is its label colour times
/// `ambient + (1 - ambient) |n . l|` with a head light (so unoriented meshes shade too). The
/// skeleton is drawn as thick lines with a dark outline and node discs; labelled edges take a
/// darker shade of their label colour, unlabelled ones dark grey.
/// Deterministic: the same bytes at any thread count (rows are rendered in independent bands).
/// \param mesh `#V x 3` vertices, `#F x 3` triangles (any orientation; may be empty)
/// \returns `params.height x params.width` pixels.
/// \throws InvalidInput when the image size is not in [1, 8192], labels have the wrong size,
///         skeleton edges index missing nodes, or a coordinate is not finite.
Image render_mesh(const Mesh& mesh, const RenderLayers& layers, const RenderParams& params = {});

/// `render_mesh` of the grey mesh alone.
Image render_mesh(const Mesh& mesh, const RenderParams& params = {});

}  // namespace cosk
