// ns per segment of every integrator on typical segments (run: zsweep_tests "[timing]"): the
// speed half of the trade-off, measured the way the sweep calls them (one call per segment).
#include <catch2/catch.hpp>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "datasets/seeded_random.hpp"
#include "zsweep/optics/constant_integrator.hpp"
#include "zsweep/optics/linear_exact_integrator.hpp"
#include "zsweep/optics/preintegrated_integrator.hpp"
#include "zsweep/optics/quadrature_integrator.hpp"
#include "zsweep/optics/taylor_integrator.hpp"

using namespace zs;

namespace {

struct Segment {
  double s0, s1, length;
};

double now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One pass over the corpus; the sum keeps the calls alive. Returns ns per segment.
template <class Integrator>
double pass(const Integrator& integrator, const std::vector<Segment>& segments, double& sink) {
  const double start = now();
  double sum = 0;
  for (const Segment& s : segments) {
    const SegmentLight l = integrator.integrate(s.s0, s.s1, s.length);
    sum += l.r + l.g + l.b + l.transmittance;
  }
  sink += sum;
  return (now() - start) / static_cast<double>(segments.size()) * 1e9;
}

// Typical segments of a unit-diagonal mesh: s0 uniform, s1 within ±0.05 of it, ℓ ∈ [0, 0.02].
// one_piece: s1 clamped into s0's quarter (the built-in TFs have knots at multiples of ¼).
std::vector<Segment> typical(bool one_piece) {
  SplitMix64 rng(1);
  std::vector<Segment> out;
  for (int i = 0; i < 20000; ++i) {
    const double s0 = rng.uniform();
    double s1 = std::clamp(s0 + rng.uniform(-0.05, 0.05), 0.0, 1.0);
    const double length = rng.uniform(0, 0.02);
    if (one_piece) {
      const double lo = std::floor(s0 * 4) / 4;
      s1 = std::clamp(s1, lo, lo + 0.2499999);
    }
    out.push_back({s0, s1, length});
  }
  return out;
}

}  // namespace

TEST_CASE("segment integrators: ns per segment on typical segments", "[timing][slow]") {
  // Interleaved short passes, best of 200 each: the minimum is the least disturbed by other
  // load on the machine, which only ever adds time.
  for (const std::string tf_name : {"default", "dense"}) {
    const TransferFunction tf = builtin_transfer_function(tf_name);
    const ConstantIntegrator constant(tf);
    const TaylorIntegrator taylor1(tf, 1), taylor4(tf, 4);
    const LinearExactIntegrator exact(tf);
    const PreintegratedIntegrator table(tf, 256);
    const QuadratureIntegrator quadrature2(tf, 2), quadrature4(tf, 4);
    const char* names[] = {"constant", "taylor (1 step)", "taylor (4 steps)", "linear-exact", "preintegrated (256)",
                           "quadrature (2)", "quadrature (4)"};
    const std::vector<Segment> corpora[2] = {typical(true), typical(false)};
    double best[2][7];
    for (auto& row : best) std::fill(std::begin(row), std::end(row), 1e9);
    double sink = 0;
    for (int rep = 0; rep < 200; ++rep)
      for (int c = 0; c < 2; ++c) {
        const double t[7] = {pass(constant, corpora[c], sink), pass(taylor1, corpora[c], sink), pass(taylor4, corpora[c], sink),
                             pass(exact, corpora[c], sink),    pass(table, corpora[c], sink),   pass(quadrature2, corpora[c], sink),
                             pass(quadrature4, corpora[c], sink)};
        for (int i = 0; i < 7; ++i) best[c][i] = std::min(best[c][i], t[i]);
      }
    std::printf("builtin '%s' TF per world unit, l in [0, 0.02]: ns per segment (best of 200 x 20000)\n", tf_name.c_str());
    std::printf("  %-22s %10s %18s\n", "integrator", "one piece", "~10% cross a knot");
    for (int i = 0; i < 7; ++i) std::printf("  %-22s %10.2f %18.2f\n", names[i], best[0][i], best[1][i]);
    std::printf("  (table build %.2f ms, %zu bytes)\n", table.build_seconds() * 1e3, table.table_bytes());
    CHECK(std::isfinite(sink));
  }
}
