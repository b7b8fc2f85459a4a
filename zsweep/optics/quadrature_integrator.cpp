#include "zsweep/optics/quadrature_integrator.hpp"

#include <algorithm>
#include <cmath>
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

QuadratureIntegrator::QuadratureIntegrator(const TransferFunction& tf, int points) : tf_(tf), points_(points) {
  if (points < 1 || points > 8) throw std::invalid_argument("quadrature points must be in [1, 8]");
  double x[8], w[8];
  gauss_legendre(points, x, w);
  for (int i = 0; i < points; ++i) {
    node_[i] = 0.5 * (x[i] + 1);
    weight_[i] = 0.5 * w[i];
  }
  for (std::size_t i = 0; i + 1 < tf_.knots.size(); ++i)
    empty_piece_.push_back(is_zero(tf_.values[i]) && is_zero(tf_.values[i + 1]));
  if (tf_.knots.size() == 1) empty_piece_.push_back(is_zero(tf_.values[0]));
}

SegmentLight QuadratureIntegrator::piece(const Optical& a, const Optical& b, double len) const {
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
  const std::size_t p0 = tf_.piece(s0), p1 = tf_.piece(s1);
  const std::size_t lo = std::min(p0, p1), hi = std::max(p0, p1);
  bool all_empty = true;
  for (std::size_t p = lo; p <= hi && all_empty; ++p) all_empty = empty_piece_[p] != 0;
  if (all_empty) return {};
  if (p0 == p1) return piece(tf_.at(s0), tf_.at(s1), length);
  // Split at every knot strictly between s0 and s1, walking front to back.
  RayLight acc;
  const int dir = s1 > s0 ? 1 : -1;
  double t_prev = 0, s_prev = s0;
  for (std::size_t k = (dir > 0 ? p0 + 1 : p0);; k += dir) {
    const bool last = dir > 0 ? k > p1 : k <= p1;
    const double s_next = last ? s1 : tf_.knots[k];
    const double t_next = last ? 1.0 : (s_next - s0) / (s1 - s0);
    const double len = (t_next - t_prev) * length;
    if (len > 0) acc.add(piece(tf_.at(s_prev), tf_.at(s_next), len));
    if (last) break;
    t_prev = t_next;
    s_prev = s_next;
  }
  return {acc.r, acc.g, acc.b, acc.transmittance};
}

}  // namespace zs
