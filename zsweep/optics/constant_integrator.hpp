// ConstantIntegrator: the crudest segment rule — E and κ taken at the segment's mean scalar and
// held constant, so L = E/κ̄·(1 − e^{−κ̄ℓ}) and T = e^{−κ̄ℓ}. The speed baseline of the trade-off.
#pragma once

#include <cmath>
#include <limits>

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/tf_pieces.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

// Not split at knots: one lookup at s̄ = (s0+s1)/2, which is what makes it the cheapest rule.
// Error: on a segment inside one linear piece T is exact (κ is linear, so κ(s̄) is its mean) and
// L is off by O(ℓ³) (relative O(ℓ²)): exact − this = ℓ³/12·(Ē·κ′ − κ̄·E′) + O(ℓ⁴), ′ = d/dt.
// A segment crossing a knot loses the kink: O(ℓ²) absolute in T and L. Double, not float: in
// scalar code float has the same latency and µop count, and the common case (κ̄ℓ ≤ ¼) is one
// polynomial, no call.
class ConstantIntegrator {
 public:
  explicit ConstantIntegrator(const TransferFunction& tf) : pieces_(tf) {}

  SegmentLight integrate(double s0, double s1, double length) const {
    if (!(length > 0)) return {};
    const double s = 0.5 * s0 + 0.5 * s1;
    const std::size_t p = pieces_.find(s);
    if (pieces_[p].empty) return {};
    const Optical v = pieces_.value(p, s);
    const double z = v.kappa * length;
    double w, t;  // w = ℓ·(1 − e^{−z})/z, t = e^{−z}
    if (z <= 0.25) {
      // The common case without expm1 or a division (each a few ns on the critical path):
      // φ(z) = (1 − e^{−z})/z = Σ (−z)^k/(k+1)!, degree 11 (truncation < 1e-17).
      const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
      const double phi = ((1 - z * (1.0 / 2)) + z2 * (1.0 / 6 - z * (1.0 / 24))) +
                         z4 * ((1.0 / 120 - z * (1.0 / 720)) + z2 * (1.0 / 5040 - z * (1.0 / 40320))) +
                         z8 * ((1.0 / 362880 - z * (1.0 / 3628800)) + z2 * (1.0 / 39916800 - z * (1.0 / 479001600)));
      w = length * phi;
      t = 1 - z * phi;
    } else {
      const double alpha = -std::expm1(-z);
      w = alpha / v.kappa;
      t = 1 - alpha;
    }
    constexpr double big = std::numeric_limits<double>::max();
    const double r = v.r * w, g = v.g * w, b = v.b * w;
    return {r < big ? r : big, g < big ? g : big, b < big ? b : big, t};
  }

 private:
  TfPieces pieces_;
};

}  // namespace zs
