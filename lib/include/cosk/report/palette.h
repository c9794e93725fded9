#pragma once
/// \file
/// One colour per part label, the same for the same label across a family and across outputs
/// (segmented.ply, the report).

#include <array>
#include <cstdint>

namespace cosk {

/// RGB colour of `label` (label < 0: grey). Distinct for the first 12 labels, then cycling
/// with a shift of brightness.
std::array<std::uint8_t, 3> label_color(int label);

}  // namespace cosk
