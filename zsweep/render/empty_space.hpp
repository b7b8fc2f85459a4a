// EmptySpace: what a transfer function lets the sweep leave out. Cells it makes invisible (their
// scalar range lies in a run of pieces where E ≡ 0 and κ ≡ 0) are not rendered; cells whose range
// lies in one piece of constant emission and no absorption are merged, per piece, into one region
// whose inner faces are not projected.
//
// A ray through invisible cells integrates L = 0, T = 1 there, so the image is that of the
// visible cells alone: a mesh whose boundary is the mesh's boundary where visible cells meet it,
// plus every face between a visible and an invisible cell. The sweep renders that mesh exactly as
// it renders any non-convex one — boundary faces oriented outward from their (visible) cell say
// enter or leave, the crossing count integrates only inside, and near-tied entries are ordered by
// the chain of visible cells — so faces with no visible cell are never set up or projected.
//
// Inside a piece of constant E and κ ≡ 0 a segment's light is E·ℓ, T = 1, whatever its end
// scalars, so the segments of a run of such cells add up to one segment from where the ray enters
// the run to where it leaves it. Such cells take their piece's region label in place of their id;
// a face between two cells of one region has no visible side of its own and is not projected, and
// the chain of cells orders near-tied entries by region as by cell (a region is not convex: a ray
// may leave one through a boundary face and re-enter it through another, which the crossing
// count, not the chain, then decides).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/optics/tf_pieces.hpp"
#include "zsweep/render/scene.hpp"

namespace zs {

// Region labels count down from below the sweep's own sentinels (kNoCell and the one below it),
// so they never meet a cell id: the label of the i-th uniform-emission piece.
constexpr CellId uniform_region_label(std::size_t i) { return kNoCell - 2 - static_cast<CellId>(i); }

struct EmptySpace {
  // The visible region's two cells of each face, invisible ones replaced by kNoCell, cells of a
  // uniform region by its label, and a visible one first: {c, d} two sides, {c, kNoCell} a face of
  // the region's boundary, {kNoCell, kNoCell} a face with no visible side (both cells invisible,
  // or both in one uniform region). Empty when nothing is skipped (the mesh's own face_cells then
  // serve).
  BigVector<std::array<CellId, 2>> face_cells;
  BigVector<std::uint8_t> hidden;  // per cell, when active: 1 if invisible
  std::size_t cells_skipped = 0;  // invisible cells
  std::size_t cells_merged = 0;   // cells in uniform-emission regions
  std::size_t faces_skipped = 0;  // faces with no visible side: not set up, not projected
  bool active() const { return cells_skipped > 0 || cells_merged > 0; }
};

// Parallel over cells and faces. A cell is invisible (or uniform) when the smallest and largest
// normalised scalar of its vertices lie in one closed interval of TfPieces::invisible() (or
// TfPieces::uniform_emission()): inside a cell the scalar is linear, so every point of it maps
// there, and so does every segment between two of its faces.
EmptySpace find_empty_space(const Scene& scene, const MeshTopology& topo, const TfPieces& pieces);
EmptySpace find_empty_space(const Scene& scene, const MeshTopology& topo);  // pieces of scene.tf

}  // namespace zs
