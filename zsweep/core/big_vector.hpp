// BigVector: a std::vector for the per-frame arrays of millions of elements (face set-ups,
// planes, depths). Two costs dominate filling such an array once per frame, and neither is
// work: first-touch page faults (4 KiB each, and slow on virtual machines) and zeroing on
// resize. Blocks of 2 MiB and more are therefore asked for as transparent huge pages
// (madvise, a hint the kernel may ignore), resize() default-initialises, so trivially
// constructible elements are not zeroed before the set-up writes every one of them, and a
// freed block is kept for the next frame (HugeBlocks), whose arrays have the same sizes: the
// kernel zeroes fresh pages even when they are huge, which on SPX3 cost a frame ~0.4 s.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace zs {

// Freed huge blocks by size, process-wide, up to kKeepBytes in all; the rest go back to the
// system, and so do all of them when a size is asked for that none has (another mesh).
// Thread-safe (a frame allocates a handful of such blocks).
class HugeBlocks {
 public:
  static constexpr std::size_t kKeepBytes = std::size_t(4) << 30;
  static void* take(std::size_t bytes);           // a kept block of exactly `bytes`, or nullptr
  static void give(void* block, std::size_t bytes);  // keeps it, or frees it
  static std::size_t kept_bytes();
  static void release_all();
};

template <class T>
struct BigBufferAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t(2) << 20;

  BigBufferAllocator() = default;
  template <class U>
  BigBufferAllocator(const BigBufferAllocator<U>&) noexcept {}

  static std::size_t huge_bytes(std::size_t n) { return (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage; }

  T* allocate(std::size_t n) {
    if (n * sizeof(T) < kHugePage) return static_cast<T*>(::operator new(n * sizeof(T)));
    const std::size_t bytes = huge_bytes(n);
    if (void* kept = HugeBlocks::take(bytes)) return static_cast<T*>(kept);
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (!p) throw std::bad_alloc();
    madvise(p, bytes, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePage) ::operator delete(p);
    else HugeBlocks::give(p, huge_bytes(n));
  }
  // Default-initialise on resize(n): no zeroing of elements that are written next anyway.
  template <class U>
  void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }
  template <class U>
  bool operator==(const BigBufferAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using BigVector = std::vector<T, BigBufferAllocator<T>>;

}  // namespace zs
