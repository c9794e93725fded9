#include <cosk/skeleton/skeletonizer.h>

#include <cosk/core/errors.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>

namespace cosk {

SkeletonMethod parse_skeleton_method(const std::string& name) {
  if (name == "mcf") return SkeletonMethod::mcf;
  if (name == "contraction") return SkeletonMethod::contraction;
  throw InvalidInput("unknown skeleton method '" + name + "' (expected: mcf or contraction)");
}

Skeletonizer make_skeletonizer(SkeletonMethod method, const std::string& shape_name) {
  switch (method) {
    case SkeletonMethod::mcf:
      return [shape_name](const Mesh& mesh) {
        return extract_skeleton_mcf(mesh, {.name = shape_name});
      };
    case SkeletonMethod::contraction:
      return [shape_name](const Mesh& mesh) {
        return extract_skeleton_contraction(mesh, {.name = shape_name});
      };
  }
  throw InvalidInput("unknown skeleton method");
}

}  // namespace cosk
