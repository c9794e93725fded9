#include <cosk/report/palette.h>

#include <cstddef>

namespace cosk {

std::array<std::uint8_t, 3> label_color(int label) {
  // A qualitative palette (ColorBrewer Set3/Paired-like), readable on white.
  static constexpr std::array<std::array<std::uint8_t, 3>, 12> kColors = {{{31, 119, 180},
                                                                           {255, 127, 14},
                                                                           {44, 160, 44},
                                                                           {214, 39, 40},
                                                                           {148, 103, 189},
                                                                           {140, 86, 75},
                                                                           {227, 119, 194},
                                                                           {188, 189, 34},
                                                                           {23, 190, 207},
                                                                           {127, 127, 127},
                                                                           {174, 199, 232},
                                                                           {255, 187, 120}}};
  if (label < 0) return {160, 160, 160};
  auto color = kColors[static_cast<std::size_t>(label) % kColors.size()];
  if ((label / static_cast<int>(kColors.size())) % 2 == 1)
    for (auto& c : color) c = static_cast<std::uint8_t>(c / 2 + 64);
  return color;
}

}  // namespace cosk
