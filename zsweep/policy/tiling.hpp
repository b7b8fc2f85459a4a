// Tiling policies: how the screen is cut into rectangles that are swept independently.
// `uniform` X×Y (the paper's) and `adaptive` (recursive cost-balanced splits).
#pragma once

#include <string>
#include <vector>

#include "zsweep/raster/face_raster.hpp"

namespace zs {

struct TilingSpec {
  enum class Kind { Uniform, Adaptive } kind = Kind::Uniform;
  int nx = 16, ny = 16;        // uniform: columns × rows
  double max_share = 1.0 / 1024;  // adaptive: no tile above this share of the estimated cost

  // "16x16", "1x1", "adaptive", "adaptive:0.01"; throws listing the valid forms.
  static TilingSpec parse(const std::string& text);
  std::string name() const;
};

// X×Y rectangles covering W×H exactly, row-major; remainders spread one pixel at a time.
std::vector<PixelRect> uniform_tiles(int width, int height, int nx, int ny);

}  // namespace zs
