// The authors' second-order Taylor rule per sub-step, in float, reduced to two weights of the
// piece's end emissions so that the loop is independent of the colour channels.
#include "zsweep/optics/taylor_integrator.hpp"

#include <cfloat>
#include <limits>
#include <stdexcept>

namespace zs {
namespace {

// double → float without the undefined behaviour of converting a value beyond float's range.
float to_float(double v) { return static_cast<float>(v < FLT_MAX ? v : FLT_MAX); }

}  // namespace

TaylorIntegrator::TaylorIntegrator(const TransferFunction& tf, int steps)
    : pieces_(tf), steps_(steps), du_(1.0f / static_cast<float>(steps)) {
  if (steps < 1) throw std::invalid_argument("taylor sub-steps must be ≥ 1");
}

SegmentLight TaylorIntegrator::piece(const Optical& a, const Optical& b, double len) const {
  // Depths per unit u at the piece's ends: o·h of the authors' formula is (κℓ)·du here.
  const float x = to_float(a.kappa * len), y = to_float(b.kappa * len);
  const float du = du_, half = 0.5f * du, h2 = du * du * (1.0f / 24);
  // c at a sub-step end u is E₀(1−u) + E₁u, so the colour is E₀·front + E₁·back.
  float front = 0, back = 0, opacity = 0;
  for (int k = 0; k < steps_; ++k) {
    const float u0 = static_cast<float>(k) * du, u1 = k + 1 == steps_ ? 1.0f : u0 + du;
    const float o1 = x + (y - x) * u0, o2 = x + (y - x) * u1;
    float w1 = half - h2 * (3 * o1 + o2), w2 = half - h2 * (5 * o1 + 3 * o2);
    w1 = w1 > 0 ? w1 : 0;  // also maps NaN (∞ − ∞ from absurd depths) to 0
    w2 = w2 > 0 ? w2 : 0;
    const float t = 1 - opacity;
    front += t * (w1 * (1 - u0) + w2 * (1 - u1));
    back += t * (w1 * u0 + w2 * u1);
    opacity += half * (o1 + o2);
    if (!(opacity < 1)) {
      opacity = 1;
      break;
    }
  }
  const double f = len * front, k = len * back;
  constexpr double big = std::numeric_limits<double>::max();
  const double r = a.r * f + b.r * k, g = a.g * f + b.g * k, bl = a.b * f + b.b * k;
  return {r < big ? r : big, g < big ? g : big, bl < big ? bl : big, 1.0 - opacity};
}

}  // namespace zs
