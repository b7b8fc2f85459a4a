// The named cache geometries. The modern one stands for a current x86 core's L1D and private
// L2 (e.g. Golden Cove's 48 KiB 12-way L1D; 2 MiB 16-way L2 as on Raptor Cove).
#include "counters/cache_geometry.hpp"

#include <bit>
#include <stdexcept>

namespace zs {

std::string CacheLevel::valgrind_value() const {
  return std::to_string(size_bytes) + "," + std::to_string(associativity) + "," + std::to_string(line_bytes);
}

std::vector<std::string> CacheGeometry::valgrind_args() const {
  return {"--I1=" + i1.valgrind_value(), "--D1=" + d1.valgrind_value(), "--LL=" + ll.valgrind_value()};
}

nlohmann::json CacheGeometry::json() const {
  auto level = [](const CacheLevel& c) {
    return nlohmann::json{{"size_bytes", c.size_bytes}, {"associativity", c.associativity}, {"line_bytes", c.line_bytes}};
  };
  return {{"name", name}, {"description", description}, {"I1", level(i1)}, {"D1", level(d1)}, {"LL", level(ll)}};
}

const std::vector<CacheGeometry>& cache_geometries() {
  static const std::vector<CacheGeometry> all{
      {"r12000", "MIPS R12000 as in the paper's Origin 3000: 32 KiB 2-way L1 data, 8 MiB 2-way L2, 128-byte lines",
       {32768, 2, 64}, {32768, 2, 128}, {8388608, 2, 128}},
      {"r12000-d32", "MIPS R12000 with its real 32-byte L1 data lines: 32 KiB 2-way L1 data, 8 MiB 2-way L2 (128-byte lines)",
       {32768, 2, 64}, {32768, 2, 32}, {8388608, 2, 128}},
      {"modern", "modern x86 core: 48 KiB 12-way L1 data, 2 MiB 16-way private L2 as last level, 64-byte lines",
       {32768, 8, 64}, {49152, 12, 64}, {2097152, 16, 64}},
  };
  return all;
}

const CacheGeometry& cache_geometry(const std::string& name) {
  std::string known;
  for (const CacheGeometry& g : cache_geometries()) {
    if (g.name == name) return g;
    known += (known.empty() ? "" : ", ") + g.name;
  }
  throw std::invalid_argument("unknown cache geometry '" + name + "' (valid: " + known + ")");
}

void check_cache_geometry(const CacheGeometry& g) {
  auto check = [&](const CacheLevel& c, const char* level) {
    const bool ok = c.associativity > 0 && c.line_bytes >= 16 && std::has_single_bit(static_cast<unsigned>(c.line_bytes)) &&
                    c.size_bytes % (std::uint64_t(c.associativity) * c.line_bytes) == 0 &&
                    std::has_single_bit(c.size_bytes / (std::uint64_t(c.associativity) * c.line_bytes));
    if (!ok)
      throw std::invalid_argument("cache geometry '" + g.name + "': " + level + " " + c.valgrind_value() +
                                  " needs a power-of-two line of at least 16 bytes and a power-of-two number of sets");
  };
  check(g.i1, "I1");
  check(g.d1, "D1");
  check(g.ll, "LL");
}

}  // namespace zs
