// The scaled complementary error function erfcx and Dawson's function, with the companions
// the linear-exact segment integral needs in cancellation-free form. Standard library only.
#pragma once

namespace zs {

// erfcx(x) = e^{x²}·erfc(x). Relative error ≲ 1e-15 for x ≥ 0 (measured against 120-digit
// values and quadrature in the tests). For x < 0 it is 2e^{x²} − erfcx(−x), +∞ below −26.6.
// Both functions cost ~10–20 ns: a fixed polynomial (no loop), one or two divisions.
double erfcx(double x);

// Dawson's function D(x) = e^{−x²}·∫₀ˣ e^{t²} dt, odd; relative error ≲ 1e-14.
double dawson(double x);

// erfcx(x) and g(x) = 1 − √π·x·erfcx(x) = −(√π/2)·erfcx′(x), for x ≥ 0. g → 1/(2x²) for large x,
// where forming it from erfcx would cancel: here it is accurate to ≲ 1e-13 relative for all x.
struct ErfcxPair {
  double value, g;
};
ErfcxPair erfcx_pair(double x);

// D(x) and h(x) = 2x·D(x) − 1 = −D′(x), for x ≥ 0, with h accurate (≲ 1e-13 of max(|h|, 2e-3))
// also for large x, where h → 1/(2x²).
struct DawsonPair {
  double value, h;
};
DawsonPair dawson_pair(double x);

}  // namespace zs
