// SplitMix64 and a counter-based hash: seeded randomness with one fixed algorithm, so generated
// meshes are byte-identical on every compiler and standard library (unlike std::*_distribution).
#pragma once

#include <cstdint>

namespace zs {

// Steele, Lea & Flood's SplitMix64 finaliser: a bijective mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The k-th draw of stream `seed`, random access so parallel loops stay reproducible.
constexpr std::uint64_t hash_draw(std::uint64_t seed, std::uint64_t k) {
  return mix64(seed + (k + 1) * 0x9e3779b97f4a7c15ull);
}

// 53 high bits to a double in [0, 1): exact, so no rounding mode or library can change it.
constexpr double unit_double(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}
  constexpr std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ull;
    return mix64(state_);
  }
  constexpr double uniform() { return unit_double(next()); }
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

}  // namespace zs
