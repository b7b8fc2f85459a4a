// PixelEntry: one intersection entry of a pixel list — depth, scalar and the face tag — and
// the order the lists keep: by depth, ties by face id, so every schedule yields one sequence.
#pragma once

#include <cstdint>

#include "zsweep/raster/view_setup.hpp"

namespace zs {

// A pixel's list is one contiguous block of these, nearest first (12 bytes, no links): faces
// arrive in order of their nearest vertex, so 99% of entries on Post are appended, and a
// compositing pass reads consecutive entries instead of chasing nodes.
struct PixelEntry {
  float depth;
  float scalar;
  std::uint32_t tag;  // face id | boundary flags
};

inline bool entry_before(float depth_a, std::uint32_t tag_a, float depth_b, std::uint32_t tag_b) {
  return depth_a < depth_b || (depth_a == depth_b && (tag_a & kFaceIdMask) < (tag_b & kFaceIdMask));
}

}  // namespace zs
