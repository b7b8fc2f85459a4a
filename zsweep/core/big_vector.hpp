// BigVector: a std::vector for the per-frame arrays of millions of elements (face set-ups,
// planes, depths). Two costs dominate filling such an array once per frame, and neither is
// work: first-touch page faults (4 KiB each, and slow on virtual machines) and zeroing on
// resize. Blocks of 2 MiB and more are therefore asked for as transparent huge pages
// (madvise, a hint the kernel may ignore), and resize() default-initialises, so trivially
// constructible elements are not zeroed before the set-up writes every one of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace zs {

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
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (!p) throw std::bad_alloc();
    madvise(p, bytes, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePage) ::operator delete(p);
    else std::free(p);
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

// The same hint for a std::vector whose type is fixed elsewhere (a mesh's arrays): reserve
// `n` elements and ask for huge pages on the 2 MiB-aligned part of the block before anything
// touches it, then resize to `n` copies of `value`, which faults it in 2 MiB at a time.
template <class T, class A>
void resize_on_huge_pages(std::vector<T, A>& v, std::size_t n, const T& value = T()) {
  v.reserve(n);
  constexpr std::uintptr_t kHuge = BigBufferAllocator<T>::kHugePage;
  const auto lo = (reinterpret_cast<std::uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
  const auto hi = (reinterpret_cast<std::uintptr_t>(v.data() + v.capacity())) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  v.resize(n, value);
}

}  // namespace zs
