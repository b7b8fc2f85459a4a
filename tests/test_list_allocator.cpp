// The pixel-list block allocators: every policy hands out disjoint blocks of the asked
// capacity, reuses what was released, and survives tiles of very different sizes.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <variant>
#include <vector>

#include "zsweep/policy/list_allocator.hpp"

using namespace zs;

namespace {

struct Held {
  PixelEntry* block;
  std::uint32_t capacity;
  std::uint32_t mark;
};

void fill(const Held& h) {
  for (std::uint32_t k = 0; k < h.capacity; ++k) h.block[k] = {float(h.mark), float(k), h.mark};
}
bool intact(const Held& h) {
  for (std::uint32_t k = 0; k < h.capacity; ++k)
    if (h.block[k].tag != h.mark || h.block[k].scalar != float(k)) return false;
  return true;
}

}  // namespace

TEST_CASE("list allocators: blocks of every size are disjoint and reusable across tiles", "[policy]") {
  for (AllocatorKind kind : {AllocatorKind::Heap, AllocatorKind::Pool, AllocatorKind::Arena, AllocatorKind::Tbb}) {
    AnyListAllocator any = make_list_allocator(kind);
    std::visit(
        [&](auto& blocks) {
          std::mt19937 rng(3);
          std::uint32_t mark = 0;
          for (int tile = 0; tile < 6; ++tile) {
            INFO(allocator_name(kind) << " tile " << tile);
            // Tile 3 grows a few lists far past the arena's chunk size.
            const int lists = tile == 3 ? 8 : 300;
            std::vector<Held> held;
            for (int i = 0; i < lists; ++i) {
              // Grow each list block by block, as TileSweeper::grow does.
              const int doublings = tile == 3 ? 15 : static_cast<int>(rng() % 6);
              Held h{blocks.allocate(kFirstBlock), kFirstBlock, ++mark};
              fill(h);
              for (int d = 0; d < doublings; ++d) {
                Held bigger{blocks.allocate(2 * h.capacity), 2 * h.capacity, ++mark};
                REQUIRE(intact(h));
                blocks.release(h.block, h.capacity);
                fill(bigger);
                h = bigger;
              }
              held.push_back(h);
            }
            for (const Held& h : held) REQUIRE(intact(h));  // nothing handed out twice
            for (const Held& h : held) blocks.release(h.block, h.capacity);
            blocks.end_tile();
#ifdef ZS_COUNT_INVARIANTS
            REQUIRE(blocks.count.live == 0);
#endif
          }
        },
        any);
  }
}
