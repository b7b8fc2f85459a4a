// Snapped screen coordinates: 16 sub-pixel bits, the exact integers every coverage decision
// (edge function, top-left rule, face orientation) is made on. Pixel centres are exact too.
// Coverage is decided on the snapped triangle and depth on the exact planes, so a pixel centre
// between a face's exact and snapped edges is sampled from the wrong face; where a face is seen
// nearly edge-on (or is a clipped sliver) that face's depth differs a lot, and 1/65536 pixel
// makes that window 256 times narrower than 8 bits did.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace zs {

inline constexpr int kSubpixelBits = 16;
inline constexpr std::int64_t kSubpixel = 1 << kSubpixelBits;
// Guard band: within ±2^13 pixels edge functions fit in int64 (|dx·dy| < 2^(2·(13+16)+2) =
// 2^60, and an edge function sums two such products). A face with a vertex beyond it (extreme
// zooms) keeps clamped coordinates for its bounds and is covered by exact 128-bit edge functions
// on coordinates snapped up to ±2^40 pixels (FarFaceEdges); only beyond that are vertices moved.
inline constexpr double kGuardPixels = double(1 << 13);
inline constexpr double kFarPixels = double(1ll << 40);
__extension__ typedef __int128 Int128;

inline bool beyond_guard(double pixels) { return !(std::fabs(pixels) <= kGuardPixels); }
inline std::int64_t snap_far(double pixels) {
  return std::llrint(std::clamp(pixels, -kFarPixels, kFarPixels) * kSubpixel);
}
// The planes' reference point: the snapped vertex 0 rounded down to 1/256 pixel, which within
// the guard band is exact in float wherever the planes are evaluated.
inline constexpr int kPlaneOriginShift = kSubpixelBits - 8;
static_assert(kGuardPixels * 256 < double(1 << 24), "plane origins must be exact in float");
constexpr double plane_origin(std::int32_t v) { return double(v >> kPlaneOriginShift) * (1.0 / 256); }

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
