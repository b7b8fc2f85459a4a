// Tests of the reference segment integral against analytic values, identities and splitting
// invariance, including every hard segment listed in shared/OPTICS.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "zsweep/optics/gauss_kronrod15.hpp"
#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/reference_segment.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace {

using zs::Optical;
using zs::SegmentLight;
using zs::TransferFunction;

bool rel_close(double got, double want, double tol) {
  if (!std::isfinite(got) || !std::isfinite(want)) return false;
  return std::fabs(got - want) <= tol * std::max(std::fabs(got), std::fabs(want)) + 1e-300;
}

bool finite(const SegmentLight& l) {
  return std::isfinite(l.r) && std::isfinite(l.g) && std::isfinite(l.b) && std::isfinite(l.transmittance);
}

TransferFunction constant_tf(double r, double g, double b, double kappa) {
  return TransferFunction{{0.0, 1.0}, {{r, g, b, kappa}, {r, g, b, kappa}}};
}

// κ linear in s from k0 to k1 and emission c·κ on all channels.
TransferFunction proportional_tf(double k0, double k1, double c) {
  return TransferFunction{{0.0, 1.0}, {{c * k0, c * k0, c * k0, k0}, {c * k1, c * k1, c * k1, k1}}};
}

// Random knots with random κ and emission c·κ: light must be c·(1 − T).
TransferFunction random_proportional_tf(std::size_t knots, double c, double kappa_max, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> kappa(0.0, kappa_max);
  TransferFunction tf;
  for (std::size_t i = 0; i < knots; ++i) {
    const double k = kappa(rng);
    tf.knots.push_back(static_cast<double>(i) / static_cast<double>(knots - 1));
    tf.values.push_back({c * k, c * k, c * k, k});
  }
  return tf;
}

double constant_medium(double e, double kappa, double length) {
  return kappa == 0 ? e * length : e / kappa * -std::expm1(-kappa * length);
}

// ∫₀^x e^{y²} dy by its series of positive terms (no cancellation), for the κ₀ > κ₁ = 0 case.
long double integral_exp_square(long double x) {
  long double term = x, sum = 0;  // term = x^{2n+1}/n!
  for (int n = 0; n < 2000; ++n) {
    const long double add = term / (2 * n + 1);
    sum += add;
    if (add < sum * 1e-21L) break;
    term *= x * x / (n + 1);
  }
  return sum;
}

SegmentLight composite_split(const TransferFunction& tf, double s0, double s1, double length,
                             const std::vector<double>& cuts) {
  zs::RayLight ray;
  double t_prev = 0;
  double s_prev = s0;
  auto add = [&](double t) {
    const double s = s0 + (s1 - s0) * (t / length);
    const SegmentLight l = zs::reference_segment(tf, s_prev, s, t - t_prev);
    ray.add(l);
    t_prev = t;
    s_prev = s;
  };
  for (double t : cuts) add(t);
  const SegmentLight last = zs::reference_segment(tf, s_prev, s1, length - t_prev);
  ray.add(last);
  return {ray.r, ray.g, ray.b, ray.transmittance};
}

}  // namespace

TEST_CASE("G7-K15 rule is exact on polynomials of its degree", "[optics]") {
  for (int k = 0; k <= 22; k += 2) {
    long double kronrod = k == 0 ? zs::gk15::kKronrodWeights[7] : 0;
    long double gauss = k == 0 ? zs::gk15::kGaussWeights[3] : 0;
    for (int i = 0; i < 7; ++i) {
      const long double v = 2 * std::pow(zs::gk15::kNodes[i], static_cast<long double>(k));
      kronrod += zs::gk15::kKronrodWeights[i] * v;
      if (i % 2 == 1) gauss += zs::gk15::kGaussWeights[i / 2] * v;
    }
    const long double exact = 2.0L / (k + 1);
    CHECK(std::fabs(static_cast<double>((kronrod - exact) / exact)) < 1e-18);
    if (k <= 12) CHECK(std::fabs(static_cast<double>((gauss - exact) / exact)) < 1e-18);
  }
}

TEST_CASE("reference: constant medium matches E/kappa (1 - exp(-kappa L))", "[optics]") {
  for (double kappa : {0.0, 1e-6, 0.3, 2.5, 40.0}) {
    for (double length : {1e-4, 0.7, 3.0, 25.0}) {
      const TransferFunction tf = constant_tf(0.3, 0.6, 0.9, kappa);
      const SegmentLight l = zs::reference_segment(tf, 0.2, 0.8, length);
      CHECK(rel_close(l.r, constant_medium(0.3, kappa, length), 1e-12));
      CHECK(rel_close(l.g, constant_medium(0.6, kappa, length), 1e-12));
      CHECK(rel_close(l.b, constant_medium(0.9, kappa, length), 1e-12));
      CHECK(rel_close(l.transmittance, std::exp(-kappa * length), 1e-14));
    }
  }
}

