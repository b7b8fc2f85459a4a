// Snapped screen coordinates: 8 sub-pixel bits, the exact integers every coverage decision
// (edge function, top-left rule, face orientation) is made on. Pixel centres are exact too.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace zs {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = 1 << kSubpixelBits;
// Guard band: coordinates are clamped to ±2^21 pixels so edge functions fit in int64
// (|dx·dy| < 2^(2·(21+8)+1) = 2^59). Only extreme zooms reach it.
inline constexpr double kGuardPixels = double(1 << 21);

inline std::int32_t snap(double pixels) {
  // Round to nearest, ties to even (lrint under the default rounding mode): one instruction.
  return static_cast<std::int32_t>(std::lrint(std::clamp(pixels, -kGuardPixels, kGuardPixels) * kSubpixel));
}
// The snapped position of the centre of pixel column or row i.
constexpr std::int64_t pixel_centre(int i) { return std::int64_t(i) * kSubpixel + kSubpixel / 2; }

// Twice the signed area of the snapped triangle; in y-down screen space, > 0 means the
// vertices run clockwise on screen.
constexpr std::int64_t area2(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx,
                             std::int64_t cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace zs
