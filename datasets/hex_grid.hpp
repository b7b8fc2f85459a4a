// Conforming tetrahedralisation of a structured hex grid (vertex (i,j,k), hex (i,j,k) spanning
// [i,i+1]x[j,j+1]x[k,k+1]): the 5- and 6-tet splits every synthetic generator builds on.
#pragma once

#include <cstddef>
#include <vector>

#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

enum class HexSplit {
  // SOURCES.md's rule: 4 corner tets + a centre tet, alternating with the parity of i+j+k so the
  // face diagonals of neighbours agree (all diagonals join vertices of odd i+j+k).
  Five,
  // Kuhn/Freudenthal: 6 tets around the main diagonal from local (0,0,0) to (1,1,1); every hex
  // is the same translate, hence conforming.
  Six,
  // Kuhn with each hex's main diagonal pointing away from the grid centre (mirrored per octant,
  // conforming because the mirror planes are grid planes: needs even nx, ny, nz). Each boundary
  // quad is then cut from its corner nearest the centre, the convex cut once the grid is blown
  // up radially onto a sphere.
  SixMirrored,
};

int tets_per_hex(HexSplit split);

struct GridDims {
  int nx = 1, ny = 1, nz = 1;  // hexes per axis

  std::size_t vertex_count() const { return std::size_t(nx + 1) * (ny + 1) * (nz + 1); }
  std::size_t hex_count() const { return std::size_t(nx) * ny * nz; }
  VertexId vertex(int i, int j, int k) const {
    return static_cast<VertexId>(i + std::size_t(nx + 1) * (j + std::size_t(ny + 1) * k));
  }
};

// The tets of hex (i,j,k), written to out[0 .. tets_per_hex). Oriented positively for any
// placement that maps grid index space to space by positive per-axis scaling (checked exactly
// on integer grid coordinates, not on floating-point positions).
void hex_tets(const GridDims& dims, HexSplit split, int i, int j, int k, Tet* out);

// All hexes; hex i + nx (j + ny k) owns tets [h * tets_per_hex, (h+1) * tets_per_hex).
// Throws std::invalid_argument on non-positive counts or odd counts for SixMirrored.
std::vector<Tet> hex_grid_tets(const GridDims& dims, HexSplit split);

// The grid placed over the axis-aligned box [lo, hi] (hi > lo on every axis), vertex (i,j,k) at
// index dims.vertex(i,j,k); boundary coordinates are exactly lo or hi. Scalars are all zero.
TetMesh box_grid_mesh(const GridDims& dims, const Vec3& lo, const Vec3& hi, HexSplit split);

}  // namespace zs
