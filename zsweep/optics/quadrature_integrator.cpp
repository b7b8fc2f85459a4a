#include "zsweep/optics/quadrature_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace zs {
namespace {

bool is_zero(const Optical& v) { return v.r == 0 && v.g == 0 && v.b == 0 && v.kappa == 0; }

// Gauss–Legendre nodes/weights on [−1,1] by Newton iteration on P_n.
void gauss_legendre(int n, double* x, double* w) {
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p1 = z, p0 = 1;
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
}

}  // namespace

QuadratureIntegrator::QuadratureIntegrator(const TransferFunction& tf, int points) : points_(points) {
  if (points < 1 || points > 8) throw std::invalid_argument("quadrature points must be in [1, 8]");
  if (tf.knots.empty()) throw std::invalid_argument("transfer function has no control points");
  double x[8], w[8];
  gauss_legendre(points, x, w);
  for (int i = 0; i < points; ++i) {
    node_[i] = 0.5 * (x[i] + 1);
    weight_[i] = 0.5 * w[i];
  }
  // Constant extensions below the first and above the last knot make every s land in a piece.
  auto constant = [](double lo, double hi, const Optical& v) { return Piece{lo, hi, v, {}, is_zero(v)}; };
  pieces_.push_back(constant(-INFINITY, tf.knots.front(), tf.values.front()));
  for (std::size_t i = 0; i + 1 < tf.knots.size(); ++i) {
    const Optical& a = tf.values[i];
    const Optical& b = tf.values[i + 1];
    const double inv = 1.0 / (tf.knots[i + 1] - tf.knots[i]);
    pieces_.push_back({tf.knots[i], tf.knots[i + 1], a,
                       {(b.r - a.r) * inv, (b.g - a.g) * inv, (b.b - a.b) * inv, (b.kappa - a.kappa) * inv},
                       is_zero(a) && is_zero(b)});
  }
  pieces_.push_back(constant(tf.knots.back(), INFINITY, tf.values.back()));
  bin_piece_.resize(kBins);
  std::size_t p = 0;
  for (int b = 0; b < kBins; ++b) {
    const double s = double(b) / kBins;
    while (p + 1 < pieces_.size() && s >= pieces_[p].s_hi) ++p;
    bin_piece_[b] = static_cast<std::uint32_t>(p);
  }
}

std::size_t QuadratureIntegrator::piece_of(double s) const {
  std::size_t p;
  if (s < 0) p = 0;
  else p = bin_piece_[std::min(kBins - 1, static_cast<int>(s * kBins))];
  while (p + 1 < pieces_.size() && s >= pieces_[p].s_hi) ++p;
  while (p > 0 && s < pieces_[p].s_lo) --p;
  return p;
}

Optical QuadratureIntegrator::value(std::size_t p, double s) const {
  const Piece& pc = pieces_[p];
  if (!(pc.s_lo > -INFINITY) || !(pc.s_hi < INFINITY)) return pc.base;
  const double d = s - pc.s_lo;
  return {pc.base.r + pc.slope.r * d, pc.base.g + pc.slope.g * d, pc.base.b + pc.slope.b * d,
          pc.base.kappa + pc.slope.kappa * d};
}

SegmentLight QuadratureIntegrator::integrate_piece(const Optical& a, const Optical& b, double len) const {
  // κ(t) = κa + (κb − κa)·u, u = t/len: τ(u) = len·(κa·u + (κb − κa)·u²/2).
  const double dk = b.kappa - a.kappa;
  SegmentLight out;
  for (int i = 0; i < points_; ++i) {
    const double u = node_[i];
    const double w = weight_[i] * len * std::exp(-len * (a.kappa * u + 0.5 * dk * u * u));
    out.r += w * (a.r + (b.r - a.r) * u);
    out.g += w * (a.g + (b.g - a.g) * u);
    out.b += w * (a.b + (b.b - a.b) * u);
  }
  out.transmittance = std::exp(-0.5 * (a.kappa + b.kappa) * len);
  return out;
}

SegmentLight QuadratureIntegrator::integrate(double s0, double s1, double length) const {
  if (!(length > 0)) return {};
  const std::size_t p0 = piece_of(s0), p1 = piece_of(s1);
  const std::size_t lo = std::min(p0, p1), hi = std::max(p0, p1);
  bool all_empty = true;
  for (std::size_t p = lo; p <= hi && all_empty; ++p) all_empty = pieces_[p].empty;
  if (all_empty) return {};
  if (p0 == p1) return integrate_piece(value(p0, s0), value(p0, s1), length);
  // Split at every knot strictly between s0 and s1, walking front to back.
  RayLight acc;
  const int dir = s1 > s0 ? 1 : -1;
  double t_prev = 0, s_prev = s0;
  for (std::size_t p = p0;; p += dir) {
    const bool last = p == p1;
    const double s_next = last ? s1 : (dir > 0 ? pieces_[p].s_hi : pieces_[p].s_lo);
    const double t_next = last ? 1.0 : (s_next - s0) / (s1 - s0);
    const double len = (t_next - t_prev) * length;
    if (len > 0 && !pieces_[p].empty) acc.add(integrate_piece(value(p, s_prev), value(p, s_next), len));
    if (last) break;
    t_prev = t_next;
    s_prev = s_next;
  }
  return {acc.r, acc.g, acc.b, acc.transmittance};
}

}  // namespace zs
