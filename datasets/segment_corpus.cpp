#include "datasets/segment_corpus.hpp"

#include <algorithm>

#include "datasets/seeded_random.hpp"

namespace zs {

std::vector<SegmentCase> typical_segments(std::size_t n, double max_length, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<SegmentCase> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s0 = rng.uniform();
    // Neighbouring vertices of a cell hold close scalars: most segments change s a little.
    const double s1 = rng.uniform() < 0.2 ? s0 : std::clamp(s0 + rng.uniform(-0.05, 0.05), 0.0, 1.0);
    out.push_back({s0, s1, rng.uniform(0.0, max_length)});
  }
  return out;
}

}  // namespace zs
