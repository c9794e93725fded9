#pragma once
// Portable random numbers for the synthetic families: std::mt19937_64's output is fixed by the
// standard, but std::uniform_real_distribution's is not, so doubles are made by hand.

#include <cstdint>
#include <random>

namespace cosk::synth_detail {

/// SplitMix64 (Steele, Lea, Flood 2014): a good 64-bit mix, used to derive member seeds.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// A member's random stream: uniform doubles from the top 53 bits of mt19937_64, scaled around a
/// mean by the family's variation factor.
class Random {
 public:
  Random(std::uint64_t seed, double variation) : engine_(seed), variation_(variation) {}

  /// Uniform in [0, 1).
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi) shrunk towards its middle by the variation factor (0: the middle).
  double range(double lo, double hi) {
    const double mid = 0.5 * (lo + hi);
    return mid + variation_ * (unit() - 0.5) * (hi - lo);
  }

  /// +1 or -1 with equal probability (not scaled by variation).
  double sign() { return (engine_() >> 63) ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
  double variation_;
};

}  // namespace cosk::synth_detail
