// Building TfPieces: the linear pieces of a transfer function and the bin table that finds the
// piece of a scalar in O(1).
#include "zsweep/optics/tf_pieces.hpp"

#include <cmath>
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
    return Piece{lo, hi, origin, v, {}, v, v, is_zero(v)};
  };
  pieces_.push_back(constant(-inf, tf.knots.front(), tf.knots.front(), tf.values.front()));
  for (std::size_t i = 0; i + 1 < tf.knots.size(); ++i) {
    const Optical& a = tf.values[i];
    const Optical& b = tf.values[i + 1];
    const double inv = 1.0 / (tf.knots[i + 1] - tf.knots[i]);
    const Optical slope{(b.r - a.r) * inv, (b.g - a.g) * inv, (b.b - a.b) * inv, (b.kappa - a.kappa) * inv};
    pieces_.push_back({tf.knots[i], tf.knots[i + 1], tf.knots[i], a, slope, a, b, is_zero(a) && is_zero(b)});
  }
  pieces_.push_back(constant(tf.knots.back(), inf, tf.knots.back(), tf.values.back()));
  // find() maps s ∈ [0,1] to bin floor(s·(kBins−1)); each bin starts at the lowest piece that
  // meets it, so find() only ever walks upwards from the bin's entry.
  bin_.resize(kBins);
  std::size_t p = 0;
  for (int k = 0; k < kBins; ++k) {
    const double s = static_cast<double>(k) / (kBins - 1);
    while (p + 1 < pieces_.size() && s >= pieces_[p].s_hi) ++p;
    bin_[k] = static_cast<std::uint32_t>(p);
  }
}

}  // namespace zs
