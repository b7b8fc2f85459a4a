// Cache geometries for valgrind's two-level simulator: the paper's MIPS R12000 and a modern
// core, named so reports can say exactly which caches the numbers describe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace zs {

struct CacheLevel {
  std::uint64_t size_bytes = 0;
  int associativity = 0;
  int line_bytes = 0;
  std::string valgrind_value() const;  // "size,assoc,line"
};

struct CacheGeometry {
  std::string name, description;
  CacheLevel i1, d1, ll;  // valgrind simulates L1 and one last level; `ll` plays the paper's L2
  std::vector<std::string> valgrind_args() const;  // --I1=... --D1=... --LL=...
  nlohmann::json json() const;
};

// "r12000": the brief's R12000 (32 KiB 2-way D1, 8 MiB 2-way L2, 128-byte lines, 64-byte I1 lines).
// "r12000-d32": the same with the R12000's real 32-byte primary data-cache lines.
// "modern": 48 KiB 12-way D1 and a 2 MiB 16-way per-core L2 as the last level, 64-byte lines.
const std::vector<CacheGeometry>& cache_geometries();

// Throws std::invalid_argument listing the known names.
const CacheGeometry& cache_geometry(const std::string& name);

// Valgrind needs a power-of-two number of sets and lines of at least 16 bytes; throws
// std::invalid_argument naming the level otherwise.
void check_cache_geometry(const CacheGeometry& g);

}  // namespace zs
