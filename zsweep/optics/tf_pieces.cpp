// Building TfPieces: the linear pieces of a transfer function and the bin table that finds the
// piece of a scalar in O(1).
#include "zsweep/optics/tf_pieces.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace zs {
namespace {

bool is_zero(const Optical& v) { return v.r == 0 && v.g == 0 && v.b == 0 && v.kappa == 0; }

}  // namespace

TfPieces::TfPieces(const TransferFunction& tf) {
  if (tf.knots.empty() || tf.knots.size() != tf.values.size())
    throw std::invalid_argument("transfer function has no control points or mismatched values");
  const double inf = std::numeric_limits<double>::infinity();
  auto constant = [](double lo, double hi, double origin, const Optical& v) {
    return Piece{lo, hi, origin, 0, v, v, 0, is_zero(v)};
  };
  pieces_.push_back(constant(-inf, tf.knots.front(), tf.knots.front(), tf.values.front()));
  for (std::size_t i = 0; i + 1 < tf.knots.size(); ++i) {
    const Optical& a = tf.values[i];
    const Optical& b = tf.values[i + 1];
    // Knots closer than ~1e-308 would make the reciprocal ∞; such a piece is held at its front
    // value (no finite-precision scalar lands strictly inside it anyway).
    double inv = 1.0 / (tf.knots[i + 1] - tf.knots[i]);
    if (!std::isfinite(inv)) inv = 0;
    pieces_.push_back({tf.knots[i], tf.knots[i + 1], tf.knots[i], inv, a, b, b.kappa - a.kappa, is_zero(a) && is_zero(b)});
  }
  pieces_.push_back(constant(tf.knots.back(), inf, tf.knots.back(), tf.values.back()));
  // find() maps s ∈ [0,1] to bin floor(s·(kBins−1)). A bin holds its piece only when no knot
  // lies within half a bin of it, so that the rounding of s·(kBins−1) can never land a scalar
  // in a bin whose piece is not its own; the others answer by binary search.
  bin_.resize(kBins);
  for (int k = 0; k < kBins; ++k) {
    const double lo = (k - 0.5) / (kBins - 1), hi = (k + 1.5) / (kBins - 1);
    const std::size_t p = find_slow(lo);
    bin_[k] = find_slow(hi) == p && pieces_[p].s_hi > hi ? static_cast<std::uint32_t>(p) : kNearKnot;
  }
}

std::size_t TfPieces::find_slow(double s) const {
  // The last piece whose lower bound is ≤ s (piece 0's is −∞); NaN compares false: piece 0.
  std::size_t lo = 0, hi = pieces_.size() - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (pieces_[mid].s_lo <= s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

}  // namespace zs
