// The double-precision brute-force reference: per pixel, every cell the ray crosses (found
// by projecting each cell's bounding box), integrated with reference_segment. Ground truth.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "zsweep/image/image.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/render/scene.hpp"

namespace zs {

struct ReferenceOptions {
  double rel_tol = 1e-10;  // per segment integral
  int threads = 0;         // 0: all cores
  // Called between bands of rows with the fraction done; not on any per-pixel path.
  std::function<void(double)> progress;
  // When set, receives the unrounded double RGBA per pixel (row-major, 4 per pixel): the
  // float image cannot show errors below ~6e-8 relative.
  std::vector<double>* rgba_double = nullptr;
};

struct ReferenceStats {
  std::uint64_t segments = 0;         // cell intervals of positive length integrated
  std::uint64_t overlaps_clipped = 0; // intervals overlapping an earlier one (coplanar rays)
  std::uint64_t max_cells_per_ray = 0;
};

Image render_reference(const Scene& scene, const Camera& camera, const ReferenceOptions& options = {},
                       ReferenceStats* stats = nullptr);

}  // namespace zs
