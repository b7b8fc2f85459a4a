// The sweep order: faces (or vertices) by depth, ties by id, packed in one 64-bit key so that
// integer order is sweep order.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

namespace zs {

// Non-negative float depths order like their bit patterns; the id breaks ties.
inline std::uint64_t depth_key(float depth, std::uint32_t id) {
  return (std::uint64_t(std::bit_cast<std::uint32_t>(std::max(0.0f, depth))) << 32) | id;
}
inline float key_depth(std::uint64_t key) { return std::bit_cast<float>(static_cast<std::uint32_t>(key >> 32)); }
inline std::uint32_t key_id(std::uint64_t key) { return static_cast<std::uint32_t>(key); }

}  // namespace zs
