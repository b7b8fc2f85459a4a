// erfcx and Dawson's function from fixed polynomial fits (special_function_fits.hpp) and
// asymptotic polynomials: no loops, one or two divisions, each branch cancellation-free.
#include "zsweep/optics/special_functions.hpp"

#include <cmath>
#include <limits>

#include "zsweep/optics/special_function_fits.hpp"

namespace zs {
namespace {

constexpr double kInvSqrtPi = 0.56418958354775628695;

// x² = p + e exactly (Dekker's product with Veltkamp's split; no FMA needed), so that e^{x²}
// can be corrected to first order: otherwise the rounding of x² costs x²·1e-16 relative.
struct Square {
  double p, e;
};
Square exact_square(double x) {
  const double p = x * x;
  const double c = 134217729.0 * x;  // 2^27 + 1
  const double hi = c - (c - x), lo = x - hi;
  return {p, ((hi * hi - p) + 2 * hi * lo) + lo * lo};
}

}  // namespace

ErfcxPair erfcx_pair(double x) {
  if (x < 30) {
    // erfcx(x) = 1/(√π (x + K)), g = K/(x + K), with K smooth and bounded on [0, ∞) (Laplace's
    // continued fraction is its expansion at ∞): one fit in t = (x−3)/(x+3) covers [0, 30).
    const double k = fits::estrin(fits::kErfcxK, (x - 3) / (x + 3));
    const double inv = 1 / (x + k);
    return {kInvSqrtPi * inv, k * inv};
  }
  // g = r − 3r² + 15r³ − …, r = 1/(2x²) ≤ 1/1800: eight terms reach 1e-19. Far out r underflows
  // to 0 and erfcx to 1/(√π x), both correctly.
  const double r = 0.5 / (x * x);  // x² = ∞ far out: r = 0, right to double precision
  const double r2 = r * r, r4 = r2 * r2;
  const double g = r * (((1 - 3 * r) + r2 * (15 - 105 * r)) + r4 * ((945 - 10395 * r) + r2 * (135135 - 2027025 * r)));
  return {(1 - g) * kInvSqrtPi / x, g};
}

DawsonPair dawson_pair(double x) {
  double d;
  if (x <= 1) {
    d = x * fits::estrin(fits::kDawsonSmall, 2 * x * x - 1);
  } else if (x <= 2.5) {
    d = fits::estrin(fits::kDawson1, (x - 1.75) * (1 / 0.75));
  } else if (x <= 4) {
    d = fits::estrin(fits::kDawson2, (x - 3.25) * (1 / 0.75));
  } else if (x <= 6) {
    d = fits::estrin(fits::kDawson3, x - 5);
  } else {
    // h = 2x·D − 1 → 1/(2x²): fitted as h/r in r = 1/(2x²) so that it never cancels.
    const double r = 0.5 / (x * x);
    const double h = r * fits::estrin(fits::kDawsonLarge, 144 * r - 1);
    return {(1 + h) * 0.5 / x, h};  // not /(2x): 2x overflows for the largest doubles
  }
  return {d, 2 * x * d - 1};  // h cancels by at most 2x² ≤ 72 here
}

double erfcx(double x) {
  if (x >= 0) return erfcx_pair(x).value;
  if (std::isnan(x)) return x;
  if (x < -26.7) return std::numeric_limits<double>::infinity();
  const Square s = exact_square(x);
  return 2 * std::exp(s.p) * (1 + s.e) - erfcx_pair(-x).value;
}

double dawson(double x) {
  if (std::isnan(x)) return x;
  return x >= 0 ? dawson_pair(x).value : -dawson_pair(-x).value;
}

}  // namespace zs
