#include <cosk/report/render_shape_images.h>

#include <cosk/core/errors.h>
#include <cosk/io/write_image.h>

namespace cosk {

ShapeImages render_shape_images(const ShapeOutcome& shape, const ShapeImageParams& params) {
  if (!shape.mesh) throw InvalidInput(shape.name + ": no mesh to render (meshes were not kept)");
  const Mesh& mesh = *shape.mesh;
  const Eigen::VectorXi* labels = shape.segmentation ? &shape.segmentation->face_label : nullptr;
  if (labels && labels->size() != mesh.F.rows())
    throw InvalidInput(shape.name + ": " + std::to_string(labels->size()) + " face labels for " +
                       std::to_string(mesh.F.rows()) + " faces");
  ShapeImages out{shape.name, {}};
  for (ViewDirection view : params.views) {
    if (view == ViewDirection::best_axis) view = best_axis_view(mesh);
    const RenderParams rp{.width = params.size,
                          .height = params.size,
                          .view = view,
                          .mesh_opacity = params.mesh_opacity};
    ShapeView v{view, {}, {}};
    v.skeleton_png = encode_png(
        render_mesh(mesh, {.face_labels = labels, .skeleton = shape.skeleton.get()}, rp));
    if (shape.coskeleton)
      v.coskeleton_png = encode_png(render_mesh(mesh,
                                                {.face_labels = labels,
                                                 .skeleton = &shape.coskeleton->skeleton,
                                                 .edge_labels = &shape.coskeleton->edge_label},
                                                rp));
    out.views.push_back(std::move(v));
  }
  return out;
}

}  // namespace cosk
