// Csr: a compressed list of lists (offsets + items), the layout of every use set.
// Row r is items[offsets[r] .. offsets[r+1]); built by counting, so no per-row allocation.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace zs {

// Items: the container of all rows' items, one after another.
template <class Items>
struct BasicCsr {
  std::vector<std::uint64_t> offsets{0};
  Items items;

  std::size_t rows() const { return offsets.size() - 1; }
  std::span<const typename Items::value_type> row(std::size_t r) const {
    return {items.data() + offsets[r], items.data() + offsets[r + 1]};
  }
  std::size_t bytes() const { return offsets.size() * sizeof(offsets[0]) + items.size() * sizeof(items[0]); }
};

using Csr = BasicCsr<std::vector<std::uint32_t>>;

}  // namespace zs
