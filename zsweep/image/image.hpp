// Image: float RGBA, row-major, row 0 at the top. Colour is premultiplied radiance, alpha is
// 1 − transmittance; nothing is quantised until an 8-bit file is written.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "zsweep/core/big_vector.hpp"

namespace zs {

struct Image {
  int width = 0, height = 0;
  BigVector<float> rgba;  // 4 floats per pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0.0f) {}
  // Not zeroed, for a caller that writes every pixel: a renderer's frame, whose 16 MB at 1024²
  // cost ~45 ms of zeroing and first-touch faults on one thread (SPX's set-up: 0.047 → 0.002 s).
  static Image for_overwrite(int w, int h) {
    Image image;
    image.width = w;
    image.height = h;
    image.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    return image;
  }
  float* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const float* pixel(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
};

// 64-bit FNV-1a over the exact float bits: equal hashes mean bitwise-equal images.
std::uint64_t image_hash(const Image& image);

struct ImageDiff {
  double max_abs = 0;   // over all pixels and the four channels
  double rmse = 0;      // over all pixels and the four channels
  double psnr = 0;      // 20·log10(1/rmse), peak 1; +inf for identical images
  std::size_t pixels_over_1_255 = 0;  // pixels with any channel off by more than 1/255
  std::size_t non_finite = 0;         // NaN or Inf values in either image
};

// Images must have the same size (asserted); colours are clamped to [0,1] as an 8-bit write
// would see them only if `clamp` is set.
ImageDiff compare_images(const Image& a, const Image& b, bool clamp = false);

}  // namespace zs
