// The out-of-line pieces of LinearExactIntegrator: depth beyond the inline series, and the cut of
// a piece whose depth is beyond any visible effect, in long double so κ² and κ·ℓ cannot overflow.
#include "zsweep/optics/linear_exact_integrator.hpp"

#include <algorithm>
#include <cmath>

namespace zs {
namespace {

// The thin lanes of a batch in columns. Lanes that are not thin hold zeros (harmless to
// compute) and are overwritten afterwards.
struct ThinLanes {
  static constexpr int N = SegmentBatch::kCapacity;
  alignas(64) double u0[N], u1[N], len[N], x[N], y[N];
  alignas(64) double lo_r[N], lo_g[N], lo_b[N], hi_r[N], hi_g[N], hi_b[N];
};

// One clone per instruction set, picked when the program loads: AVX2 runs four lanes at once
// where the machine has it. Without FMA contraction (-ffp-contract=off) every clone performs
// the same IEEE operations, so images do not depend on which one runs.
__attribute__((target_clones("avx2", "default"))) void integrate_thin_lanes(const ThinLanes& __restrict in, int n,
                                                                             SegmentBatch& __restrict out) {
  for (int i = 0; i < n; ++i) {
    const LinearExactIntegrator::Weights w =
        LinearExactIntegrator::thin_weights(in.u0[i], in.u1[i], in.len[i], in.x[i], in.y[i]);
    out.r[i] = LinearExactIntegrator::channel(in.lo_r[i], in.hi_r[i], w);
    out.g[i] = LinearExactIntegrator::channel(in.lo_g[i], in.hi_g[i], w);
    out.b[i] = LinearExactIntegrator::channel(in.lo_b[i], in.hi_b[i], w);
    out.transmittance[i] = w.transmittance;
  }
}

}  // namespace

void LinearExactIntegrator::integrate_batch(SegmentBatch& batch) const {
  ThinLanes lanes;
  int other[SegmentBatch::kCapacity];
  int others = 0;
  for (int i = 0; i < batch.size; ++i) {
    // integrate_pieces() and piece() up to the choice of series, then the thin case deferred.
    const double s0 = batch.s0[i], s1 = batch.s1[i], len = batch.length[i];
    bool thin = false;
    if (len > 0) {
      const TfPieces::Piece& pc = pieces_[pieces_.find(s0)];
      if (s1 >= pc.s_lo && s1 < pc.s_hi && !pc.empty) {
        const double u0 = pc.u_of(s0), u1 = pc.u_of(s1);
        const double x = pc.kappa(u0) * len, y = pc.kappa(u1) * len;
        if (x + y <= 1.0 / 32) {
          thin = true;
          lanes.u0[i] = u0;
          lanes.u1[i] = u1;
          lanes.len[i] = len;
          lanes.x[i] = x;
          lanes.y[i] = y;
          lanes.lo_r[i] = pc.lo.r;
          lanes.lo_g[i] = pc.lo.g;
          lanes.lo_b[i] = pc.lo.b;
          lanes.hi_r[i] = pc.hi.r;
          lanes.hi_g[i] = pc.hi.g;
          lanes.hi_b[i] = pc.hi.b;
        }
      }
    }
    if (!thin) {
      other[others++] = i;
      lanes.u0[i] = lanes.u1[i] = lanes.len[i] = lanes.x[i] = lanes.y[i] = 0;
      lanes.lo_r[i] = lanes.lo_g[i] = lanes.lo_b[i] = lanes.hi_r[i] = lanes.hi_g[i] = lanes.hi_b[i] = 0;
    }
  }
  integrate_thin_lanes(lanes, batch.size, batch);
  for (int k = 0; k < others; ++k) {
    const int i = other[k];
    batch.set(i, integrate(batch.s0[i], batch.s1[i], batch.length[i]));
  }
}

SegmentLight LinearExactIntegrator::deeper_piece(const Optical& a, const Optical& b, double len) {
  const double x = a.kappa * len, y = b.kappa * len;
  if (0.5 * x + 0.5 * y <= kMaxDepth) {
    const PieceWeights w = linear_piece_weights_general(x, y);
    const double f = len * w.front, k = len * w.back;
    auto channel = [&](double e0, double e1) {
      const double v = e0 * f + e1 * k;
      return v < kBig ? v : kBig;
    };
    return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b), w.transmittance};
  }
  using Real = long double;
  const Real k0 = a.kappa, k1 = b.kappa, l = len;
  if (std::isnan(k0 + k1 + l)) {  // only from non-finite input: say so, never recurse
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  // Cut where τ reaches 800: e^{−800} < 1e-347, so nothing behind survives in a double. τ(t) =
  // k0·t + c·t²; its root written without cancellation for either sign of c.
  const Real depth = 800;
  const Real c = (k1 - k0) / (2 * l);
  const Real t = std::min(l, 2 * depth / (k0 + std::sqrt(std::max<Real>(0, k0 * k0 + 4 * c * depth))));
  const Real f = t / l;
  auto lerp = [f](double u, double v) { return static_cast<double>(u + (v - static_cast<Real>(u)) * f); };
  const Optical mid{lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), lerp(a.kappa, b.kappa)};
  SegmentLight out = deeper_piece(a, mid, static_cast<double>(t));  // depth 800 ≤ kMaxDepth: no recursion
  out.transmittance = 0;  // the whole piece is deeper than 10⁴
  return out;
}

}  // namespace zs
