#pragma once
/// \file
/// Co-segmentation of a shape from its co-skeleton (paper Sec. 5.2): every face gets the part
/// label of the co-skeleton it is closest to, with boundaries optimised by a multi-label graph
/// cut (alpha-expansion, Boykov, Veksler, Zabih 2001) on the face adjacency graph whose cut
/// costs follow dihedral angles, concave creases being cheaper to cut (Katz & Tal 2003;
/// Shapira et al. 2008).

#include <cosk/core/types.h>

#include <string>

namespace cosk {

struct CosegmentParams {
  double distance_weight = 1.0;   ///< weight of the normalised distance-to-label cost (unitless)
  double own_label_weight = 0.25;  ///< cost of leaving the label of the face's own skeleton edge
                                  ///< (feature transform), per unit area r^2 (unitless)
  double max_distance_cost = 10.0;  ///< cap of the normalised distance cost (unitless)
  double smoothness = 2.0;        ///< lambda: cost of a cut of length r across a flat surface,
                                  ///< relative to the data cost of area r^2 (unitless)
  double convex_factor = 0.2;     ///< eta: convex dihedral angles count this much of concave
                                  ///< ones in the angular distance (unitless, Katz & Tal use 0.1-0.2)
  int max_cycles = 20;            ///< alpha-expansion sweeps over the labels (count)
  std::string name{};             ///< shape name for error messages (may be empty)
};

/// Labels every face of `mesh` with one of `parts` co-skeleton labels.
///
/// All terms are measured in the shape's own length unit r (below), so the result does not
/// depend on the mesh resolution or scale. Data cost of face f and label l, times a_f / r^2:
///   distance_weight * min((d_l(f) - d(f)) / r, max_distance_cost)
///   + own_label_weight * [l != label of f's own skeleton edge],
/// with d_l(f) the Euclidean distance from f's centroid to the nearest skeleton edge (segment)
/// of label l, d(f) = min_l d_l(f), r the area-weighted mean of d(f) (a mean radius).
/// Smoothness of adjacent faces f, g: smoothness * (|e_fg| / r) * exp(-a / mean a)
/// with the angular distance a = eta (1 - cos theta) (eta = 1 for concave, convex_factor for
/// convex edges). Labels absent from the co-skeleton are never assigned.
/// \param mesh closed triangle mesh (`#F` faces)
/// \param coskeleton pruned skeleton with `face_to_edge` (`#F`, into its `#E` edges) and
///        `edge_label` (`#E`, in [0, parts))
/// \param parts number of part labels C of the family (>= 1)
/// \return `#F` labels in [0, parts), in the mesh's face order
/// \throws InvalidInput on inconsistent sizes, out-of-range indices or labels, no faces.
/// \throws SolverError if the max-flow fails.
Segmentation cosegment(const Mesh& mesh, const CoSkeleton& coskeleton, int parts,
                       const CosegmentParams& params = {});

}  // namespace cosk
