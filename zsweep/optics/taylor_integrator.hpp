// TaylorIntegrator: the ZSWEEP authors' second-order rule (Lighting::Update in their zs_light.hh):
// per sub-step, e^{−τ} ≈ 1 − τ under the integral and opacity accumulated linearly.
#pragma once

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/tf_pieces.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

// On a sub-step of length h with E going c1 → c2 and κ going o1 → o2 (linearly):
//   colour += T·[(c1 + c2)·h/2 − h²/24·(3c1o1 + 5c2o1 + c1o2 + 3c2o2)],   opacity += (o1 + o2)·h/2,
// T = 1 − opacity. The bracket is ∫E·(1 − τ) exactly, so a piece's colour is off by O(ℓ³)
// (relative O(ℓ²)) and its transmittance 1 − Σ(o1+o2)h/2 by O(ℓ²): halving ℓ divides the
// colour error by 8 and the transmittance error by 4 (the tests check both). Sub-steps do not
// make it converge: the opacity stays linear across them (T = 1 − τ whatever the count), so
// the rule tends to ∫E·(1 − τ) as steps grow; 4 steps cut the colour error to ~0.7×.
//
// Differences from the authors' code, each deliberate:
//  - Float arithmetic, but no 8-bit truncation of the colour after every sub-step (they stored
//    GLubyte and cast each partial sum to unsigned) and no 0–255 colour scale.
//  - Their transparency factor multiplied only the first-order term; here T multiplies the whole
//    bracket, as the expansion of T·∫E·e^{−τ} requires (theirs could go negative, then wrapped
//    to 255 on the unsigned cast: white speckles behind thick cells).
//  - A sub-step whose bracket weight goes negative (sub-step depth ≳ 1.5, where the expansion is
//    meaningless) contributes 0 instead of subtracting light.
//  - Their sub-steps were the 1/255 bins of the scalar between the two truncated-to-integer
//    table indices (one step for the whole segment when both fell in one bin), and they swapped
//    the ends when s decreased, so the asymmetric h² term was applied back to front on half the
//    segments; a segment inside one bin added no opacity at all. Here the segment is split at
//    transfer-function knots, each piece into `steps` equal sub-steps, always front to back,
//    with the scalar never truncated and every sub-step adding its opacity.
//  - Their opacity was accumulated linearly along the whole ray and clamped at 1 (ray then
//    stopped). Here it is linear within one segment piece (T = max(0, 1 − opacity), the piece
//    stops at 1) and pieces and segments compose multiplicatively, as the sweep's contract is.
//  - The arithmetic runs in u = t/ℓ with depths κℓ, and E enters as two weights applied in
//    double, so tiny and huge ℓ keep their relative precision and E beyond float's range stays
//    finite. Algebraically the same rule.
class TaylorIntegrator {
 public:
  // steps: equal sub-steps per piece between knots, ≥ 1.
  explicit TaylorIntegrator(const TransferFunction& tf, int steps = 1);

  SegmentLight integrate(double s0, double s1, double length) const {
    return integrate_pieces(pieces_, s0, s1, length, [this](const TfPieces::Piece& p, double u0, double u1, double len) {
      return piece(p.at(u0), p.at(u1), len);
    });
  }
  int steps() const { return steps_; }

 private:
  SegmentLight piece(const Optical& front, const Optical& back, double len) const;

  TfPieces pieces_;
  int steps_;
  float du_;
};

}  // namespace zs
