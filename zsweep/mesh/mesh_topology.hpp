// MeshTopology: the view-independent connectivity the sweeps need, built once per mesh.
// Unique faces with their one or two cells, cell→face, and the vertex→cell use sets.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/core/csr.hpp"
#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

using FaceId = std::uint32_t;
inline constexpr CellId kNoCell = std::numeric_limits<CellId>::max();

// Use sets: millions of rows on a large mesh, filled in parallel (BigVector: never zeroed first).
using UseSets = BasicCsr<BigVector<std::uint32_t>>;

struct MeshTopology {
  // Vertex ids of each face, ascending; faces are numbered in lexicographic order of these.
  BigVector<std::array<VertexId, 3>> faces;
  // The cells on either side; cells[1] == kNoCell marks a boundary face.
  BigVector<std::array<CellId, 2>> face_cells;
  // cell_faces[c][k] is the face of cell c opposite its local vertex k.
  BigVector<std::array<FaceId, 4>> cell_faces;
  // Cell use set of each vertex (ascending cell ids). A vertex's face use set is not kept: its
  // faces are those of its cells, and what the sweeps need of it (the farthest vertex) is the
  // same over either set.
  UseSets vertex_cells;
  // +1 or -1: the sign of each cell's volume, so its faces can be ordered outward. A
  // zero-volume cell has no sign of its own; it takes the one that orients it consistently
  // with a neighbour that has volume (through chains of zero-volume cells), so a flat cell on
  // the boundary says "enter" or "leave" as the cell behind it does (+1 when it has none).
  std::vector<std::int8_t> cell_orientation;
  std::size_t boundary_faces = 0;
  std::size_t nonmanifold_faces = 0;  // faces shared by more than two cells (first two kept)

  std::size_t face_count() const { return faces.size(); }
  bool is_boundary(FaceId f) const { return face_cells[f][1] == kNoCell; }
  std::size_t bytes() const;
  // The face opposite local vertex k of cell c, in the order whose normal points out of c.
  std::array<VertexId, 3> outward_face(const TetMesh& mesh, CellId c, int k) const;
};

// Linear-time in the mesh size and parallel: faces are bucketed by their smallest vertex, each
// bucket gathered from that vertex's use set and sorted; the result does not depend on the
// thread count. Requires a mesh that passed check_mesh.
MeshTopology build_topology(const TetMesh& mesh);

}  // namespace zs