TEST_CASE("reference: constant kappa with linear emission matches the closed form", "[optics]") {
  // E from e0 to e1 over the segment: L = e0·I0 + (e1 − e0)/ℓ·I1, I0 and I1 for constant κ.
  const double kappa = 1.3, length = 1.1, e0 = 0.2, e1 = 1.7;
  const TransferFunction tf{{0.0, 1.0}, {{e0, 0, 0, kappa}, {e1, 0, 0, kappa}}};
  const double bl = kappa * length;
  const double i0 = -std::expm1(-bl) / kappa;
  const double i1 = (1 - std::exp(-bl) * (1 + bl)) / (kappa * kappa);
  const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, length);
  CHECK(rel_close(l.r, e0 * i0 + (e1 - e0) / length * i1, 1e-12));
  CHECK(l.g == 0);
  CHECK(l.b == 0);
}

TEST_CASE("reference: linear kappa with emission c*kappa gives c (1 - T)", "[optics]") {
  const double c = 0.75;
  for (auto [k0, k1] : std::vector<std::pair<double, double>>{{0, 3}, {3, 0}, {0.5, 8}, {8, 0.5}, {1e-3, 2e-3}, {20, 60}}) {
    for (double length : {0.01, 0.5, 2.0}) {
      const TransferFunction tf = proportional_tf(k0, k1, c);
      const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, length);
      const double depth = (k0 + k1) / 2 * length;
      CHECK(rel_close(l.r, c * -std::expm1(-depth), 1e-12));
      CHECK(rel_close(l.transmittance, std::exp(-depth), 1e-14));
      // The same segment seen from its other end: same transmittance, same identity.
      const SegmentLight back = zs::reference_segment(tf, 1.0, 0.0, length);
      CHECK(rel_close(back.r, c * -std::expm1(-depth), 1e-12));
      CHECK(rel_close(back.transmittance, l.transmittance, 1e-14));
    }
  }
}

TEST_CASE("reference: compositing a split segment equals the whole", "[optics]") {
  const TransferFunction tf = zs::builtin_transfer_function("default").scaled(3.0, 2.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double s0 = unit(rng), s1 = unit(rng), length = 0.1 + 4 * unit(rng);
    std::vector<double> cuts;
    const int n = 1 + trial % 9;
    for (int i = 0; i < n; ++i) cuts.push_back(length * unit(rng));
    std::sort(cuts.begin(), cuts.end());
    const SegmentLight whole = zs::reference_segment(tf, s0, s1, length);
    const SegmentLight split = composite_split(tf, s0, s1, length, cuts);
    CHECK(rel_close(split.r, whole.r, 1e-12));
    CHECK(rel_close(split.g, whole.g, 1e-12));
    CHECK(rel_close(split.b, whole.b, 1e-12));
    CHECK(rel_close(split.transmittance, whole.transmittance, 1e-12));
  }
}

TEST_CASE("reference: 1 - T equals the integral of kappa exp(-tau) when E = kappa", "[optics]") {
  const TransferFunction tf = random_proportional_tf(17, 1.0, 6.0, 11);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double s0 = unit(rng), s1 = unit(rng), length = 3 * unit(rng);
    const SegmentLight l = zs::reference_segment(tf, s0, s1, length);
    const double depth = zs::reference_optical_depth(tf, s0, s1, length);
    CHECK(rel_close(l.r, -std::expm1(-depth), 1e-12));
    CHECK(rel_close(l.transmittance, std::exp(-depth), 1e-14));
  }
}

TEST_CASE("reference: zero and vanishing lengths", "[optics]") {
  const TransferFunction tf = constant_tf(0.5, 1.0, 2.0, 3.0);
  const SegmentLight zero = zs::reference_segment(tf, 0.1, 0.9, 0.0);
  CHECK(zero.r == 0);
  CHECK(zero.g == 0);
  CHECK(zero.b == 0);
  CHECK(zero.transmittance == 1);
  for (double length : {1e-300, 1e-15, 1e-9}) {
    const SegmentLight l = zs::reference_segment(tf, 0.1, 0.9, length);
    REQUIRE(finite(l));
    CHECK(rel_close(l.b, constant_medium(2.0, 3.0, length), 1e-12));
    CHECK(rel_close(l.transmittance, std::exp(-3.0 * length), 1e-15));
  }
}

