// EdgeIndex: the unique edges of a tet mesh, numbered in lexicographic order of (low, high) id.
// Subdivision hangs one midpoint on each; tests use it for exact edge and Euler counts.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "zsweep/core/csr.hpp"
#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

using EdgeId = std::uint64_t;
inline constexpr EdgeId kNoEdge = std::numeric_limits<EdgeId>::max();

// The six edges of a tet as pairs of local vertex indices, in the order subdivision uses.
inline constexpr std::array<std::array<int, 2>, 6> kTetEdges{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

struct EdgeIndex {
  // Row v holds, ascending, every w > v joined to v by an edge; the edge's id is its position in
  // `items`, so ids follow (v, w) lexicographically without storing pairs.
  Csr higher;

  std::size_t edge_count() const { return higher.items.size(); }
  // Binary search in the low vertex's row: rows are short (about 7 on tet meshes).
  EdgeId find(VertexId a, VertexId b) const;
  // Binary search over the rows; meant for checks, not inner loops.
  std::array<VertexId, 2> endpoints(EdgeId e) const;
};

// Linear-ish and parallel: edge uses are bucketed by low vertex with atomic counters, then each
// bucket is sorted and deduplicated, so the result does not depend on thread timing.
EdgeIndex build_edge_index(const TetMesh& mesh);

}  // namespace zs
