// Seeded synthetic tet meshes for tests and benchmarks: analytic fields on grids, a homogeneous
// cube, a convex ball and a non-convex two-part mesh with a tunnel.
#pragma once

#include <cstdint>

#include "datasets/hex_grid.hpp"
#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

enum class GridField { Gaussians, MarschnerLobb };

struct GridFieldSpec {
  int nx = 16, ny = 16, nz = 16;  // hexes per axis
  Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
  HexSplit split = HexSplit::Five;
  // Both fields are evaluated at the (jittered) vertex mapped affinely from [lo,hi] to [-1,1]^3.
  GridField field = GridField::Gaussians;
  int gaussians = 4;
  // Largest displacement per axis, as a fraction of the cell size, in [0, 0.45]. Boundary
  // vertices move only within their box face (or edge), so the box stays exactly convex.
  double jitter = 0;
  std::uint64_t seed = 1;
};

// Same spec, same bytes: all randomness is SplitMix64 (the field values also go through libm's
// sin/cos/exp, which are deterministic for one platform). Every tet is positively oriented:
// where jitter would squash a tet below 1/10 of its unjittered volume, its vertices' jitter is
// halved until none does. Throws std::invalid_argument on a bad spec.
TetMesh generate_grid_field(const GridFieldSpec& spec);

// n^3 hexes over [-size/2, size/2]^3, constant scalar 0.5: total volume is exactly size^3 when n
// and size are powers of two.
TetMesh generate_cube(int n, double size, HexSplit split = HexSplit::Five);

// n^3 hexes (n even, >= 2) over [-1,1]^3 blown up radially, p -> R p |p|_inf / |p|_2, so cube
// shells become sphere shells and boundary vertices lie on the sphere of `radius`. The mirrored
// 6-tet split cuts every boundary quad along its convex diagonal, so the mesh is convex: every
// boundary face's plane has all vertices on one side, to rounding (checked for n <= 64; the
// tests check n <= 12). Scalar 1 - r/R: 1 at the centre, 0 on the surface.
TetMesh generate_ball(int n, double radius);

// Two disjoint unit cubes of n^3 hexes each (n >= 3, 5 tets per hex), side by side along x with a
// one-hex gap, centred at the origin: the first has a square tunnel along x, the second an
// L-shaped cross section (a notch along x). Unused grid vertices are dropped, the rest keep grid
// order. Scalar: 0.5 (1 + sin(pi x) cos(pi y) cos(pi z)), in [0,1].
TetMesh generate_nonconvex(int n);

}  // namespace zs
