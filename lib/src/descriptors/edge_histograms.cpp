#include <cosk/descriptors/edge_histograms.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/skeleton/skeleton_topology.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cosk {

EdgeHistograms edge_histograms(const Mesh& mesh, const Skeleton& skeleton,
                               const FaceDescriptors& descriptors, const HistogramParams& params) {
  const std::string& name = params.name;
  const Eigen::Index nf = mesh.F.rows();
  const Eigen::Index ne = skeleton.edges.rows();
  if (params.bins < 1 || params.bins > 10000)
    throw InvalidInput(with_context(name, "edge histograms: bins must be in [1, 10000]"));
  if (!(params.branch_context >= 0.0 && params.branch_context <= 1.0))
    throw InvalidInput(with_context(name, "edge histograms: branch_context must be in [0, 1]"));
  if (skeleton.face_to_edge.size() != nf)
    throw InvalidInput(with_context(
        name, "edge histograms: face_to_edge has " + std::to_string(skeleton.face_to_edge.size()) +
                  " entries for " + std::to_string(nf) + " faces (run the feature transform)"));
  if (descriptors.values.rows() != nf)
    throw InvalidInput(with_context(
        name, "edge histograms: " + std::to_string(descriptors.values.rows()) +
                  " descriptor rows for " + std::to_string(nf) + " faces"));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int e = skeleton.face_to_edge(f);
    if (e < 0 || e >= ne)
      throw InvalidInput(with_context(name, "edge histograms: face " + std::to_string(f) +
                                                " maps to edge " + std::to_string(e) + " of " +
                                                std::to_string(ne)));
    for (int k = 0; k < descriptor_count; ++k) {
      const double v = descriptors.values(f, k);
      if (!(v >= 0.0 && v <= 1.0))
        throw InvalidInput(with_context(
            name, std::string("edge histograms: ") + descriptor_names[static_cast<size_t>(k)] +
                      " of face " + std::to_string(f) + " is " + std::to_string(v) +
                      ", outside [0, 1]"));
    }
  }

  const int bins = params.bins;
  const Eigen::VectorXd area = face_areas(mesh);
  Eigen::VectorXd edge_area = Eigen::VectorXd::Zero(ne);
  Eigen::VectorXi edge_faces = Eigen::VectorXi::Zero(ne);
  for (Eigen::Index f = 0; f < nf; ++f) {
    edge_area(skeleton.face_to_edge(f)) += area(f);
    ++edge_faces(skeleton.face_to_edge(f));
  }

  EdgeHistograms out;
  out.bins = bins;
  out.H = Eigen::MatrixXd::Zero(ne, descriptor_count * bins);
  out.empty.assign(static_cast<size_t>(ne), false);
  try {
    out.tip_distance = edge_tip_distance(skeleton);
    out.skeleton_cycles = skeleton_topology(skeleton).cycles;
  } catch (const InvalidInput& e) {
    throw InvalidInput(with_context(name, std::string("edge histograms: ") + e.what()));
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int e = skeleton.face_to_edge(f);
    const double w = edge_area(e) > 0 ? area(f) : 1.0;
    for (int k = 0; k < descriptor_count; ++k) {
      const int b = std::min(static_cast<int>(descriptors.values(f, k) * bins), bins - 1);
      out.H(e, k * bins + b) += w;
    }
  }
  for (Eigen::Index e = 0; e < ne; ++e) {
    if (edge_faces(e) == 0) {
      out.empty[static_cast<size_t>(e)] = true;
      continue;
    }
    const double total = edge_area(e) > 0 ? edge_area(e) : static_cast<double>(edge_faces(e));
    // Normalise each block by its own sum (equal to `total` up to rounding) so it sums to 1.
    for (int k = 0; k < descriptor_count; ++k) {
      auto block = out.H.block(e, k * bins, 1, bins);
      const double sum = block.sum();
      block /= sum > 0 ? sum : total;
    }
  }
  if (params.branch_context > 0.0 && ne > 0) {
    // area-weighted mean of the branch's edge histograms = the histogram of all its faces
    const Eigen::VectorXi branch = skeleton_branches(skeleton);
    const int nb = branch.maxCoeff() + 1;
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nb, out.H.cols());
    Eigen::VectorXd weight = Eigen::VectorXd::Zero(nb);
    for (Eigen::Index e = 0; e < ne; ++e) {
      if (out.empty[static_cast<size_t>(e)]) continue;
      const double w = edge_area(e) > 0 ? edge_area(e) : static_cast<double>(edge_faces(e));
      B.row(branch(e)) += w * out.H.row(e);
      weight(branch(e)) += w;
    }
    const double beta = params.branch_context;
    for (Eigen::Index e = 0; e < ne; ++e)
      if (!out.empty[static_cast<size_t>(e)])
        out.H.row(e) = (1.0 - beta) * out.H.row(e) + (beta / weight(branch(e))) * B.row(branch(e));
  }
  return out;
}

}  // namespace cosk
