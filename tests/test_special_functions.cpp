// erfcx, Dawson's function and their cancellation-free companions against 120-digit values
// (mpmath, tabulated below) and against long double quadrature of their defining integrals.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "zsweep/optics/gauss_kronrod15.hpp"
#include "zsweep/optics/special_functions.hpp"

namespace {

struct Known {
  double x, erfcx, g, dawson, h;  // g = 1 − √π·x·erfcx(x), h = 2x·D(x) − 1
};

// mpmath at 120 digits (asymptotic series beyond 1e4), rounded to 20.
constexpr Known kKnown[] = {
    {0, 1.0, 1.0, 0.0, -1.0},
    {1e-300, 1.0, 1.0, 1.0e-300, -1.0},
    {1e-8, 0.99999998871620842904, 0.99999998227546169094, 9.9999999999999993333e-9, -0.9999999999999998},
    {0.001, 0.99887262008115140863, 0.99822954437797308071, 0.00099999933333359999992, -0.9999980000013333328},
    {0.1, 0.89645697996912664193, 0.84110713736825924392, 0.09933599239785286115, -0.98013280152042942777},
    {0.5, 0.61569034419292587487, 0.4543586392349529579, 0.42443638350202229593, -0.57556361649797770407},
    {0.9, 0.45653165132311703933, 0.27173684489687819416, 0.54072431872629867507, -0.026696226292662384881},
    {0.924, 0.44927541528083798368, 0.26420037550311270694, 0.54104421419986621361, -0.00015029215864723724038},
    {1, 0.42758357615580700441, 0.24212784385868789396, 0.53807950691276841914, 0.076159013825536838273},
    {1.5, 0.32158541645431750235, 0.14500703531573626763, 0.42824907108539862548, 0.28474721325619587643},
    {2, 0.25539567631050574387, 0.094645900037650841275, 0.30134038892379196603, 0.20536155569516786414},
    {3, 0.17900115118138995042, 0.048186160816074768185, 0.17827103061055828734, 0.069626183663349724056},
    {3.99, 0.13732404091422971126, 0.028831904690070964967, 0.12969682306014691055, 0.03498064801997234621},
    {4, 0.13699945762506138989, 0.028699135041971513574, 0.12934800123600511559, 0.034784009888040924732},
    {4.01, 0.13667636742994914683, 0.028567259346247646461, 0.12900113703813023495, 0.034589119045804484285},
    {5, 0.11070463773306862637, 0.018905692684612085562, 0.10213407442427683544, 0.021340744242768354386},
    {5.99, 0.092927413163163411437, 0.013389787618735796631, 0.084688065192843632703, 0.014563021010266719778},
    {6, 0.092776567800538354389, 0.013346890768834555532, 0.084542688974543852239, 0.014512267694526226869},
    {6.01, 0.09262620532848412206, 0.013304197281287371206, 0.08439781894130284659, 0.014461783674460216007},
    {7.5, 0.074573693062876683005, 0.0086617791584369263681, 0.067275811644630615987, 0.009137174669459239804},
    {10, 0.056140992743822585858, 0.0049268121755302526193, 0.050253847187598528033, 0.005076943751970560655},
    {15, 0.037529606388505765746, 0.0022075695058704950982, 0.033407906808639225873, 0.0022372042591767761879},
    {25, 0.022549572432641358944, 0.00079808763729896061746, 0.020016038554466408225, 0.00080192772332041127152},
    {30, 0.018795888861416751497, 0.00055463219169351229297, 0.016675941401059175798, 0.00055648406355054790615},
    {50, 0.0112815362653237725, 0.00019988011983230173644, 0.010002001201201683031, 0.00020012012016830306701},
    {100, 0.0056416137829894329036, 0.00004999250187434404515, 0.0050002500375093782827, 0.000050007501875656545475},
    {1000, 0.0005641893014533876542, 4.9999925000187499344e-7, 0.00050000025000037500094, 5.0000075000187500656e-7},
    {1e5, 5.6418958351954680777e-6, 4.9999999992500000002e-11, 5.00000000025e-6, 5.0000000007500000002e-11},
    {1e8, 5.6418958354775625874e-9, 4.99999999999999925e-17, 5.00000000000000025e-9, 5.00000000000000075e-17},
    {1e15, 5.6418958354775628695e-16, 5.0e-31, 5.0e-16, 5.0e-31},
};

double rel(double got, double want) { return want == 0 ? std::fabs(got) : std::fabs(got - want) / std::fabs(want); }

// ∫_a^b f by adaptive G7–K15 in long double. A span is accepted when |K15 − G7| ≤ abs_tol: on
// these smooth integrands the K15 value is then good to far below that (its error goes as the
// 30th derivative, G7's as the 14th).
template <class F>
long double integrate(F f, long double a, long double b, long double abs_tol, int depth = 0) {
  using namespace zs::gk15;
  const long double mid = (a + b) / 2, half = (b - a) / 2;
  long double k = 0, g = 0;
  for (int i = 0; i < 8; ++i) {
    const long double fs = i == 7 ? f(mid) : f(mid + half * kNodes[i]) + f(mid - half * kNodes[i]);
    k += kKronrodWeights[i] * fs;
    if (i % 2 == 1) g += kGaussWeights[i / 2] * fs;
  }
  k *= half;
  g *= half;
  if (depth >= 30 || std::fabs(k - g) <= abs_tol) return k;
  return integrate(f, a, mid, abs_tol / 2, depth + 1) + integrate(f, mid, b, abs_tol / 2, depth + 1);
}

// erfcx(x) = (2/√π)·∫₀^∞ e^{−t² − 2xt} dt, split where the integrand has fallen by e^{−1}, e^{−2}, ….
long double erfcx_by_quadrature(long double x) {
  const long double scale = 1 / (2 * x + 2);  // the integrand's decay length, near enough
  long double sum = 0, a = 0;
  for (int k = 1; a < 12; ++k) {
    const long double b = std::min<long double>(12, scale * k * k);
    // The integral is ≥ scale·e^{−1}: 1e-14 of that is an absolute tolerance far inside 1e-15.
    sum += integrate([x](long double t) { return std::exp(-t * t - 2 * x * t); }, a, b, 1e-14L * scale);
    a = b;
  }
  return 2 / std::sqrt(3.14159265358979323846264338327950288L) * sum;
}

// D(x) = ∫₀^x e^{−v(2x − v)} dv (v = x − t): positive, its mass within ~1/(2x) of v = 0.
long double dawson_by_quadrature(long double x) {
  const long double scale = 1 / (2 * x + 1);
  long double sum = 0, a = 0;
  for (int k = 1; a < x; ++k) {
    const long double b = std::min<long double>(x, scale * k * k);
    sum += integrate([x](long double v) { return std::exp(-v * (2 * x - v)); }, a, b, 1e-14L * std::min<long double>(x, scale));
    a = b;
  }
  return sum;
}

}  // namespace

