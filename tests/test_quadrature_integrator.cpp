// QuadratureIntegrator against the reference segment integral, and its splitting invariance.
#include <catch2/catch.hpp>

#include <cmath>

#include "datasets/seeded_random.hpp"
#include "zsweep/optics/quadrature_integrator.hpp"
#include "zsweep/optics/reference_segment.hpp"

using namespace zs;

TEST_CASE("quadrature: 4-point Gauss matches the reference on moderate segments", "[optics]") {
  const TransferFunction tf = builtin_transfer_function("default");
  const QuadratureIntegrator q(tf, 4);
  SplitMix64 rng(7);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const double s0 = rng.uniform(), s1 = rng.uniform(), len = rng.uniform(0.0, 0.2);
    const SegmentLight a = q.integrate(s0, s1, len);
    const SegmentLight b = reference_segment(tf, s0, s1, len);
    worst = std::max({worst, std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b),
                      std::fabs(a.transmittance - b.transmittance)});
  }
  // Optical depth per segment ≤ 1.6 here; measured worst 4.7e-7 (Gauss-4's error on e^{-τ}
  // with τ quadratic), well inside 1/255.
  REQUIRE(worst < 1e-6);
  REQUIRE(worst > 0);  // the comparison really ran against an independent integral
}

TEST_CASE("quadrature: constant scalars, zero length and out-of-range scalars are handled", "[optics]") {
  const TransferFunction tf{{0.2, 0.8}, {{1, 0, 0, 2}, {0, 1, 0, 4}}};
  const QuadratureIntegrator q(tf, 3);
  const SegmentLight none = q.integrate(0.5, 0.5, 0.0);
  REQUIRE(none.r == 0);
  REQUIRE(none.transmittance == 1);
  // Below the first knot the TF is constant at its first value.
  const SegmentLight low = q.integrate(0.0, 0.1, 0.5);
  REQUIRE(low.r == Approx(1.0 / 2.0 * (1 - std::exp(-2.0 * 0.5))).epsilon(1e-6));
  REQUIRE(low.transmittance == Approx(std::exp(-1.0)));
  // A segment sweeping the whole TF both ways gives finite, equal-transmittance results.
  const SegmentLight up = q.integrate(0.0, 1.0, 1.0), down = q.integrate(1.0, 0.0, 1.0);
  REQUIRE(up.transmittance == Approx(down.transmittance).epsilon(1e-12));
  REQUIRE(std::isfinite(up.r));
  const SegmentLight ref = reference_segment(tf, 0.0, 1.0, 1.0);
  REQUIRE(up.transmittance == Approx(ref.transmittance).epsilon(1e-12));
  REQUIRE(up.g == Approx(ref.g).epsilon(1e-4));
}
