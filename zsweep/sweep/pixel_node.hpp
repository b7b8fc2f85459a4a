// PixelNode: one intersection entry of a pixel list — depth, scalar and the face tag — and
// the order the lists keep: by depth, ties by face id, so every schedule yields one sequence.
#pragma once

#include <cstdint>

#include "zsweep/raster/view_setup.hpp"

namespace zs {

// Doubly linked: faces arrive in order of their nearest vertex, so a new entry belongs near
// the back of its list (82% are appended on Post); inserting from the tail costs ~1 step.
struct PixelNode {
  float depth;
  float scalar;
  std::uint32_t tag;  // face id | boundary flags
  PixelNode* next;    // deeper
  PixelNode* prev;    // nearer
};

inline bool entry_before(float depth_a, std::uint32_t tag_a, float depth_b, std::uint32_t tag_b) {
  return depth_a < depth_b || (depth_a == depth_b && (tag_a & kFaceIdMask) < (tag_b & kFaceIdMask));
}

}  // namespace zs