TEST_CASE("special functions: erfcx and Dawson match 120-digit values", "[optics]") {
  double worst_e = 0, worst_g = 0, worst_d = 0, worst_h = 0;
  for (const Known& k : kKnown) {
    const zs::ErfcxPair e = zs::erfcx_pair(k.x);
    const zs::DawsonPair d = zs::dawson_pair(k.x);
    worst_e = std::max(worst_e, rel(e.value, k.erfcx));
    worst_g = std::max(worst_g, rel(e.g, k.g));
    worst_d = std::max(worst_d, rel(d.value, k.dawson));
    // h crosses 0 near x = 0.924: relative to max(|h|, 2e-3) there.
    worst_h = std::max(worst_h, std::fabs(d.h - k.h) / std::max(std::fabs(k.h), 2e-3));
    CHECK(zs::erfcx(k.x) == e.value);
    CHECK(zs::dawson(k.x) == d.value);
  }
  INFO("worst relative: erfcx " << worst_e << ", g " << worst_g << ", D " << worst_d << ", h " << worst_h);
  CHECK(worst_e < 2e-15);
  CHECK(worst_g < 1e-13);
  CHECK(worst_d < 1e-14);
  CHECK(worst_h < 1e-12);
}

TEST_CASE("special functions: erfcx and Dawson match quadrature of their integrals", "[optics]") {
  double worst_e = 0, worst_d = 0, worst_g = 0;
  for (int i = 0; i <= 400; ++i) {
    const double x = i < 200 ? std::pow(10.0, -6 + 9.0 * i / 199) : 0.04 * (i - 200);
    const long double e = erfcx_by_quadrature(x), d = dawson_by_quadrature(x);
    worst_e = std::max(worst_e, rel(zs::erfcx(x), static_cast<double>(e)));
    if (x > 0) worst_d = std::max(worst_d, rel(zs::dawson(x), static_cast<double>(d)));
    // g from the quadrature cancels by 2x² in long double: compared where that leaves 1e-15.
    if (x <= 8) {
      const long double g = 1 - std::sqrt(3.14159265358979323846264338327950288L) * x * e;
      worst_g = std::max(worst_g, rel(zs::erfcx_pair(x).g, static_cast<double>(g)));
    }
  }
  INFO("worst relative: erfcx " << worst_e << ", D " << worst_d << ", g " << worst_g);
  CHECK(worst_e < 2e-15);
  CHECK(worst_d < 1e-14);
  CHECK(worst_g < 1e-13);
}

