// Splits a segment at the transfer-function knots it crosses and integrates each linear piece
// by adaptive G7–K15 quadrature, evaluated in double and summed in long double.
#include "zsweep/optics/reference_segment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "zsweep/optics/gauss_kronrod15.hpp"

namespace zs {
namespace {

using Real = long double;

// e^{−x} for x ≥ 0, to about one double ulp (relative 2e-16): glibc's expl costs ~80 ns, this
// ~6 ns, and the reference needs 1e-12. The long double argument's tail below the double
// (δ = x − (double)x) enters exactly to first order; the error of that is δ² < 1e-26.
Real exp_neg(Real x) {
  if (x > 700) return std::exp(-x);  // under double's range: rare, let long double carry it
  const double head = static_cast<double>(x);
  return static_cast<Real>(std::exp(-head)) * (1 - (x - head));
}

// Calls f(t_front, t_back, value_front, value_back) for each piece of [0, length] on which E and
// κ are linear in t, front to back. Crossed knots take the tf's own values, so they are exact.
template <class F>
void for_each_piece(const TransferFunction& tf, double s0, double s1, double length, F&& f) {
  const Real total = length;
  Real t_prev = 0;
  Optical v_prev = tf.at(s0);
  if (s0 != s1 && tf.knots.size() > 1) {
    const double lo = std::min(s0, s1), hi = std::max(s0, s1);
    // Knots strictly inside (lo, hi): one exactly at an end splits nothing.
    const std::ptrdiff_t first = std::upper_bound(tf.knots.begin(), tf.knots.end(), lo) - tf.knots.begin();
    const std::ptrdiff_t last = std::lower_bound(tf.knots.begin(), tf.knots.end(), hi) - tf.knots.begin();
    // One x87 division per segment instead of one per crossed knot.
    const Real t_per_s = total / (static_cast<Real>(s1) - static_cast<Real>(s0));
    auto cross = [&](std::ptrdiff_t k) {
      // Clamped so that rounding can neither reorder pieces nor leave the segment.
      const Real t = std::clamp((static_cast<Real>(tf.knots[k]) - s0) * t_per_s, t_prev, total);
      f(t_prev, t, v_prev, tf.values[k]);
      t_prev = t;
      v_prev = tf.values[k];
    };
    if (s1 > s0)
      for (std::ptrdiff_t k = first; k < last; ++k) cross(k);
    else
      for (std::ptrdiff_t k = last - 1; k >= first; --k) cross(k);
  }
  f(t_prev, total, v_prev, tf.at(s1));
}

// One linear piece of length h with κ going from k0 to k1: τ(u) = k0·u + c·u², exactly.
// The emission of any channel is E₀·w0 + E₁·w1 with
//   w0 = ∫₀ʰ (1 − u/h)·e^{−τ(u)} du,   w1 = ∫₀ʰ (u/h)·e^{−τ(u)} du,
// two non-negative integrands: relative accuracy on both weights is relative accuracy on every
// channel whatever E is, and zero emission costs nothing to get right.
//
// The integrand is evaluated in double, sums of spans are kept in long double. τ is local to
// the piece and only τ ≲ 50 carries light that matters, so a double τ is good to ~1e-14 in
// e^{−τ}; x87 long double arithmetic made the evaluation 3× slower for nothing the 1e-12
// target needs.
struct Piece {
  double h, inv_h, k0, c;
  Piece(double length, double kappa0, double kappa1)
      : h(length), inv_h(1 / length), k0(kappa0), c((kappa1 - kappa0) / (2 * length)) {}
  double tau(double u) const { return u * (k0 + c * u); }
  // Where τ reaches `depth` (< τ(h)); the form without cancellation for either sign of c,
  // in long double so that k0² cannot overflow for absurd κ.
  double u_at_depth(double depth) const {
    const Real disc = std::max<Real>(0, static_cast<Real>(k0) * k0 + 4 * static_cast<Real>(c) * depth);
    return static_cast<double>(2 * static_cast<Real>(depth) / (k0 + std::sqrt(disc)));
  }
};

struct Weights {
  Real w0 = 0, w1 = 0;
};

struct Estimate {
  double w0 = 0, w1 = 0;      // K15 values
  double err0 = 0, err1 = 0;  // |K15 − G7|: pessimistic, the K15 value is far better than this
};

template <std::size_t N>
constexpr std::array<double, N> to_double(const long double (&x)[N]) {
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<double>(x[i]);
  return out;
}
constexpr auto kNodes = to_double(gk15::kNodes);
constexpr auto kKronrod = to_double(gk15::kKronrodWeights);
constexpr auto kGauss = to_double(gk15::kGaussWeights);

Estimate gauss_kronrod(const Piece& p, double a, double b) {
  const double mid = (a + b) / 2, half = (b - a) / 2;
  double k0 = 0, k1 = 0, g0 = 0, g1 = 0;
  for (int i = 0; i < 8; ++i) {
    const int points = i == 7 ? 1 : 2;
    for (int side = 0; side < points; ++side) {
      const double u = side == 0 ? mid + half * kNodes[i] : mid - half * kNodes[i];
      const double f = std::exp(-p.tau(u));
      const double f1 = f * (u * p.inv_h);
      const double f0 = f - f1;
      k0 += kKronrod[i] * f0;
      k1 += kKronrod[i] * f1;
      if (i % 2 == 1) {
        g0 += kGauss[i / 2] * f0;
        g1 += kGauss[i / 2] * f1;
      }
    }
  }
  return {k0 * half, k1 * half, std::fabs((k0 - g0) * half), std::fabs((k1 - g1) * half)};
}

constexpr int kMaxDepth = 60;  // bisections of one part; never reached in practice

Weights piece_weights(const Piece& p, double tol) {
  // Parts end where τ reaches 2, 4, 8, … 2¹⁴: within a part e^{−τ} falls by a bounded factor,
  // so the first K15 cannot miss light crowded into a sliver at the front of a long piece.
  // Past τ ≈ 745 e^{−τ} underflows double: those parts honestly add nothing (their light is
  // below e^{−745} of the piece's front, far under any tolerance).
  double cuts[16];
  int n = 0;
  cuts[n++] = 0;
  const double tau_end = p.tau(p.h);
  for (double depth = 2; depth < tau_end && n < 15; depth *= 2)
    cuts[n] = std::clamp(p.u_at_depth(depth), cuts[n - 1], p.h), ++n;
  cuts[n++] = p.h;

  // Lower bounds on w0 and w1 from the first part (e^{−τ} does not increase: κ ≥ 0): they let
  // parts whose light is negligible against the whole stop early instead of being resolved to
  // their own relative precision. Computed on first need: most pieces pass on their own value.
  double lower0 = -1, lower1 = -1;
  auto lower_bounds = [&] {
    if (lower0 >= 0) return;
    const double u1 = cuts[1], f1 = std::exp(-p.tau(u1));
    lower0 = f1 * (u1 - u1 * u1 * p.inv_h / 2);
    lower1 = f1 * (u1 * u1 * p.inv_h / 2);
  };

  // Each accepted span satisfies err ≤ tol/2·max(own value, lower·span/h); summed over spans
  // that is at most tol/2·(w + lower) ≤ tol·w, for each weight.
  const double half_tol = tol / 2, tiny = std::numeric_limits<double>::denorm_min();
  struct Span {
    double a, b;
    int depth;
  };
  Span stack[kMaxDepth + 2];
  Weights sum;
  for (int part = 0; part + 1 < n; ++part) {
    if (!(cuts[part + 1] > cuts[part])) continue;
    int top = 0;
    stack[top++] = {cuts[part], cuts[part + 1], 0};
    while (top > 0) {
      const Span s = stack[--top];
      const Estimate e = gauss_kronrod(p, s.a, s.b);
      auto good_enough = [&](double err, double value, const double& lower) {
        if (err <= half_tol * value + tiny) return true;
        lower_bounds();
        return err <= half_tol * lower * ((s.b - s.a) * p.inv_h) + tiny;
      };
      const bool good = good_enough(e.err0, e.w0, lower0) && good_enough(e.err1, e.w1, lower1);
      const double mid = (s.a + s.b) / 2;
      if (good || s.depth >= kMaxDepth || !(mid > s.a && mid < s.b)) {
        sum.w0 += e.w0;
        sum.w1 += e.w1;
      } else {
        stack[top++] = {mid, s.b, s.depth + 1};
        stack[top++] = {s.a, mid, s.depth + 1};
      }
    }
  }
  return sum;
}

bool emits(const Optical& v) { return v.r != 0 || v.g != 0 || v.b != 0; }

}  // namespace

SegmentLight reference_segment(const TransferFunction& tf, double s0, double s1, double length, double rel_tol) {
  if (!std::isfinite(s0) || !std::isfinite(s1) || std::isnan(length)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  if (!(length > 0)) return {};
  const double tol = std::max(rel_tol, 1e-14);
  Real r = 0, g = 0, b = 0, depth = 0;
  for_each_piece(tf, s0, s1, length, [&](Real ta, Real tb, const Optical& va, const Optical& vb) {
    const Real h = tb - ta;
    if (!(h > 0)) return;
    if (emits(va) || emits(vb)) {
      Weights w;
      if (va.kappa == 0 && vb.kappa == 0)
        w = {h / 2, h / 2};  // e^{−τ} ≡ 1: the weights of a linear function, exactly
      else
        w = piece_weights(Piece(static_cast<double>(h), va.kappa, vb.kappa), tol);
      const Real t_front = depth == 0 ? 1 : exp_neg(depth);
      r += t_front * (va.r * w.w0 + vb.r * w.w1);
      g += t_front * (va.g * w.w0 + vb.g * w.w1);
      b += t_front * (va.b * w.w0 + vb.b * w.w1);
    }
    depth += (static_cast<Real>(va.kappa) + vb.kappa) / 2 * h;
  });
  return {static_cast<double>(r), static_cast<double>(g), static_cast<double>(b),
          static_cast<double>(exp_neg(depth))};
}

double reference_optical_depth(const TransferFunction& tf, double s0, double s1, double length) {
  if (!std::isfinite(s0) || !std::isfinite(s1) || std::isnan(length)) return std::numeric_limits<double>::quiet_NaN();
  if (!(length > 0)) return 0;
  Real depth = 0;
  for_each_piece(tf, s0, s1, length, [&](Real ta, Real tb, const Optical& va, const Optical& vb) {
    if (tb > ta) depth += (static_cast<Real>(va.kappa) + vb.kappa) / 2 * (tb - ta);
  });
  return static_cast<double>(depth);
}

}  // namespace zs
