// Screen-bin culling: each set-up face is listed under every tile its snapped pixel bounds
// meet, once per frame. A face covering a tile pixel is always listed (the bounds are exact).
#pragma once

#include <vector>

#include "zsweep/core/csr.hpp"
#include "zsweep/raster/face_raster.hpp"
#include "zsweep/raster/view_setup.hpp"

namespace zs {

// Tiles must partition the W×H screen. Row t lists tile t's faces in ascending face id.
Csr bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height);

}  // namespace zs
