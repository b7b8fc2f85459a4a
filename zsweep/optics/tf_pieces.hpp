// TfPieces: a transfer function cut into its linear pieces with an O(1) lookup, and the walk
// that splits a segment at the knots it crosses; shared by every segment integrator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

class TfPieces {
 public:
  // One linear piece: value(s) = lo·(1 − u) + hi·u with u = (s − origin)·inv_width ∈ [0, 1]:
  // the convex form, so a value is never negative (E, κ ≥ 0 at the knots) and is the knot's own
  // value at u = 0 and u = 1, whatever the magnitudes (base + slope·d cancels to ±1e-16·base
  // at a knot where the value falls to 0). The first and last pieces are the constant
  // extensions to ∓∞ (inv_width 0, so u = 0); origin is finite everywhere.
  struct Piece {
    double s_lo, s_hi, origin, inv_width;
    Optical lo, hi;
    double dkappa;  // hi.kappa − lo.kappa: κ(u) = lo.kappa + dkappa·u is ≥ 0 too (rounding is
                    // monotone: fl(dkappa·u) ≥ fl(hi − lo) ≥ −lo), two operations fewer
    bool empty;     // E and κ zero throughout: contributes nothing

    double kappa(double u) const { return lo.kappa + dkappa * u; }
    // u of a scalar s in [s_lo, s_hi]; the clamp catches rounding just past the upper knot.
    double u_of(double s) const {
      const double u = (s - origin) * inv_width;
      return u < 1 ? u : 1;
    }
    Optical at(double u) const {
      const double v = 1 - u;
      return {lo.r * v + hi.r * u, lo.g * v + hi.g * u, lo.b * v + hi.b * u, lo.kappa * v + hi.kappa * u};
    }
  };

  explicit TfPieces(const TransferFunction& tf);

  // Index of the piece holding s (a knot belongs to the piece above it). Any s, NaN included,
  // gives a valid index. Inside [0,1] away from knots it is one table load: the bin's piece.
  std::size_t find(double s) const {
    if (s >= 0 && s <= 1) {
      const std::uint32_t entry = bin_[static_cast<std::size_t>(s * (kBins - 1))];
      if (entry < kNearKnot) return entry;
    }
    return find_slow(s);
  }
  Optical value(std::size_t p, double s) const { return pieces_[p].at(pieces_[p].u_of(s)); }
  const Piece& operator[](std::size_t p) const { return pieces_[p]; }
  std::size_t size() const { return pieces_.size(); }

 private:
  static constexpr int kBins = 1024;
  static constexpr std::uint32_t kNearKnot = 0x80000000u;  // flag: bin too close to a knot
  std::size_t find_slow(double s) const;

  std::vector<Piece> pieces_;
  std::vector<std::uint32_t> bin_;  // piece of bin floor(s·(kBins−1)), or kNearKnot
};

// Light of a segment crossing at least one knot (piece p0 holds s0, p1 holds s1): split
// at every knot strictly between s0 and s1 and composited front to back. Kept out of line so
// that the one-piece path below stays short (inlined together, GCC merged the two kernel calls
// into this loop, with spills, and the one-piece case got 20% slower).
template <class Kernel>
[[gnu::noinline]] SegmentLight integrate_crossing(const TfPieces& pieces, std::size_t p0, std::size_t p1, double s0,
                                                 double s1, double length, const Kernel& kernel) {
  const int dir = p1 > p0 ? 1 : -1;
  RayLight acc;
  double t_prev = 0;
  double u_prev = pieces[p0].u_of(s0);
  for (std::size_t p = p0;; p += dir) {
    const TfPieces::Piece& pc = pieces[p];
    const bool last = p == p1;
    double t_next = 1, u_next = last ? pc.u_of(s1) : dir > 0 ? 1 : 0;
    if (!last) {
      const double s_next = dir > 0 ? pc.s_hi : pc.s_lo;
      // Clamped so that rounding can neither reorder pieces nor leave the segment. A division
      // per knot, not a reciprocal once: s1 − s0 may be subnormal, and its reciprocal ∞.
      t_next = (s_next - s0) / (s1 - s0);
      t_next = t_next < t_prev ? t_prev : (t_next > 1 ? 1 : t_next);
    }
    const double len = (t_next - t_prev) * length;
    if (len > 0 && !pc.empty) {
      acc.add(kernel(pc, u_prev, u_next, len));
      if (acc.transmittance == 0) break;  // nothing behind can be seen
    }
    if (last) break;
    t_prev = t_next;
    u_prev = dir > 0 ? 0 : 1;  // the next piece is entered at its lower knot going up
  }
  constexpr double big = std::numeric_limits<double>::max();  // sums of huge lights stay finite
  return {acc.r < big ? acc.r : big, acc.g < big ? acc.g : big, acc.b < big ? acc.b : big,
          acc.transmittance};
}

// Light of the segment (s0 front, s1 back, world length) split at every knot strictly between
// s0 and s1 and composited front to back. kernel(piece, u0, u1, len) integrates a stretch of
// `piece` of world length len > 0 from u0 (front) to u1 (back), on which E and κ are linear;
// it is never called on empty pieces. Passing the piece rather than the two end values lets a
// kernel form only what it needs (the E's enter linearly: lo·Σ(1−u)w + hi·Σu·w).
// The one-piece case, the common one, costs one table lookup and one kernel call.
template <class Kernel>
inline SegmentLight integrate_pieces(const TfPieces& pieces, double s0, double s1, double length,
                                     const Kernel& kernel) {
  if (!(length > 0)) return {};
  const std::size_t p0 = pieces.find(s0);
  const TfPieces::Piece& pc = pieces[p0];
  // s1 in the same piece: two compares instead of a second lookup (the lookup's load chain
  // was a fifth of a segment's time).
  if (!(s1 >= pc.s_lo && s1 < pc.s_hi)) return integrate_crossing(pieces, p0, pieces.find(s1), s0, s1, length, kernel);
  if (pc.empty) return {};
  return kernel(pc, pc.u_of(s0), pc.u_of(s1), length);
}

}  // namespace zs
