#include "zsweep/core/big_vector.hpp"

#include <mutex>
#include <unordered_map>

namespace zs {
namespace {

struct Kept {
  std::mutex mutex;
  std::unordered_multimap<std::size_t, void*> blocks;  // by size in bytes
  std::size_t bytes = 0;
};

Kept& kept() {
  static Kept* k = new Kept;  // never destroyed: vectors may be freed during static destruction
  return *k;
}

}  // namespace

void* HugeBlocks::take(std::size_t bytes) {
  Kept& k = kept();
  const std::lock_guard<std::mutex> lock(k.mutex);
  const auto it = k.blocks.find(bytes);
  if (it == k.blocks.end()) {
    // A size the kept blocks do not have: a new mesh or view, so they will not be asked for.
    for (auto& [size, block] : k.blocks) std::free(block);
    k.blocks.clear();
    k.bytes = 0;
    return nullptr;
  }
  void* block = it->second;
  k.blocks.erase(it);
  k.bytes -= bytes;
  return block;
}

void HugeBlocks::give(void* block, std::size_t bytes) {
  Kept& k = kept();
  {
    const std::lock_guard<std::mutex> lock(k.mutex);
    if (k.bytes + bytes <= kKeepBytes) {
      k.blocks.emplace(bytes, block);
      k.bytes += bytes;
      return;
    }
  }
  std::free(block);
}

std::size_t HugeBlocks::kept_bytes() {
  Kept& k = kept();
  const std::lock_guard<std::mutex> lock(k.mutex);
  return k.bytes;
}

void HugeBlocks::release_all() {
  Kept& k = kept();
  const std::lock_guard<std::mutex> lock(k.mutex);
  for (auto& [size, block] : k.blocks) std::free(block);
  k.blocks.clear();
  k.bytes = 0;
}

}  // namespace zs
