// TetMesh: points, one scalar per vertex and tetrahedra as four vertex indices.
// The input of every stage; checked once with check_mesh, never mutated by the renderer.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "zsweep/core/vec3.hpp"

namespace zs {

using VertexId = std::uint32_t;
using CellId = std::uint32_t;
using Tet = std::array<VertexId, 4>;

struct TetMesh {
  std::vector<Vec3> points;
  std::vector<double> scalars;  // one per point
  std::vector<Tet> tets;

  std::size_t vertex_count() const { return points.size(); }
  std::size_t cell_count() const { return tets.size(); }
};

// What check_mesh found. `error` is empty for a usable mesh; otherwise it names the first bad
// record ("tet 17: vertex index 9000 out of range (9000 vertices)"). Degenerate and inverted
// cells are counted, not rejected: real data has both.
struct MeshCheck {
  std::string error;
  std::size_t zero_volume_cells = 0;
  std::size_t negative_cells = 0;  // (b-a)·((c-a)×(d-a)) < 0
  std::size_t positive_cells = 0;
  bool ok() const { return error.empty(); }
};

MeshCheck check_mesh(const TetMesh& mesh);

Bounds mesh_bounds(const TetMesh& mesh);

struct ScalarRange {
  double lo = 0, hi = 0;
  // Maps a raw scalar to [0,1]; a constant field maps to 0.
  double normalise(double s) const { return hi > lo ? (s - lo) / (hi - lo) : 0.0; }
};
ScalarRange scalar_range(const TetMesh& mesh);

}  // namespace zs