TEST_CASE("reference: huge lengths stay finite and exact", "[optics]") {
  const double length = 1e12;
  {
    const SegmentLight l = zs::reference_segment(constant_tf(0.5, 1.0, 2.0, 1.0), 0.0, 1.0, length);
    REQUIRE(finite(l));
    CHECK(rel_close(l.g, 1.0, 1e-12));
    CHECK(l.transmittance == 0);
  }
  {
    const SegmentLight l = zs::reference_segment(constant_tf(0.5, 1.0, 2.0, 0.0), 0.0, 1.0, length);
    CHECK(rel_close(l.g, length, 1e-14));
    CHECK(l.transmittance == 1);
  }
  {
    // κ rising from 0 across 10¹² units: I0 = √(πℓ/(2k)), light crowded at the very front.
    const double k = 1.0;
    const TransferFunction tf{{0.0, 1.0}, {{1, 1, 1, 0}, {1, 1, 1, k}}};
    const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, length);
    REQUIRE(finite(l));
    CHECK(rel_close(l.r, std::sqrt(M_PI * length / (2 * k)), 1e-12));
  }
}

TEST_CASE("reference: no absorption anywhere", "[optics]") {
  const TransferFunction tf{{0.0, 0.5, 1.0}, {{0, 1, 2, 0}, {4, 1, 0, 0}, {2, 1, 6, 0}}};
  const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, 2.0);
  // Trapezoids over the two halves of the segment, each of length 1.
  CHECK(rel_close(l.r, (0 + 4) / 2.0 + (4 + 2) / 2.0, 1e-15));
  CHECK(rel_close(l.g, 2.0, 1e-15));
  CHECK(rel_close(l.b, (2 + 0) / 2.0 + (0 + 6) / 2.0, 1e-15));
  CHECK(l.transmittance == 1);
}

TEST_CASE("reference: kappa rising from zero matches the erf closed form", "[optics]") {
  for (double kl : {0.5, 4.0, 30.0, 400.0}) {
    const double length = 2.0, k = kl / length;
    const TransferFunction tf{{0.0, 1.0}, {{1, 1, 1, 0}, {1, 1, 1, k}}};
    const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, length);
    const double x = std::sqrt(k * length / 2);
    const double i0 = std::sqrt(2 * length / k) * std::sqrt(M_PI) / 2 * std::erf(x);
    CHECK(rel_close(l.r, i0, 1e-12));
  }
}

TEST_CASE("reference: kappa falling to zero matches the erfi series", "[optics]") {
  // τ(t) = τ_tot − k v²/(2ℓ) with v = ℓ − t, so I0 = e^{−kℓ/2} √(2ℓ/k) ∫₀^x e^{y²} dy, x = √(kℓ/2).
  for (double kl : {0.5, 4.0, 30.0, 120.0}) {
    const double length = 0.5, k = kl / length;
    const TransferFunction tf{{0.0, 1.0}, {{1, 1, 1, k}, {1, 1, 1, 0}}};
    const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, length);
    const long double x = std::sqrt(static_cast<long double>(kl) / 2);
    const long double i0 = std::exp(-static_cast<long double>(kl) / 2) *
                           std::sqrt(2.0L * length / k) * integral_exp_square(x);
    CHECK(rel_close(l.r, static_cast<double>(i0), 1e-12));
  }
}

TEST_CASE("reference: optical depth 1e3", "[optics]") {
  {
    const SegmentLight l = zs::reference_segment(constant_tf(2, 4, 8, 1e3), 0.3, 0.6, 1.0);
    REQUIRE(finite(l));
    CHECK(rel_close(l.r, 2e-3, 1e-12));
    CHECK(l.transmittance >= 0);
    CHECK(l.transmittance < 1e-300);
  }
  {
    const SegmentLight l = zs::reference_segment(proportional_tf(200, 1800, 0.5), 0.0, 1.0, 1.0);
    REQUIRE(finite(l));
    CHECK(rel_close(l.r, 0.5, 1e-12));
  }
  {
    const SegmentLight l = zs::reference_segment(constant_tf(1, 1, 1, 1e-9), 0.0, 1.0, 1e12);
    REQUIRE(finite(l));
    CHECK(rel_close(l.r, 1e9, 1e-12));
    CHECK(zs::reference_optical_depth(constant_tf(1, 1, 1, 1e-9), 0.0, 1.0, 1e12) == Approx(1e3).epsilon(1e-15));
  }
  {
    // Absurd extinction: κ² overflows double, the light (E/κ) is near the bottom of its range.
    const SegmentLight l = zs::reference_segment(constant_tf(1, 1, 1, 1e300), 0.0, 1.0, 1.0);
    REQUIRE(finite(l));
    CHECK(rel_close(l.r, 1e-300, 1e-12));
  }
}

