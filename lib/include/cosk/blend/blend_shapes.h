#pragma once
/// \file
/// New shapes from the parts of a co-segmented family (paper Sec. 5.2, Fig. 12; a simplified
/// form of the structural blending of Alhashim et al., "Topology-varying 3D shape creation via
/// structural blending", SIGGRAPH 2014): the parts of a base shape with some labels are replaced
/// by the same-label parts of other members, aligned by their co-skeletons.

#include <cosk/core/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cosk {

/// One co-segmented family member.
struct BlendSource {
  std::string name{};          ///< shape name (provenance, messages)
  Mesh mesh{};                 ///< `#V x 3`, `#F x 3`
  CoSkeleton coskeleton{};     ///< its co-skeleton: `edge_label` (`#E`) are part labels
  Eigen::VectorXi face_label{};  ///< `#F` part label of every face (e.g. from `cosegment`)
};

struct BlendParams {
  int base = -1;              ///< index of the base shape in the family; -1: seeded choice
  int replace_parts = 1;      ///< number of part labels of the base to replace (count, >= 1,
                              ///< at most the base's labels minus one)
  std::vector<int> labels{};  ///< labels to replace; empty: `replace_parts` seeded choices among
                              ///< the base's labels that another member also has
  std::uint64_t seed = 1;     ///< seed of every choice (base, labels, donors)
};

/// Where one placed part came from and how it was placed.
struct BlendedPart {
  int label = 0;               ///< part label
  int donor = 0;               ///< index of the donor shape in the family
  std::string donor_name{};    ///< its name
  int donor_component = 0;     ///< which connected piece of the donor's label-`label` skeleton
  int base_component = 0;      ///< which piece of the base's skeleton it replaced
  double scale = 1.0;          ///< uniform scale applied (base extent / donor extent)
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  ///< donor -> output coordinates
  int faces = 0;               ///< faces of the placed part
};

/// A blended shape: base faces that were kept, then the placed donor parts (unstitched).
struct BlendResult {
  Mesh mesh{};                     ///< the new shape (separate pieces; not watertight)
  Eigen::VectorXi face_label{};    ///< `#F` part label of every face
  Eigen::VectorXi face_source{};   ///< `#F` index of the family member the face came from
  int base = 0;                    ///< index of the base shape
  std::string base_name{};         ///< its name
  std::vector<int> replaced_labels{};  ///< labels replaced, ascending
  std::vector<BlendedPart> parts{};    ///< one entry per placed piece
};

/// Replaces parts of a base shape by the same-label parts of other family members.
///
/// A part (label l) of a shape is split into the connected pieces of its co-skeleton's label-l
/// edges; every face labelled l goes to the piece with the nearest edge. A piece is described by
/// its attachment point (its node adjacent to an edge of another label, else its node nearest to
/// the rest of the skeleton), its direction (from the attachment to the piece's length-weighted
/// edge centroid) and its extent (largest distance of its nodes to the attachment). The base's
/// pieces are matched one-to-one to the donor's by direction (Hungarian on cosines; pieces left
/// over reuse the best-aligned donor piece), and each donor piece is moved so its attachment lands
/// on the base piece's, rotated so the directions agree and scaled so the extents agree. Donors
/// are drawn (seeded) among the members with faces of that label.
/// \throws InvalidInput when the family has fewer than two members, a member is inconsistent
///         (sizes, indices, labels), the base or a label is out of range, or nothing can replace
///         the chosen labels.
BlendResult blend_shapes(const std::vector<BlendSource>& family, const BlendParams& params = {});

}  // namespace cosk
