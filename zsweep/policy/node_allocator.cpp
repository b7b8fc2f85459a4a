#include "zsweep/policy/node_allocator.hpp"

#include <stdexcept>

namespace zs {

std::vector<std::string> allocator_names() { return {"heap", "pool", "arena", "tbb"}; }

AllocatorKind parse_allocator(const std::string& name) {
  if (name == "heap") return AllocatorKind::Heap;
  if (name == "pool") return AllocatorKind::Pool;
  if (name == "arena") return AllocatorKind::Arena;
  if (name == "tbb") return AllocatorKind::Tbb;
  throw std::invalid_argument("unknown allocator '" + name + "' (valid: heap, pool, arena, tbb)");
}

std::string allocator_name(AllocatorKind k) { return allocator_names()[static_cast<int>(k)]; }

AnyNodeAllocator make_node_allocator(AllocatorKind kind) {
  switch (kind) {
    case AllocatorKind::Heap: return HeapNodes{};
    case AllocatorKind::Pool: return PoolNodes{};
    case AllocatorKind::Arena: return ArenaNodes{};
    case AllocatorKind::Tbb: return TbbNodes{};
  }
  throw std::logic_error("bad allocator kind");
}

}  // namespace zs
