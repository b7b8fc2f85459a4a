// TileCost: the adaptive tiling's cost model, time ≈ per_pixel·area + per_face·faces +
// per_entry·entries, and its least-squares fit to measured tile times.
#pragma once

#include <vector>

namespace zs {

struct TileCost {
  // Seconds per unit, fitted on this project's 2-core machine (Post and SPX2, 1024², 32x32
  // uniform tiles, 1 thread); refit with fit_tile_cost for another machine.
  double per_pixel = 1.0e-8;
  double per_face = 5.0e-8;
  double per_entry = 7.0e-8;

  double operator()(double area, double faces, double entries) const {
    return per_pixel * area + per_face * faces + per_entry * entries;
  }
};

struct TileSample {
  double area, faces, entries, seconds;
};

// Non-negative least squares over the three weights (an active-set solve of the 3×3 normal
// equations); returns the default model when the samples cannot determine it.
TileCost fit_tile_cost(const std::vector<TileSample>& samples);

}  // namespace zs
