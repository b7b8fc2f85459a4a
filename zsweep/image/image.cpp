#include "zsweep/image/image.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

namespace zs {

std::uint64_t image_hash(const Image& image) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      h ^= (v >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  mix(static_cast<std::uint32_t>(image.width));
  mix(static_cast<std::uint32_t>(image.height));
  for (float f : image.rgba) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    mix(bits);
  }
  return h;
}

ImageDiff compare_images(const Image& a, const Image& b, bool clamp) {
  assert(a.width == b.width && a.height == b.height);
  ImageDiff d;
  double sum_sq = 0;
  for (std::size_t p = 0; p < a.pixel_count(); ++p) {
    double worst = 0;
    for (int c = 0; c < 4; ++c) {
      double x = a.rgba[p * 4 + c], y = b.rgba[p * 4 + c];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        ++d.non_finite;
        worst = std::numeric_limits<double>::infinity();
        continue;
      }
      if (clamp) {
        x = std::clamp(x, 0.0, 1.0);
        y = std::clamp(y, 0.0, 1.0);
      }
      const double e = std::fabs(x - y);
      worst = std::max(worst, e);
      sum_sq += e * e;
    }
    d.max_abs = std::max(d.max_abs, worst);
    if (worst > 1.0 / 255.0) ++d.pixels_over_1_255;
  }
  const double n = 4.0 * static_cast<double>(std::max<std::size_t>(1, a.pixel_count()));
  d.rmse = std::sqrt(sum_sq / n);
  d.psnr = d.rmse > 0 ? 20.0 * std::log10(1.0 / d.rmse) : std::numeric_limits<double>::infinity();
  return d;
}

}  // namespace zs
