// Screen-bin culling: each drawn face is listed under every tile its snapped pixel bounds
// meet, once per frame. A face covering a tile pixel is always listed (the bounds are exact).
#pragma once

#include <cstdint>
#include <vector>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/core/csr.hpp"
#include "zsweep/raster/face_raster.hpp"
#include "zsweep/raster/pixel_rect.hpp"
#include "zsweep/raster/view_setup.hpp"

namespace zs {

// Row t: tile t's faces as sweep keys (depth_key of face_near and id), in ascending face id.
// Keys rather than ids, so a tile's sweep reads its faces' depths from one contiguous row
// instead of gathering them from the frame's arrays; unzeroed, every key is written.
using FaceBins = BasicCsr<BigVector<std::uint64_t>>;

// Tiles must partition the W×H screen.
FaceBins bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height);
// The same bins written into `bins`, reusing its arrays and `cursors` (the counting sort's
// per-chunk, per-tile counters): a Renderer's frames after the first allocate nothing here.
// Returns how many faces with a visible side are not drawn (count_undrawn_faces).
std::size_t bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height, FaceBins& bins,
               std::vector<std::uint64_t>& cursors);

}  // namespace zs
