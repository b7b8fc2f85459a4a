// Allocator policies for pixel-list nodes, the hot allocation path: a closed set of small
// types with one contract (allocate, release, end_tile), each owned by exactly one worker.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <tbb/scalable_allocator.h>

#include "zsweep/sweep/pixel_node.hpp"

namespace zs {

// Live-node bookkeeping for debug builds, which assert that every node is freed by the end of
// the frame. (Peak pixel-list memory is reported by the sweep, which knows it per pass.)
struct NodeCount {
#ifdef ZS_COUNT_INVARIANTS
  std::size_t live = 0;
  void on_allocate() { ++live; }
  void on_release() { --live; }
#else
  void on_allocate() {}
  void on_release() {}
#endif
};

// Global operator new/delete per node.
class HeapNodes {
 public:
  PixelNode* allocate() {
    count.on_allocate();
    return new PixelNode;
  }
  void release(PixelNode* n) {
    count.on_release();
    delete n;
  }
  void end_tile() {}
  NodeCount count;
};

// Chunks of nodes threaded on a free list; memory is kept by the worker across tiles.
class PoolNodes {
 public:
  PixelNode* allocate() {
    count.on_allocate();
    if (!free_) grow();
    PixelNode* n = free_;
    free_ = n->next;
    return n;
  }
  void release(PixelNode* n) {
    count.on_release();
    n->next = free_;
    free_ = n;
  }
  void end_tile() {}
  NodeCount count;

 private:
  static constexpr std::size_t kChunk = 4096;
  // Out of line so allocate() stays a few instructions and inlines into the insert loop.
  [[gnu::noinline]] void grow() {
    chunks_.push_back(std::make_unique<PixelNode[]>(kChunk));
    PixelNode* c = chunks_.back().get();
    for (std::size_t i = 0; i < kChunk; ++i) c[i].next = i + 1 < kChunk ? &c[i + 1] : nullptr;
    free_ = c;
  }
  std::vector<std::unique_ptr<PixelNode[]>> chunks_;
  PixelNode* free_ = nullptr;
};

// Monotonic bump allocation; nothing is reused until the tile ends and the arena rewinds.
class ArenaNodes {
 public:
  PixelNode* allocate() {
    count.on_allocate();
    if (next_ == end_) next_chunk();
    return next_++;
  }
  void release(PixelNode*) { count.on_release(); }
  void end_tile() {
    chunk_ = 0;
    next_ = end_ = nullptr;
  }
  NodeCount count;

 private:
  static constexpr std::size_t kChunk = 16384;
  [[gnu::noinline]] void next_chunk() {
    if (next_ != nullptr) ++chunk_;  // the current chunk is full; else the tile just began
    if (chunk_ == chunks_.size()) chunks_.push_back(std::make_unique<PixelNode[]>(kChunk));
    next_ = chunks_[chunk_].get();
    end_ = next_ + kChunk;
  }
  std::vector<std::unique_ptr<PixelNode[]>> chunks_;
  std::size_t chunk_ = 0;
  PixelNode* next_ = nullptr;
  PixelNode* end_ = nullptr;
};

// oneTBB's scalable allocator (thread-local heaps) per node.
class TbbNodes {
 public:
  PixelNode* allocate() {
    count.on_allocate();
    return static_cast<PixelNode*>(scalable_malloc(sizeof(PixelNode)));
  }
  void release(PixelNode* n) {
    count.on_release();
    scalable_free(n);
  }
  void end_tile() {}
  NodeCount count;
};

enum class AllocatorKind { Heap, Pool, Arena, Tbb };
AllocatorKind parse_allocator(const std::string& name);  // throws listing the valid names
std::string allocator_name(AllocatorKind);
std::vector<std::string> allocator_names();

using AnyNodeAllocator = std::variant<HeapNodes, PoolNodes, ArenaNodes, TbbNodes>;
AnyNodeAllocator make_node_allocator(AllocatorKind kind);

}  // namespace zs
