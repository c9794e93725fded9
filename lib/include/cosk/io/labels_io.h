#pragma once
/// \file
/// Reads the labelled-PSB face label format (Kalogerakis, Hertzmann, Singh, "Learning 3D mesh
/// segmentation and labeling", SIGGRAPH 2010): `<id>_labels.txt` holds, per part, a line with
/// the label name and a line with the 1-based ids of its faces.

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace cosk {

/// Face labels with names.
struct FaceLabels {
  std::vector<std::string> names;  ///< label names in file order; label k is names[k]
  Eigen::VectorXi face_label;      ///< `#F` index into `names`; -1 for faces no line lists
  int unlabelled = 0;              ///< number of faces with label -1
};

struct ReadFaceLabelsParams {
  int face_count = -1;              ///< faces of the mesh (count); -1: the largest listed id
                                    ///< (at most 10^8)
  bool require_every_face = false;  ///< throw when a face is not listed (instead of label -1)
};

/// Reads `<id>_labels.txt`. A name may repeat (its faces join the first label of that name).
/// Blank lines are ignored; a name line may contain spaces; windows line ends are accepted.
/// \throws IoError when the file cannot be opened.
/// \throws InvalidInput naming the file and line on garbage: a non-integer id, an id outside
///         [1, face_count], a face listed twice, a name without an id line, no labels at all,
///         or (with `require_every_face`) an unlisted face.
FaceLabels read_face_labels(const std::filesystem::path& file,
                            const ReadFaceLabelsParams& params = {});

}  // namespace cosk
