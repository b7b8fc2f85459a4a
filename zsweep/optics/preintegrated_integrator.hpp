// PreintegratedIntegrator: Moreland & Angel's partial pre-integration — the weights of a linear
// piece looked up in one 2D table over (τ_f/(τ_f+1), τ_b/(τ_b+1)), shared by every TF and length.
#pragma once

#include <cstddef>
#include <cmath>
#include <limits>
#include <vector>

#include "zsweep/optics/linear_piece_weights.hpp"
#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/tf_pieces.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

// A piece of length ℓ with front/back depths τ_f = κ₀ℓ, τ_b = κ₁ℓ has L = ℓ·(E₀·W₀ + E₁·W₁) and
// T = e^{−(τ_f+τ_b)/2}, W₀, W₁ depending on (τ_f, τ_b) only (linear_piece_weights.hpp). Moreland
// & Angel tabulate one function Ψ for emission proportional to κ; with E independent of κ (our
// model) the two weights cannot be recovered from Ψ and T without dividing by τ_b − τ_f, so each
// table cell holds the pair (W₀, W₁). The table is N × N float pairs on the grid ξ = i/(N−1) of
// τ/(τ+1) (the last row and column are τ = ∞, where both weights vanish), built with the exact
// weights and read with bilinear interpolation; T is computed exactly. Error: that of bilinear
// interpolation, O(N⁻²) where the weights are smooth in ξ — measured at N = 256: 2.3e-6
// relative on typical segments, 6e-5 on the "dense" TF (depth ≤ 8 a piece). It grows to O(1)
// relative for depths ≳ 100 in one piece: there W₁ ~ 1/τ_f² and, with τ_f small, W₀ ~ τ_b^{-1/2},
// neither linear in τ/(τ+1) over the table's last cell (which ends at τ = ∞, weights 0). The
// lookup is float index arithmetic and 4 dependent loads: ~20–25 ns, not faster than the
// linear-exact series at small depth, but independent of depth (the exact closed forms cost
// twice as much on deep pieces).
class PreintegratedIntegrator {
 public:
  // table_size: N ≥ 2 grid points per axis.
  explicit PreintegratedIntegrator(const TransferFunction& tf, int table_size = 256);

  SegmentLight integrate(double s0, double s1, double length) const {
    return integrate_pieces(pieces_, s0, s1, length, [this](const TfPieces::Piece& p, double u0, double u1, double len) {
      return piece(p, u0, u1, len);
    });
  }

  int table_size() const { return n_; }
  double build_seconds() const { return build_seconds_; }
  std::size_t table_bytes() const { return table_.size() * sizeof(float); }

  // The interpolated weights (W₀, W₁) for depths x = τ_f, y = τ_b ≥ 0 (any, ∞ included).
  void weights(double x, double y, double& front, double& back) const {
    // Index arithmetic in float (two independent divisions, which overlap): float's 6e-8 on ξ
    // moves a lookup by < 1e-4 of a cell, far below the interpolation error. Depths are capped
    // at 1e30 first (ξ = 1 there to float precision), which also sends NaN (non-finite input
    // only) to the last cell; the grid coordinates are capped at N − 1 against rounding, so the
    // interpolation never extrapolates (a weight past the τ = ∞ row would turn negative: −∞
    // light once multiplied by a huge ℓ, found by the stress test).
    const float xf = static_cast<float>(x < 1e30 ? x : 1e30), yf = static_cast<float>(y < 1e30 ? y : 1e30);
    float gx = (xf * scale_) / (1 + xf), gy = (yf * scale_) / (1 + yf);
    gx = gx < scale_ ? gx : scale_;
    gy = gy < scale_ ? gy : scale_;
    int i = static_cast<int>(gx), j = static_cast<int>(gy);
    i = i < n_ - 2 ? i : n_ - 2;
    j = j < n_ - 2 ? j : n_ - 2;
    const float fx = gx - static_cast<float>(i), fy = gy - static_cast<float>(j);
    const float* c0 = &table_[2 * (static_cast<std::size_t>(i) * n_ + j)];
    const float* c1 = c0 + 2 * n_;
    const float a0 = c0[0] + fy * (c0[2] - c0[0]), b0 = c1[0] + fy * (c1[2] - c1[0]);
    const float a1 = c0[1] + fy * (c0[3] - c0[1]), b1 = c1[1] + fy * (c1[3] - c1[1]);
    front = a0 + fx * (b0 - a0);
    back = a1 + fx * (b1 - a1);
  }

 private:
  // As LinearExactIntegrator::piece: L = lo·((1−u₀)W₀ + (1−u₁)W₁) + hi·(u₀W₀ + u₁W₁), all ≥ 0.
  SegmentLight piece(const TfPieces::Piece& p, double u0, double u1, double len) const {
    const double v0 = 1 - u0, v1 = 1 - u1;
    const double x = p.kappa(u0) * len, y = p.kappa(u1) * len;
    double front, back;
    weights(x, y, front, back);
    const double w0 = len * front, w1 = len * back, wl = v0 * w0 + v1 * w1, wh = u0 * w0 + u1 * w1;
    auto channel = [&](double lo, double hi) {  // branch-free: see LinearExactIntegrator
      const double v = lo * wl + hi * wh;
      return v < kBig ? v : kBig;
    };
    return {channel(p.lo.r, p.hi.r), channel(p.lo.g, p.hi.g), channel(p.lo.b, p.hi.b), transmittance(0.5 * x + 0.5 * y)};
  }
  // e^{−σ}: the degree-8 polynomial of e^{−σ/2}, squared, where σ ≤ 1/4 (error < 1e-13, far
  // below the table's), else std::exp.
  static double transmittance(double sigma) {
    if (sigma <= 0.25) {
      const double h = exp_neg_small(0.5 * sigma);
      return h * h;
    }
    return std::exp(-sigma);
  }
  static constexpr double kBig = std::numeric_limits<double>::max();

  TfPieces pieces_;
  int n_;
  float scale_;               // N − 1
  std::vector<float> table_;  // (W₀, W₁) at (ξ_i, ξ_j), row i = front depth
  double build_seconds_ = 0;
};

}  // namespace zs
