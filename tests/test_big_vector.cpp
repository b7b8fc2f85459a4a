#include <cstdint>

#include <catch2/catch.hpp>

#include "zsweep/core/big_vector.hpp"

TEST_CASE("a freed huge block serves the next frame's array of its size, and only that size", "[core]") {
  zs::HugeBlocks::release_all();
  constexpr std::size_t n = (std::size_t(3) << 20) / sizeof(float);  // 3 MiB: kept in 4 MiB blocks
  const float* first = nullptr;
  {
    zs::BigVector<float> a(n);
    a[n - 1] = 1.5f;
    first = a.data();
  }
  REQUIRE(zs::HugeBlocks::kept_bytes() == std::size_t(4) << 20);
  {
    zs::BigVector<float> b(n);  // same rounded size: the same block, its pages already mapped
    REQUIRE(b.data() == first);
    REQUIRE(zs::HugeBlocks::kept_bytes() == 0);
  }
  {
    zs::BigVector<std::uint64_t> c((std::size_t(5) << 20) / 8);  // another size drops what is kept
    REQUIRE(zs::HugeBlocks::kept_bytes() == 0);
  }
  REQUIRE(zs::HugeBlocks::kept_bytes() == std::size_t(6) << 20);
  zs::HugeBlocks::release_all();
  REQUIRE(zs::HugeBlocks::kept_bytes() == 0);
  {
    zs::BigVector<char> small(1000);  // below a huge page: ordinary allocation, never kept
  }
  REQUIRE(zs::HugeBlocks::kept_bytes() == 0);
}
