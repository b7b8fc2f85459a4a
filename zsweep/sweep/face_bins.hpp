// Screen-bin culling: each drawn face is listed under every tile its snapped pixel bounds
// meet, once per frame. A face covering a tile pixel is always listed (the bounds are exact).
#pragma once

#include <cstdint>
#include <vector>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/core/own_line.hpp"
#include "zsweep/raster/face_raster.hpp"
#include "zsweep/raster/pixel_rect.hpp"
#include "zsweep/raster/view_setup.hpp"

namespace zs {

// The faces of each tile as sweep keys (depth_key of their nearest depth and id), held per
// chunk of consecutive face ids: binning reads each face once, and a chunk's keys are placed by
// tile in a buffer that stays in cache, so nothing needs every chunk counted first. Keys rather
// than ids, so a tile's sweep reads its faces' depths from its list instead of gathering them
// from the frame's arrays; unzeroed, every key is written.
struct FaceBins {
  static constexpr std::size_t kChunkFaces = std::size_t(1) << 16;
  std::size_t tiles = 0, chunks = 0;
  std::vector<BigVector<std::uint64_t>> chunk_keys;  // per chunk: its keys by tile, ascending id within
  std::vector<std::uint32_t> chunk_offsets;          // per chunk: tiles + 1 offsets into its keys

  // What a binning worker fills per chunk before placing it, kept with the bins so that a later
  // frame writes into memory an earlier one faulted in, instead of a fresh allocation per chunk.
  struct Listed {
    std::uint32_t tile;
    std::uint64_t key;
  };
  struct Scratch {
    std::vector<Listed> listed;                // the chunk's (tile, key) pairs in face order
    std::vector<std::uint32_t> stamp, count;   // per tile: last face listed; then the counting sort
  };
  std::vector<OwnLine<Scratch>> scratch;       // per binning worker

  // Tile t's keys appended to `keys` in ascending face id.
  template <class Keys>
  void append_tile(std::size_t t, Keys& keys) const {
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::uint32_t* off = &chunk_offsets[c * (tiles + 1)];
      keys.insert(keys.end(), chunk_keys[c].begin() + off[t], chunk_keys[c].begin() + off[t + 1]);
    }
  }
  std::size_t size() const;   // keys over all tiles
  std::size_t bytes() const;  // capacities of the keys and offsets
  std::size_t scratch_bytes() const;  // capacities of the workers' scratch
};

// Tiles must partition the W×H screen. Reuses the arrays of `bins` (a Renderer's frames after
// the first allocate nothing here once their chunks have met their largest view). Returns how
// many faces with a visible side are not drawn (count_undrawn_faces).
std::size_t bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height, FaceBins& bins);

}  // namespace zs
