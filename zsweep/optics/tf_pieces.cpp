// Building TfPieces: the canonical pieces of a transfer function, their kinds, and the cell table
// that finds the piece of a scalar in O(1).
#include "zsweep/optics/tf_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "zsweep/optics/canonical_pieces.hpp"

namespace zs {
namespace {

bool is_zero(const Optical& v) { return v.r == 0 && v.g == 0 && v.b == 0 && v.kappa == 0; }

PieceKind kind_of(const Optical& lo, const Optical& hi) {
  if (is_zero(lo) && is_zero(hi)) return PieceKind::Invisible;
  if (lo.kappa == 0 && hi.kappa == 0) return PieceKind::Emissive;
  if (lo.kappa == hi.kappa) return PieceKind::ConstantKappa;
  if (lo.r == hi.r && lo.g == hi.g && lo.b == hi.b) return PieceKind::ConstantEmission;
  return PieceKind::Linear;
}

TfPieces::Piece make_piece(double s_lo, double s_hi, double origin, double inv_width, const Optical& lo,
                           const Optical& hi) {
  const PieceKind kind = kind_of(lo, hi);
  return {s_lo, s_hi, origin, inv_width, lo, hi, hi.kappa - lo.kappa, kind == PieceKind::Invisible, kind};
}

// Knots closer than ~1e-308 would make the reciprocal ∞; such a piece is held at its front
// value (no finite-precision scalar lands strictly inside it anyway).
double inverse_width(double lo, double hi) {
  const double inv = 1.0 / (hi - lo);
  return std::isfinite(inv) ? inv : 0;
}

}  // namespace

const char* piece_kind_name(PieceKind kind) {
  switch (kind) {
    case PieceKind::Invisible: return "invisible";
    case PieceKind::Emissive: return "emissive";
    case PieceKind::ConstantKappa: return "constant-kappa";
    case PieceKind::ConstantEmission: return "constant-emission";
    case PieceKind::Linear: return "linear";
  }
  return "?";
}

TfPieces::TfPieces(const TransferFunction& tf) {
  const CanonicalPieces canonical = canonical_pieces(tf);
  knots_given_ = canonical.knots_before;
  ordered_ = canonical.canonical;
  const double inf = std::numeric_limits<double>::infinity();
  if (!ordered_) {
    // Every knot as given, each piece between consecutive ones, as find_slow's binary search
    // over them sees it.
    pieces_.push_back(make_piece(-inf, tf.knots.front(), tf.knots.front(), 0, tf.values.front(), tf.values.front()));
    for (std::size_t i = 0; i + 1 < tf.knots.size(); ++i)
      pieces_.push_back(make_piece(tf.knots[i], tf.knots[i + 1], tf.knots[i], inverse_width(tf.knots[i], tf.knots[i + 1]),
                                   tf.values[i], tf.values[i + 1]));
    pieces_.push_back(make_piece(tf.knots.back(), inf, tf.knots.back(), 0, tf.values.back(), tf.values.back()));
  } else {
    for (const LinearPiece& p : canonical.pieces) {
      const bool finite = std::isfinite(p.s_lo) && std::isfinite(p.s_hi);
      const double origin = std::isfinite(p.s_lo) ? p.s_lo : std::isfinite(p.s_hi) ? p.s_hi : 0;
      pieces_.push_back(make_piece(p.s_lo, p.s_hi, origin, finite ? inverse_width(p.s_lo, p.s_hi) : 0, p.lo, p.hi));
    }
    for (const Piece& p : pieces_) {
      if (!p.empty) continue;
      if (!invisible_.empty() && invisible_.back().hi == p.s_lo) invisible_.back().hi = p.s_hi;
      else invisible_.push_back({p.s_lo, p.s_hi});
    }
    for (const Piece& p : pieces_)
      if (p.kind == PieceKind::Emissive && p.lo.r == p.hi.r && p.lo.g == p.hi.g && p.lo.b == p.hi.b)
        uniform_emission_.push_back({p.s_lo, p.s_hi});
    if (!build_grid()) build_bins();
  }
  emission_only_ = true;
  for (const Piece& p : pieces_) emission_only_ &= p.kind == PieceKind::Invisible || p.kind == PieceKind::Emissive;
}

// Knots b₀ < … < b_m all within 1e-6 of a step of the grid b₀ + j·w, w the smallest gap: the
// cells are the grid's, extended to cover [0, 1] (where normalised scalars live), and each holds
// the piece of its centre, at least half a cell from any knot.
bool TfPieces::build_grid() {
  constexpr double kMaxCells = 4096, kOnGrid = 1e-6;
  const std::size_t m = pieces_.size() - 1;  // the knots: pieces_[1..m].s_lo
  if (m < 2) return false;
  const double b0 = pieces_[1].s_lo, bm = pieces_[m].s_lo;
  double w = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < m; ++i) w = std::min(w, pieces_[i + 1].s_lo - pieces_[i].s_lo);
  if (!(w > 0 && std::isfinite(w) && std::isfinite(b0) && std::isfinite(bm))) return false;
  for (std::size_t i = 1; i <= m; ++i) {
    const double x = (pieces_[i].s_lo - b0) / w;
    if (!(std::fabs(x - std::round(x)) <= kOnGrid)) return false;
  }
  const double before = std::ceil((b0 - std::min(0.0, b0)) / w);
  const double cells = before + std::ceil((std::max(1.0, bm) - b0) / w) + 1;
  if (!(cells <= kMaxCells)) return false;
  cell_origin_ = b0 - before * w;
  cell_inv_width_ = 1 / w;
  cells_ = cells;
  cell_piece_.resize(static_cast<std::size_t>(cells));
  for (std::size_t j = 0; j < cell_piece_.size(); ++j)
    cell_piece_[j] = static_cast<std::uint32_t>(find_slow(cell_origin_ + (static_cast<double>(j) + 0.5) * w));
  uniform_ = true;
  return true;
}

void TfPieces::build_bins() {
  // find() maps s ∈ [0,1] to bin floor(s·(kBins−1)). A bin holds its piece only when no knot
  // lies within half a bin of it, so that the rounding of s·(kBins−1) can never land a scalar
  // in a bin whose piece is not its own; the others answer by binary search.
  constexpr int kBins = 1024;
  cell_origin_ = 0;
  cell_inv_width_ = kBins - 1;
  cells_ = kBins;
  cell_piece_.resize(kBins);
  for (int k = 0; k < kBins; ++k) {
    const double lo = (k - 0.5) / (kBins - 1), hi = (k + 1.5) / (kBins - 1);
    const std::size_t p = find_slow(lo);
    cell_piece_[k] = find_slow(hi) == p && pieces_[p].s_hi > hi ? static_cast<std::uint32_t>(p) : kNearKnot;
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
