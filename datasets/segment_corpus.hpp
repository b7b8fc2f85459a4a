// Seeded corpora of ray segments (front scalar, back scalar, length) for measuring segment
// integrators against the reference: the typical mix a sweep produces, and long ones.
#pragma once

#include <cstdint>
#include <vector>

namespace zs {

struct SegmentCase {
  double s0, s1, length;
};

// Front scalars uniform in [0,1]; a fifth of the segments at constant scalar (s0 = s1, as in
// the large constant regions of SPX), the rest changing s by at most ±0.05; lengths uniform
// in [0, max_length].
std::vector<SegmentCase> typical_segments(std::size_t n, double max_length, std::uint64_t seed = 1);

}  // namespace zs
