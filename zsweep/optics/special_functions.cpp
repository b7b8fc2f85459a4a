// erfcx and Dawson's function from series, continued fractions and asymptotic sums, each used
// where it converges fast and cancels nothing; break points chosen for ≤ 1e-16 truncation.
#include "zsweep/optics/special_functions.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace zs {
namespace {

constexpr double kSqrtPi = 1.7724538509055160273;

// x² = p + e exactly (Dekker's product with Veltkamp's split; no FMA needed), so that e^{±x²}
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

// Reciprocals for the Dawson series: its loop then needs no division.
constexpr int kSeriesTerms = 160;
constexpr std::array<double, kSeriesTerms> reciprocals(int step, int offset) {
  std::array<double, kSeriesTerms> r{};
  for (int n = 1; n < kSeriesTerms; ++n) r[n] = 1.0 / (step * n + offset);
  return r;
}
constexpr auto kInvN = reciprocals(1, 0);
constexpr auto kInvOdd = reciprocals(2, 1);

}  // namespace

ErfcxPair erfcx_pair(double x) {
  if (x < 4) {
    // erfc is accurate to an ulp here and e^{x²} ≤ e^{16}: no overflow, no cancellation in
    // erfcx; g cancels by at most a factor 2x² ≤ 32.
    const Square s = exact_square(x);
    const double v = std::exp(s.p) * (1 + s.e) * std::erfc(x);
    return {v, 1 - kSqrtPi * x * v};
  }
  if (x > 1e150) return {1 / (kSqrtPi * x), 0.5 / x / x};
  // Laplace's continued fraction erfcx(x) = 1/(√π (x + K)), K = ½/(x + 1/(x + (3/2)/(x + …))),
  // evaluated bottom up; the depths give ≤ 2e-16 truncation (measured against 40 digits).
  const int depth = x >= 30 ? 6 : x >= 10 ? 10 : x >= 6 ? 16 : 32;
  double k = 0;
  for (int n = depth; n >= 1; --n) k = (0.5 * n) / (x + k);
  return {1 / (kSqrtPi * (x + k)), k / (x + k)};
}

DawsonPair dawson_pair(double x) {
  constexpr double tiny = 1e-17;
  if (x <= 1) {
    // D(x) = x·Σ (−2x²)ⁿ/(2n+1)!!: alternating, but its terms never exceed e^{x²} ≤ e.
    const double t = -2 * x * x;
    double term = 1, sum = 1;
    for (int n = 1; n < kSeriesTerms && std::fabs(term) > tiny * sum; ++n) {
      term *= t * kInvOdd[n];
      sum += term;
    }
    const double d = x * sum;
    return {d, 2 * x * d - 1};
  }
  if (x <= 6) {
    // D(x) = e^{−x²}·Σ x^{2n+1}/(n!(2n+1)): positive terms (the erfi series), ≤ 100 of them.
    const Square s = exact_square(x);
    double term = x, sum = x;
    for (int n = 1; n < kSeriesTerms; ++n) {
      term *= s.p * kInvN[n];
      const double add = term * kInvOdd[n];
      sum += add;
      if (add <= tiny * sum) break;
    }
    const double d = std::exp(-s.p) * (1 - s.e) * sum;
    return {d, 2 * x * d - 1};
  }
  if (x > 1e150) return {0.5 / x, 0.5 / x / x};
  // 2x·D(x) = 1 + Σ_{k≥1} (2k−1)!!/(2x²)^k, asymptotic: stop at 1e-17 or at the smallest term
  // (which for x > 6 is below 1e-15).
  const double r = 0.5 / (x * x);
  double term = 1, h = 0;
  for (int k = 1; k < 200; ++k) {
    const double next = term * (2 * k - 1) * r;
    if (next >= term) break;
    term = next;
    h += term;
    if (term <= tiny * h) break;
  }
  return {(1 + h) / (2 * x), h};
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
