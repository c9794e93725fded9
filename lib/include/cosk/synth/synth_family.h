#pragma once
/// \file
/// Procedurally generated shape families with ground-truth part labels: the bundled default
/// input of the main job, and a labelled family for tests and benchmarks.

#include <cosk/core/types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cosk {

/// The generated families and their part labels (label = index into `SynthShape::part_names`).
///  - `quadruped`: 0 torso, 1 neck, 2 head, 3 leg (all four), 4 tail.
///  - `humanoid`:  0 torso, 1 head (with the neck), 2 arm (both, hands included),
///                 3 leg (both, feet included).
///  - `octopus`:   0 body (mantle), 1 tentacle (all eight).
enum class SynthFamily { quadruped, humanoid, octopus };

/// Every family, in declaration order.
inline constexpr SynthFamily synth_families[] = {SynthFamily::quadruped, SynthFamily::humanoid,
                                                 SynthFamily::octopus};

/// The family's name ("quadruped", ...), also the prefix of its members' names.
std::string_view to_string(SynthFamily family);

/// The family called `name`, or nothing.
std::optional<SynthFamily> synth_family_from_string(std::string_view name);

/// The part names of a family, indexed by label.
std::vector<std::string> synth_part_names(SynthFamily family);

struct SynthFamilyParams {
  SynthFamily family = SynthFamily::quadruped;  ///< which family
  int count = 6;                  ///< number of members (1..1000)
  std::uint64_t seed = 1;         ///< random seed; same seed, same meshes, bit for bit
  double variation = 1.0;         ///< scale of the per-member variation of proportions, pose and
                                  ///< thickness (0: every member is the family's mean shape; 1:
                                  ///< the documented ranges; at most 1.5)
  double cell_size = 0.0;         ///< polygonisation grid spacing in model units (a quadruped's
                                  ///< torso is ~2 long, a humanoid ~2 tall); 0: family default
                                  ///< giving 5k-30k faces; else in [0.01, 0.08]
  int smoothing_iterations = 4;   ///< tangential smoothing steps with reprojection onto the
                                  ///< implicit surface (triangle quality); 0: raw polygoniser output
  int max_attempts = 8;           ///< draws per member before giving up when a draw is not one
                                  ///< closed genus-0 component (count)
};

/// One generated shape, standing y up with x forward (the Princeton benchmark's convention): a
/// closed, 2-manifold, outward-oriented, genus-0 triangle mesh of one
/// component, with a ground-truth part label on every face.
struct SynthShape {
  std::string name;                     ///< `<family>_<index>`, index zero-padded to 2+ digits
  Mesh mesh;                            ///< the surface
  Eigen::VectorXi face_label;           ///< `#F` part label in [0, part_names.size())
  std::vector<std::string> part_names;  ///< label -> part name
};

/// Generates `count` members of a family. Each member is a smooth union
/// (`implicit::smooth_union`) of capsules, tapered capsules and ellipsoids, each primitive
/// tagged with a part; the members' proportions, pose (limb angles, knee/elbow bends, neck, tail
/// and tentacle curl) and part thickness are drawn from the member's own random stream (seeded
/// from `seed` and the member's index with SplitMix64, drawn with std::mt19937_64 and a portable
/// integer-to-double uniform), so members are independent of `count` and of the thread count.
/// The surface is polygonised by marching tetrahedra (`polygonize`), then smoothed tangentially
/// with every vertex reprojected onto the implicit surface (a step that would flip a triangle is
/// not taken). A face is labelled with the part of the primitive whose distance is smallest at
/// its centroid. A draw whose surface is not one closed genus-0 component (limbs touching) is
/// redrawn from the same stream. Members are generated in parallel; the result does not depend
/// on the thread count.
/// \returns `count` shapes in index order.
/// \throws InvalidInput when count is outside [1, 1000], variation outside [0, 1.5], cell_size
///         negative or too coarse/fine for the shape, or max_attempts < 1;
///         SolverError when a member has no valid draw in `max_attempts`.
std::vector<SynthShape> synth_family(const SynthFamilyParams& params = {});

}  // namespace cosk
