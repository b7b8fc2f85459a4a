// Rasterising one set-up face inside a pixel rectangle: exact int64 edge functions on
// snapped coordinates with the top-left rule, so faces sharing an edge never both cover a centre.
#pragma once

#include <algorithm>
#include <cstdint>

#include "zsweep/raster/fixed_point.hpp"
#include "zsweep/raster/view_setup.hpp"

namespace zs {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open [x0,x1) × [y0,y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  long long area() const { return static_cast<long long>(width()) * height(); }
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

// Pixels whose centres can lie inside the face's snapped triangle, clipped to `clip`.
inline PixelRect face_pixel_bounds(const FaceSetup& f, const PixelRect& clip) {
  const std::int64_t minx = std::min({f.X[0], f.X[1], f.X[2]}), maxx = std::max({f.X[0], f.X[1], f.X[2]});
  const std::int64_t miny = std::min({f.Y[0], f.Y[1], f.Y[2]}), maxy = std::max({f.Y[0], f.Y[1], f.Y[2]});
  // Centre of pixel i is i·S + S/2: the first i with centre ≥ min is ceil((min − S/2)/S).
  auto first = [](std::int64_t v) {
    const std::int64_t t = v - kSubpixel / 2;
    return static_cast<int>(t >= 0 ? (t + kSubpixel - 1) / kSubpixel : -((-t) / kSubpixel));
  };
  auto last = [](std::int64_t v) {
    const std::int64_t t = v - kSubpixel / 2;
    return static_cast<int>(t >= 0 ? t / kSubpixel : -((-t + kSubpixel - 1) / kSubpixel));
  };
  return {std::max(clip.x0, first(minx)), std::max(clip.y0, first(miny)), std::min(clip.x1, last(maxx) + 1),
          std::min(clip.y1, last(maxy) + 1)};
}

// Calls visit(x, y) for every pixel of `clip` whose centre the face covers.
template <class Visit>
inline void rasterize_face(const FaceSetup& f, const PixelRect& clip, Visit&& visit) {
  const PixelRect r = face_pixel_bounds(f, clip);
  if (r.empty()) return;
  std::int64_t step_x[3], step_y[3], row[3];
  const std::int64_t px0 = pixel_centre(r.x0), py0 = pixel_centre(r.y0);
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const std::int64_t dx = std::int64_t(f.X[j]) - f.X[i], dy = std::int64_t(f.Y[j]) - f.Y[i];
    // Equivalent to nudging every sample by (ε, ε²): exactly one face of any fan owns it.
    const std::int64_t bias = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
    row[i] = dx * (py0 - f.Y[i]) - dy * (px0 - f.X[i]) + bias;
    step_x[i] = -dy * kSubpixel;
    step_y[i] = dx * kSubpixel;
  }
  for (int y = r.y0; y < r.y1; ++y) {
    std::int64_t e0 = row[0], e1 = row[1], e2 = row[2];
    for (int x = r.x0; x < r.x1; ++x) {
      if ((e0 | e1 | e2) >= 0) visit(x, y);
      e0 += step_x[0];
      e1 += step_x[1];
      e2 += step_x[2];
    }
    row[0] += step_y[0];
    row[1] += step_y[1];
    row[2] += step_y[2];
  }
}

// Depth and normalised scalar of the face at the centre of pixel (x, y), identical wherever
// and by whichever tile it is evaluated.
struct FaceSample {
  float depth, scalar;
};
template <bool Orthographic>
inline FaceSample sample_face(const FaceSetup& f, int x, int y) {
  const float dx = (float(x) + 0.5f) - float(f.X[0]) * (1.0f / kSubpixel);
  const float dy = (float(y) + 0.5f) - float(f.Y[0]) * (1.0f / kSubpixel);
  const float q = f.qa + f.qx * dx + f.qy * dy;
  const float p = f.pa + f.px * dx + f.py * dy;
  if constexpr (Orthographic) return {q, p};
  const float depth = 1.0f / q;
  return {depth, p * depth};
}

}  // namespace zs