TEST_CASE("special functions: symmetries, limits and no overflow", "[optics]") {
  for (double x : {1e-5, 0.3, 1.7, 5.0, 40.0}) {
    CHECK(zs::dawson(-x) == -zs::dawson(x));
    CHECK(zs::erfcx(-x) == Approx(2 * std::exp(x * x) - zs::erfcx(x)).epsilon(1e-14));
  }
  CHECK(zs::erfcx(0) == Approx(1).epsilon(2e-16));
  CHECK(zs::dawson(0) == 0);
  CHECK(std::isinf(zs::erfcx(-30)));
  CHECK(std::isnan(zs::erfcx(std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::isnan(zs::dawson(std::numeric_limits<double>::quiet_NaN())));
  // Far out both are 1/(√π x) and 1/(2x); the companions underflow to 0 gracefully.
  for (double x : {1e100, 1e200, std::numeric_limits<double>::max()}) {
    const zs::ErfcxPair e = zs::erfcx_pair(x);
    const zs::DawsonPair d = zs::dawson_pair(x);
    CHECK(e.value == Approx(0.56418958354775628695 / x).epsilon(1e-15));  // 1/(√π·x) without overflow
    CHECK(d.value == Approx(0.5 / x).epsilon(1e-15));
    CHECK(std::isfinite(e.g));
    CHECK(std::isfinite(d.h));
    CHECK(e.g >= 0);
    CHECK(d.h >= 0);
  }
  const zs::ErfcxPair inf_e = zs::erfcx_pair(std::numeric_limits<double>::infinity());
  CHECK(inf_e.value == 0);
  CHECK(inf_e.g == 0);
  // Continuity across every branch boundary (x = 1, 4, 6, 10, 30, 1e150).
  for (double b : {1.0, 4.0, 6.0, 10.0, 30.0, 1e150}) {
    const double lo = std::nextafter(b, 0.0), hi = std::nextafter(b, 2 * b);
    CHECK(rel(zs::erfcx(lo), zs::erfcx(hi)) < 4e-15);
    CHECK(rel(zs::dawson(lo), zs::dawson(hi)) < 2e-14);
    CHECK(rel(zs::erfcx_pair(lo).g, zs::erfcx_pair(hi).g) < 2e-13);
    CHECK(rel(zs::dawson_pair(lo).h, zs::dawson_pair(hi).h) < 2e-12);
  }
}
