#pragma once
/// \file
/// The pictures of one shape for the report (paper Figs. 2 and 9): its mesh coloured by
/// co-segmentation label with the initial skeleton, and with the labelled co-skeleton, from a
/// few view directions. Small PNGs, so they can be kept while the mesh is dropped.

#include <cosk/pipeline/family_result.h>
#include <cosk/report/render_mesh.h>

#include <string>
#include <vector>

namespace cosk {

/// One view direction of a shape: two PNG images (encoded bytes).
struct ShapeView {
  ViewDirection view = ViewDirection::front;  ///< direction of both images (best_axis resolved)
  std::string skeleton_png;    ///< segmentation colours + initial skeleton (dark grey)
  std::string coskeleton_png;  ///< segmentation colours + co-skeleton (edge label colours)
};

/// The report pictures of one shape.
struct ShapeImages {
  std::string name;              ///< shape name (file stem)
  std::vector<ShapeView> views;  ///< one per requested view direction, in order
};

struct ShapeImageParams {
  std::vector<ViewDirection> views{ViewDirection::best_axis,
                                   ViewDirection::three_quarter};  ///< view directions
  int size = 240;              ///< square image side, pixels
  double mesh_opacity = 0.6;   ///< face colours blended towards white so skeletons stand out
};

/// Renders `shape` (needs its mesh; the segmentation and skeletons when present: a missing
/// segmentation gives a grey mesh, a missing skeleton no overlay).
/// \throws InvalidInput naming the shape when it has no mesh or the sizes disagree.
ShapeImages render_shape_images(const ShapeOutcome& shape, const ShapeImageParams& params = {});

}  // namespace cosk
