#include "zsweep/policy/tile_cost.hpp"

#include <array>
#include <cmath>

namespace zs {
namespace {

// Solves the normal equations restricted to the weights marked active; false when singular.
bool solve_active(const double ata[3][3], const double atb[3], const std::array<bool, 3>& active,
                  std::array<double, 3>& w) {
  int idx[3], n = 0;
  for (int i = 0; i < 3; ++i)
    if (active[i]) idx[n++] = i;
  double m[3][4] = {};
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) m[r][c] = ata[idx[r]][idx[c]];
    m[r][n] = atb[idx[r]];
  }
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[piv][c])) piv = r;
    if (!(std::fabs(m[piv][c]) > 1e-300)) return false;
    for (int k = 0; k <= n; ++k) std::swap(m[c][k], m[piv][k]);
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (int k = c; k <= n; ++k) m[r][k] -= f * m[c][k];
    }
  }
  w = {0, 0, 0};
  for (int r = 0; r < n; ++r) w[idx[r]] = m[r][n] / m[r][r];
  return true;
}

}  // namespace

TileCost fit_tile_cost(const std::vector<TileSample>& samples) {
  if (samples.size() < 3) return {};
  // Columns are scaled to unit RMS so the 3×3 system is well conditioned.
  double scale[3] = {0, 0, 0};
  for (const TileSample& s : samples) {
    scale[0] += s.area * s.area;
    scale[1] += s.faces * s.faces;
    scale[2] += s.entries * s.entries;
  }
  for (double& v : scale) v = v > 0 ? std::sqrt(v / samples.size()) : 1.0;
  double ata[3][3] = {}, atb[3] = {};
  for (const TileSample& s : samples) {
    const double x[3] = {s.area / scale[0], s.faces / scale[1], s.entries / scale[2]};
    for (int i = 0; i < 3; ++i) {
      atb[i] += x[i] * s.seconds;
      for (int j = 0; j < 3; ++j) ata[i][j] += x[i] * x[j];
    }
  }
  // Drop the most negative weight until all are non-negative (three weights: at most 3 rounds).
  std::array<bool, 3> active{true, true, true};
  std::array<double, 3> w{};
  for (int round = 0; round < 3; ++round) {
    if (!solve_active(ata, atb, active, w)) return {};
    int worst = -1;
    for (int i = 0; i < 3; ++i)
      if (active[i] && w[i] < 0 && (worst < 0 || w[i] < w[worst])) worst = i;
    if (worst < 0) break;
    active[worst] = false;
  }
  TileCost c{w[0] / scale[0], w[1] / scale[1], w[2] / scale[2]};
  if (!(c.per_pixel + c.per_face + c.per_entry > 0)) return {};
  return c;
}

}  // namespace zs
