// N-point Gauss–Legendre per linear piece, with exact optical depth; the piece walk and the
// compositing of pieces are those of tf_pieces.hpp.
#include "zsweep/optics/quadrature_integrator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace zs {
namespace {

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

QuadratureIntegrator::QuadratureIntegrator(const TransferFunction& tf, int points) : pieces_(tf), points_(points) {
  if (points < 1 || points > 8) throw std::invalid_argument("quadrature points must be in [1, 8]");
  double x[8], w[8];
  gauss_legendre(points, x, w);
  for (int i = 0; i < points; ++i) {
    node_[i] = 0.5 * (x[i] + 1);
    weight_[i] = 0.5 * w[i];
  }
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
  // E·ℓ beyond double's range saturates instead of becoming ∞ (and NaN once composited).
  constexpr double big = std::numeric_limits<double>::max();
  out.r = out.r < big ? out.r : big;
  out.g = out.g < big ? out.g : big;
  out.b = out.b < big ? out.b : big;
  return out;
}

}  // namespace zs
