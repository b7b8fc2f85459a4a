// Stable LSD radix sort of 64-bit keys by their high 32 bits: a tile's sweep order. Keys with
// equal high words keep their input order, so keys listed in ascending low word (a bin's faces
// in id order) come out fully sorted, as std::sort would leave them, without its branch
// mispredictions (~half of a comparison sort's compares go the unpredictable way).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace zs {

// Precondition: keys with equal high words are in ascending order (then the result is the
// one sorted order of distinct keys). `scratch` is reused between calls; its contents are
// unspecified afterwards.
inline void radix_sort_by_high_word(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& scratch) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  constexpr int kShifts[] = {32, 43, 54};  // 11 + 11 + 10 bits
  const std::size_t n = keys.size();
  if (n < 512) {  // below this the three histograms cost more than they save
    std::sort(keys.begin(), keys.end());
    return;
  }
  std::array<std::array<std::uint32_t, kBuckets>, 3> count{};
  for (std::uint64_t k : keys)
    for (int d = 0; d < 3; ++d) ++count[d][(k >> kShifts[d]) & (kBuckets - 1)];
  scratch.resize(n);
  std::uint64_t* from = keys.data();
  std::uint64_t* to = scratch.data();
  for (int d = 0; d < 3; ++d) {
    std::array<std::uint32_t, kBuckets>& c = count[d];
    const std::uint32_t first = static_cast<std::uint32_t>((from[0] >> kShifts[d]) & (kBuckets - 1));
    if (c[first] == n) continue;  // every key has this digit: the pass would copy
    std::uint32_t at = 0;
    for (std::uint32_t& b : c) at += std::exchange(b, at);
    for (std::size_t i = 0; i < n; ++i) to[c[(from[i] >> kShifts[d]) & (kBuckets - 1)]++] = from[i];
    std::swap(from, to);
  }
  if (from != keys.data()) keys.swap(scratch);
}

}  // namespace zs
