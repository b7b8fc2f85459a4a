// Splitting hexahedra, voxels, wedges and pyramids (VTK corner order) into tetrahedra so that
// neighbouring cells agree on how their shared quad faces are cut: the mesh stays conforming.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

// The rule. Every quad face is cut along the diagonal through its smallest GLOBAL vertex id.
// Two cells sharing a quad see the same four ids, so they cut it the same way, whatever their
// local corner order; no neighbour information is needed. (Dompierre et al., "How to subdivide
// pyramids, prisms and hexahedra into tetrahedra", 1999.)
//
// The tets are the cone from the cell's smallest-id corner m over every face not containing
// m, each face triangulated as above. The faces around m are then cut along diagonals through m,
// which is exactly what the rule picks for them, so the result always satisfies the rule:
//   tetra → 1, pyramid → 2, wedge → 3, hexahedron/voxel → 6 tets,
// except that a hexahedron whose three far faces are all cut away from the corner o opposite
// m becomes the classic 5 tets (four corner tets and a central one), as a unit cube does.
//
// Orientation: for a convex cell whose corners follow VTK's order, every tet has positive
// signed volume (b-a)·((c-a)×(d-a)) > 0. VTK's wedge is the odd one: its base (0,1,2) faces
// AWAY from (3,4,5); a wedge given the other way round comes out with all tets negative.
// For a non-degenerate convex cell no tet is flat.
//
// A collapsed cell (a corner id repeated) yields only the tets whose four ids differ; the
// others would be flat. Each function appends to `out` and returns how many tets it appended.

// VTK_HEXAHEDRON (12): bottom 0,1,2,3 counter-clockwise seen from the top face 4,5,6,7.
std::size_t split_hexahedron(std::span<const VertexId, 8> ids, std::vector<Tet>& out);
// VTK_VOXEL (11): i varies fastest, then j, then k: (0,0,0),(1,0,0),(0,1,0),(1,1,0),...
std::size_t split_voxel(std::span<const VertexId, 8> ids, std::vector<Tet>& out);
// VTK_WEDGE (13): triangles 0,1,2 and 3,4,5; edges 0-3, 1-4, 2-5.
std::size_t split_wedge(std::span<const VertexId, 6> ids, std::vector<Tet>& out);
// VTK_PYRAMID (14): base 0,1,2,3 counter-clockwise seen from the apex 4.
std::size_t split_pyramid(std::span<const VertexId, 5> ids, std::vector<Tet>& out);

}  // namespace zs
