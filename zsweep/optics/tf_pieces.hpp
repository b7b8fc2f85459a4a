// TfPieces: a transfer function cut into its canonical linear pieces (canonical_pieces.hpp), each
// with its kind, an O(1) lookup, and the walk that splits a segment at the knots it crosses;
// shared by every segment integrator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

// What a piece's light needs, decided once when the function is bound, so that no segment tests
// the values again: the integrators read it from the piece.
enum class PieceKind : std::uint8_t {
  Invisible,         // E ≡ 0 and κ ≡ 0: contributes nothing, L = 0, T = 1
  Emissive,          // κ ≡ 0: L = ℓ·(E₀ + E₁)/2, T = 1, no exponential
  ConstantKappa,     // κ constant > 0: I = (1 − e^{−κℓ})/κ-type closed forms, no erfcx/Dawson
  ConstantEmission,  // E constant, κ linear: L = E·(W₀ + W₁)
  Linear,            // E and κ both linear
};
const char* piece_kind_name(PieceKind kind);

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
    bool empty;     // kind == Invisible
    PieceKind kind;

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

  // Index of the piece holding s (a knot belongs to the piece above it): the last piece whose
  // s_lo ≤ s. Any s, NaN included, gives a valid index (NaN: piece 0). One table load: the
  // lookup cell's piece. Knots on a uniform grid (the authors' tables, and any subset of one, as
  // merging leaves) are the cells' edges, and the walk takes one step where rounding put s in a
  // neighbouring cell; other knots get 1024 bins over [0, 1], and a bin within rounding of a
  // knot answers by binary search.
  std::size_t find(double s) const {
    const double g = (s - cell_origin_) * cell_inv_width_;
    if (g >= 0 && g < cells_) {
      std::uint32_t p = cell_piece_[static_cast<std::size_t>(g)];
      if (p < kNearKnot) {
        while (s < pieces_[p].s_lo) --p;
        while (!(s < pieces_[p].s_hi)) ++p;
        return p;
      }
    }
    return find_slow(s);
  }
  Optical value(std::size_t p, double s) const { return pieces_[p].at(pieces_[p].u_of(s)); }
  const Piece& operator[](std::size_t p) const { return pieces_[p]; }
  std::size_t size() const { return pieces_.size(); }

  std::size_t knots_given() const { return knots_given_; }
  // Knots between pieces after merging (size() − 1).
  std::size_t knots() const { return pieces_.size() - 1; }
  // False when the knots were NaN or out of order: then cut at every knot as given, and
  // find() is binary search over them, whatever that answers.
  bool ordered() const { return ordered_; }
  bool uniform_grid() const { return uniform_; }
  // No piece absorbs (every one Invisible or Emissive): T = 1 on every segment.
  bool emission_only() const { return emission_only_; }

  // The closed intervals of the scalar where E ≡ 0 and κ ≡ 0 (runs of invisible pieces), in
  // order; ∓∞ for the extensions. Empty for an unordered function.
  struct Interval {
    double lo, hi;
  };
  const std::vector<Interval>& invisible() const { return invisible_; }
  // The closed intervals of the pieces where κ ≡ 0 and E is a non-zero constant, in order: there
  // a segment's light is E·ℓ whatever its scalars, so consecutive segments inside one such piece
  // add up to one segment of their summed length. Empty for an unordered function.
  const std::vector<Interval>& uniform_emission() const { return uniform_emission_; }

 private:
  static constexpr std::uint32_t kNearKnot = 0x80000000u;  // flag: a bin within rounding of a knot
  std::size_t find_slow(double s) const;
  bool build_grid();
  void build_bins();

  std::vector<Piece> pieces_;
  std::size_t knots_given_ = 0;
  bool ordered_ = false, emission_only_ = false;
  std::vector<Interval> invisible_;
  std::vector<Interval> uniform_emission_;
  // The lookup cells: cell j is [origin + j/inv_width, origin + (j+1)/inv_width). cells_ = 0
  // (unordered knots) makes every s take find_slow.
  double cell_origin_ = 0, cell_inv_width_ = 0, cells_ = 0;
  bool uniform_ = false;
  std::vector<std::uint32_t> cell_piece_;
};

// The stretches of a segment crossing at least one knot (piece p0 holds s0, p1 holds s1), front
// to back: visit(piece, u0, u1, len) for each non-empty stretch of world length len > 0 from u0
// (front) to u1 (back); a visit returning true ends the walk.
template <class Visit>
[[gnu::always_inline]] inline void for_each_stretch(const TfPieces& pieces, std::size_t p0, std::size_t p1, double s0,
                                                    double s1, double length, Visit&& visit) {
  const int dir = p1 > p0 ? 1 : -1;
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
    if (len > 0 && !pc.empty && visit(pc, u_prev, u_next, len)) return;
    if (last) return;
    t_prev = t_next;
    u_prev = dir > 0 ? 0 : 1;  // the next piece is entered at its lower knot going up
  }
}

// Light of a segment crossing at least one knot: its stretches composited front to back. Kept
// out of line so that the one-piece path below stays short (inlined together, GCC merged the
// two kernel calls into this loop, with spills, and the one-piece case got 20% slower).
template <class Kernel>
[[gnu::noinline]] SegmentLight integrate_crossing(const TfPieces& pieces, std::size_t p0, std::size_t p1, double s0,
                                                 double s1, double length, const Kernel& kernel) {
  RayLight acc;
  for_each_stretch(pieces, p0, p1, s0, s1, length, [&](const TfPieces::Piece& pc, double u0, double u1, double len) {
    acc.add(kernel(pc, u0, u1, len));
    return acc.transmittance == 0;  // nothing behind can be seen
  });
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
