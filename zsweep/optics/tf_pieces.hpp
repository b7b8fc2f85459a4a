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
  // One linear piece: value(s) = base + slope·(s − origin) on [s_lo, s_hi]. The first and last
  // pieces are the constant extensions (slope 0) to −∞ and +∞; origin is always finite, so the
  // evaluation needs no branch for them.
  struct Piece {
    double s_lo, s_hi, origin;
    Optical base, slope;
    Optical at_lo, at_hi;  // the tf's own knot values, used where a walk crosses a knot
    bool empty;            // E and κ zero throughout: contributes nothing
  };

  explicit TfPieces(const TransferFunction& tf);

  // Index of the piece holding s (a knot belongs to the piece above it). Any s, NaN included,
  // gives a valid index.
  std::size_t find(double s) const {
    const double c = s > 0 ? (s < 1 ? s : 1) : 0;  // NaN lands on 0: never an invalid index
    std::size_t p = bin_[static_cast<std::size_t>(c * (kBins - 1))];
    while (p + 1 < pieces_.size() && s >= pieces_[p].s_hi) ++p;
    while (p > 0 && s < pieces_[p].s_lo) --p;
    return p;
  }
  Optical value(std::size_t p, double s) const {
    const Piece& pc = pieces_[p];
    const double d = s - pc.origin;
    return {pc.base.r + pc.slope.r * d, pc.base.g + pc.slope.g * d, pc.base.b + pc.slope.b * d,
            pc.base.kappa + pc.slope.kappa * d};
  }
  const Piece& operator[](std::size_t p) const { return pieces_[p]; }
  std::size_t size() const { return pieces_.size(); }

 private:
  static constexpr int kBins = 1024;
  std::vector<Piece> pieces_;
  std::vector<std::uint32_t> bin_;  // lowest piece meeting each of kBins bins of [0,1]
};

// Light of the segment (s0 front, s1 back, world length) split at every knot strictly between
// s0 and s1 and composited front to back. kernel(front, back, len) integrates one piece on
// which E and κ are linear from `front` to `back`; it is called only with len > 0, and only
// on pieces that are not empty. The one-piece case, the common one, costs one kernel call.
template <class Kernel>
inline SegmentLight integrate_pieces(const TfPieces& pieces, double s0, double s1, double length,
                                     const Kernel& kernel) {
  if (!(length > 0)) return {};
  const std::size_t p0 = pieces.find(s0), p1 = pieces.find(s1);
  if (p0 == p1) {
    if (pieces[p0].empty) return {};
    return kernel(pieces.value(p0, s0), pieces.value(p0, s1), length);
  }
  const int dir = p1 > p0 ? 1 : -1;
  const double t_per_s = 1.0 / (s1 - s0);
  RayLight acc;
  double t_prev = 0;
  Optical v_prev = pieces.value(p0, s0);
  for (std::size_t p = p0;; p += dir) {
    const TfPieces::Piece& pc = pieces[p];
    const bool last = p == p1;
    double t_next = 1;
    Optical v_next;
    if (last) {
      v_next = pieces.value(p, s1);
    } else {
      const double knot = dir > 0 ? pc.s_hi : pc.s_lo;
      // Clamped so that rounding can neither reorder pieces nor leave the segment.
      t_next = (knot - s0) * t_per_s;
      t_next = t_next < t_prev ? t_prev : (t_next > 1 ? 1 : t_next);
      v_next = dir > 0 ? pc.at_hi : pc.at_lo;
    }
    const double len = (t_next - t_prev) * length;
    if (len > 0 && !pc.empty) {
      acc.add(kernel(v_prev, v_next, len));
      if (acc.transmittance == 0) break;  // nothing behind can be seen
    }
    if (last) break;
    t_prev = t_next;
    v_prev = v_next;
  }
  constexpr double big = std::numeric_limits<double>::max();  // sums of huge lights stay finite
  return {acc.r < big ? acc.r : big, acc.g < big ? acc.g : big, acc.b < big ? acc.b : big,
          acc.transmittance};
}

}  // namespace zs
