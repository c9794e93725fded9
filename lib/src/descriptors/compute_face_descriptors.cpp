#include <cosk/descriptors/compute_face_descriptors.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>

#include <cosk/core/parallel_for.h>

#include <array>

namespace cosk {

namespace {

template <class P>
P named(P p, const std::string& name) {
  if (!name.empty()) p.name = name;
  return p;
}

Eigen::VectorXd raw_descriptor(const Mesh& mesh, Descriptor which,
                               const FaceDescriptorParams& params) {
  const std::string& name = params.name;
  switch (which) {
    case Descriptor::sdf: return compute_sdf(mesh, named(params.sdf, name));
    case Descriptor::cf: return compute_conformal_factor(mesh, named(params.cf, name));
    case Descriptor::sc: return compute_shape_context(mesh, named(params.sc, name));
    case Descriptor::agd: return compute_agd(mesh, named(params.agd, name));
    case Descriptor::gb: return compute_geodesic_to_base(mesh, named(params.gb, name));
  }
  throw InvalidInput(with_context(name, "unknown descriptor " +
                                            std::to_string(static_cast<int>(which))));
}

Eigen::VectorXd normalised(const Mesh& mesh, Descriptor which, const Eigen::VectorXd& raw,
                           const Eigen::VectorXd& area, const FaceDescriptorParams& params) {
  const char* label = descriptor_names[static_cast<size_t>(which)];
  if (raw.size() != mesh.F.rows())
    throw SolverError(with_context(params.name, std::string(label) + ": " +
                                                    std::to_string(raw.size()) + " values for " +
                                                    std::to_string(mesh.F.rows()) + " faces"));
  NormalizeParams np = params.normalize;
  np.name = params.name.empty() ? std::string(label) : params.name + ": " + label;
  return normalize_descriptor(raw, area, np);
}

}  // namespace

Eigen::VectorXd compute_descriptor(const Mesh& mesh, Descriptor which,
                                   const FaceDescriptorParams& params) {
  const Eigen::VectorXd raw = raw_descriptor(mesh, which, params);
  return normalised(mesh, which, raw, face_areas(mesh), params);
}

FaceDescriptors compute_face_descriptors(const Mesh& mesh, const FaceDescriptorParams& params) {
  std::array<Eigen::VectorXd, descriptor_count> columns;
  // Each task writes its own column: the result does not depend on scheduling.
  cosk::parallel_for(0, descriptor_count, [&](int k) {
    columns[static_cast<size_t>(k)] = raw_descriptor(mesh, static_cast<Descriptor>(k), params);
  });
  const Eigen::VectorXd area = face_areas(mesh);
  FaceDescriptors out;
  out.values.resize(mesh.F.rows(), descriptor_count);
  for (int k = 0; k < descriptor_count; ++k)
    out.values.col(k) =
        normalised(mesh, static_cast<Descriptor>(k), columns[static_cast<size_t>(k)], area, params);
  return out;
}

}  // namespace cosk
