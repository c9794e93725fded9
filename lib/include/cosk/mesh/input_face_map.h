#pragma once
/// \file
/// Relates the faces of a mesh as read to the faces of its validated version, so per-face
/// results (labels.seg) are written in the input's face order even when validation dropped,
/// reoriented or renumbered faces.

#include <cosk/core/types.h>

namespace cosk {

/// `#F_input` index of the validated face corresponding to every input face: the face with the
/// same three vertex positions (any order or orientation); for an input face validation removed
/// (degenerate, duplicate, dropped component), the validated face whose centroid is nearest to
/// its centroid. Deterministic.
/// \throws InvalidInput when `validated` has no faces.
Eigen::VectorXi input_face_map(const Mesh& input, const Mesh& validated);

}  // namespace cosk
