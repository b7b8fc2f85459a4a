// Rasterising one set-up face inside a pixel rectangle: exact int64 edge functions on
// snapped coordinates with the top-left rule, so faces sharing an edge never both cover a centre.
#pragma once

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstdint>

#include "zsweep/raster/fixed_point.hpp"
#include "zsweep/raster/pixel_rect.hpp"
#include "zsweep/raster/view_setup.hpp"

namespace zs {

// Pixels whose centres can lie inside the snapped triangle X, Y, clipped to `clip`.
[[gnu::always_inline]] inline PixelRect face_pixel_bounds(const std::int32_t (&X)[3], const std::int32_t (&Y)[3],
                                                          const PixelRect& clip) {
  const std::int64_t minx = std::min({X[0], X[1], X[2]}), maxx = std::max({X[0], X[1], X[2]});
  const std::int64_t miny = std::min({Y[0], Y[1], Y[2]}), maxy = std::max({Y[0], Y[1], Y[2]});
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
[[gnu::always_inline]] inline PixelRect face_pixel_bounds(const FaceSetup& f, const PixelRect& clip) {
  return face_pixel_bounds(f.X, f.Y, clip);
}

// The far path: the same rows from 128-bit edge functions (rare: extreme zooms only).
template <class Span>
void rasterize_far_face_spans(const FarFaceEdges& e, const PixelRect& r, Span&& span) {
  const std::int64_t px0 = pixel_centre(r.x0);
  for (int y = r.y0; y < r.y1; ++y) {
    Int128 v[3];
    for (int i = 0; i < 3; ++i) v[i] = Int128(e.a[i]) * px0 + Int128(e.b[i]) * pixel_centre(y) + e.c[i];
    const auto covered = [&] { return v[0] >= 0 && v[1] >= 0 && v[2] >= 0; };
    const auto step = [&] {
      for (int i = 0; i < 3; ++i) v[i] += Int128(e.a[i]) * kSubpixel;
    };
    int x = r.x0;
    for (; x < r.x1 && !covered(); ++x) step();
    const int begin = x;
    for (; x < r.x1 && covered(); ++x) step();
    if (x > begin) span(y, begin, x);
  }
}

// Pixels: a face at most this wide tests each centre of a row; wider ones divide (see below).
inline constexpr std::int64_t kNarrowFace = 8;

// Calls span(y, x_begin, x_end) for every row of `clip` holding pixel centres the face covers
// (a triangle's covered centres in a row are contiguous: where the three edges' bounds meet).
// `far`: the face's exact edges, read for faces tagged kFarFace. Always inlined, with its span
// body, into the caller's per-face function: a call per row would cost more than the row.
template <class Span>
[[gnu::always_inline]] inline void rasterize_face_spans(const FaceSetup& f, const PixelRect& clip, Span&& span,
                                                        const FarFaceEdges& far) {
  const PixelRect r = face_pixel_bounds(f, clip);
  if (r.empty()) return;
  if (f.tag & kFarFace) [[unlikely]] {
    assert(far.face == (f.tag & kFaceIdMask));
    rasterize_far_face_spans(far, r, span);
    return;
  }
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
  // Pixel k of a row (from the rectangle's first column) is inside edge i while
  // e + k·s ≥ 0, e the edge function at the row's first centre and s its step along x: a
  // bound from below where s > 0, from above where s < 0. One small division per bound and
  // row, exact, and cheaper than stepping pixel by pixel to the run's ends (two mispredicted
  // branches a row).
  const std::int64_t w = r.width();
  if (w <= kNarrowFace) {
    // A narrow face (most, on a large mesh): each centre of the row tested directly, without
    // branches: inside all three edges iff none of the three values is negative.
    for (int y = r.y0; y < r.y1; ++y) {
      std::int64_t e0 = row[0], e1 = row[1], e2 = row[2];
      std::uint32_t covered = 0;
      for (int k = 0; k < w; ++k) {
        covered |= std::uint32_t((e0 | e1 | e2) >= 0) << k;
        e0 += step_x[0];
        e1 += step_x[1];
        e2 += step_x[2];
      }
      if (covered) span(y, r.x0 + std::countr_zero(covered), r.x0 + std::bit_width(covered));
      row[0] += step_y[0];
      row[1] += step_y[1];
      row[2] += step_y[2];
    }
    return;
  }
  for (int y = r.y0; y < r.y1; ++y) {
    std::int64_t lo = 0, hi = w;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t e = row[i], s = step_x[i];
      if (s > 0) {
        if (e < 0) lo = std::max(lo, (-e + s - 1) / s);  // ⌈−e/s⌉
      } else if (s < 0) {
        hi = std::min(hi, e >= 0 ? e / -s + 1 : 0);  // ⌊e/|s|⌋ + 1
      } else if (e < 0) {
        hi = 0;  // an edge along x, with the whole row outside
      }
    }
    if (lo < hi) span(y, r.x0 + static_cast<int>(lo), r.x0 + static_cast<int>(hi));
    row[0] += step_y[0];
    row[1] += step_y[1];
    row[2] += step_y[2];
  }
}

// Calls visit(x, y) for every pixel of `clip` whose centre the face covers.
template <class Visit>
inline void rasterize_face(const FaceSetup& f, const PixelRect& clip, const FarFaceEdges& far, Visit&& visit) {
  rasterize_face_spans(
      f, clip,
      [&](int y, int x0, int x1) {
        for (int x = x0; x < x1; ++x) visit(x, y);
      },
      far);
}

// Depth and normalised scalar of the face at the centre of pixel (x, y), identical wherever
// and by whichever tile it is evaluated.
struct FaceSample {
  float depth, scalar;
};

// The planes of one face along one pixel row: the row's terms are formed once, and every
// sample is the same sequence of float operations as a direct evaluation, so the values do
// not depend on where a row starts (tile borders).
template <bool Orthographic>
struct FaceRow {
  float x_origin, q_row, p_row, qa, qx, pa, px;

  FaceSample at(int x) const {
    const float dx = (float(x) + 0.5f) - x_origin;
    const float q = (qa + qx * dx) + q_row;
    const float p = (pa + px * dx) + p_row;
    if constexpr (Orthographic) return {q, p};
    const float depth = 1.0f / q;
    return {depth, p * depth};
  }
};

// The planes of one face, with their reference point in pixels: formed once per face.
template <bool Orthographic>
struct FacePlanes {
  float x_origin, y_origin, qa, qx, qy, pa, px, py;

  explicit FacePlanes(const FaceSetup& f)
      : x_origin(static_cast<float>(plane_origin(f.X[0]))),
        y_origin(static_cast<float>(plane_origin(f.Y[0]))),
        qa(f.qa), qx(f.qx), qy(f.qy), pa(f.pa), px(f.px), py(f.py) {}
  FaceRow<Orthographic> row(int y) const {
    const float dy = (float(y) + 0.5f) - y_origin;
    return {x_origin, qy * dy, py * dy, qa, qx, pa, px};
  }
};

}  // namespace zs