TEST_CASE("reference: constant scalar along the segment", "[optics]") {
  const TransferFunction tf = zs::builtin_transfer_function("default");
  for (double s : {0.0, 0.25, 0.4, 1.0}) {
    const Optical v = tf.at(s);
    const SegmentLight l = zs::reference_segment(tf, s, s, 0.8);
    CHECK(rel_close(l.r, constant_medium(v.r, v.kappa, 0.8), 1e-12));
    CHECK(rel_close(l.g, constant_medium(v.g, v.kappa, 0.8), 1e-12));
    CHECK(rel_close(l.b, constant_medium(v.b, v.kappa, 0.8), 1e-12));
    CHECK(rel_close(l.transmittance, std::exp(-v.kappa * 0.8), 1e-15));
  }
}

TEST_CASE("reference: a segment crossing many breakpoints", "[optics]") {
  const double c = 1.5;
  const TransferFunction tf = random_proportional_tf(256, c, 20.0, 5);
  for (auto [s0, s1] : std::vector<std::pair<double, double>>{{0.0, 1.0}, {1.0, 0.0}, {0.013, 0.987}, {0.9, 0.1}}) {
    const double length = 0.37;
    // Depth by trapezoids over the knot intervals, computed here independently.
    const double lo = std::min(s0, s1), hi = std::max(s0, s1);
    long double depth = 0;
    for (std::size_t i = 0; i + 1 < tf.knots.size(); ++i) {
      const double a = std::max(lo, tf.knots[i]), b = std::min(hi, tf.knots[i + 1]);
      if (b <= a) continue;
      depth += (static_cast<long double>(tf.at(a).kappa) + tf.at(b).kappa) / 2 * (b - a);
    }
    depth *= length / (hi - lo);
    const SegmentLight l = zs::reference_segment(tf, s0, s1, length);
    CHECK(rel_close(l.r, c * -std::expm1(-static_cast<double>(depth)), 1e-12));
    CHECK(rel_close(l.transmittance, std::exp(-static_cast<double>(depth)), 1e-13));
  }
}

TEST_CASE("reference: two breakpoints 1e-7 apart", "[optics]") {
  const double c = 2.0;
  const TransferFunction tf{{0.0, 0.5, 0.5 + 1e-7, 1.0},
                            {{c * 1, c * 1, c * 1, 1}, {c * 1, c * 1, c * 1, 1}, {c * 50, c * 50, c * 50, 50}, {c * 50, c * 50, c * 50, 50}}};
  const double length = 0.2;
  const long double depth = (1.0L * 0.5 + (1.0L + 50) / 2 * 1e-7L + 50.0L * (0.5 - 1e-7)) * length;
  for (auto [s0, s1] : std::vector<std::pair<double, double>>{{0.0, 1.0}, {1.0, 0.0}}) {
    const SegmentLight l = zs::reference_segment(tf, s0, s1, length);
    CHECK(rel_close(l.r, c * -std::expm1(-static_cast<double>(depth)), 1e-12));
    CHECK(rel_close(l.transmittance, std::exp(-static_cast<double>(depth)), 1e-13));
  }
  // A segment that lies between the two knots.
  const SegmentLight inner = zs::reference_segment(tf, 0.5 + 2e-8, 0.5 + 8e-8, 1.0);
  REQUIRE(finite(inner));
  CHECK(rel_close(inner.r, c * -std::expm1(-zs::reference_optical_depth(tf, 0.5 + 2e-8, 0.5 + 8e-8, 1.0)), 1e-12));
}

TEST_CASE("reference: zero emission and large emission with tiny kappa", "[optics]") {
  {
    const TransferFunction tf{{0.0, 1.0}, {{0, 0, 0, 2}, {0, 0, 0, 9}}};
    const SegmentLight l = zs::reference_segment(tf, 0.0, 1.0, 1.5);
    CHECK(l.r == 0);
    CHECK(l.g == 0);
    CHECK(l.b == 0);
    CHECK(rel_close(l.transmittance, std::exp(-(2.0 + 9.0) / 2 * 1.5), 1e-15));
  }
  {
    const SegmentLight l = zs::reference_segment(constant_tf(1e6, 3e6, 5e6, 1e-10), 0.0, 1.0, 3.0);
    REQUIRE(finite(l));
    CHECK(rel_close(l.r, constant_medium(1e6, 1e-10, 3.0), 1e-12));
    CHECK(rel_close(l.b, constant_medium(5e6, 1e-10, 3.0), 1e-12));
  }
}

TEST_CASE("reference: non-finite scalars give NaN, never a crash", "[optics]") {
  const TransferFunction tf = zs::builtin_transfer_function("default");
  const SegmentLight l = zs::reference_segment(tf, std::numeric_limits<double>::quiet_NaN(), 0.5, 1.0);
  CHECK(std::isnan(l.r));
  CHECK(std::isnan(l.transmittance));
}
