// The out-of-line pieces of LinearExactIntegrator: depth beyond the inline series, and the cut of
// a piece whose depth is beyond any visible effect, in long double so κ² and κ·ℓ cannot overflow.
#include "zsweep/optics/linear_exact_integrator.hpp"

#include <algorithm>
#include <cmath>

namespace zs {
namespace {

constexpr int kLanes = SegmentBatch::kCapacity;

// The one-piece segments of a batch that one series covers, in columns, compacted; `slot` is
// each lane's place in the batch. Results are written back in columns too.
struct SeriesLanes {
  int size = 0;
  alignas(64) int slot[kLanes];
  alignas(64) double u0[kLanes], u1[kLanes], len[kLanes], x[kLanes], y[kLanes];
  alignas(64) double lo_r[kLanes], lo_g[kLanes], lo_b[kLanes], hi_r[kLanes], hi_g[kLanes], hi_b[kLanes];
  alignas(64) double r[kLanes], g[kLanes], b[kLanes], t[kLanes];

  // Lane k (the caller counts lanes in a register: a count kept here would put a store and
  // reload on every segment's critical path).
  void put(int k, int i, const TfPieces::Piece& pc, double u0v, double u1v, double lenv, double xv, double yv) {
    slot[k] = i;
    u0[k] = u0v;
    u1[k] = u1v;
    len[k] = lenv;
    x[k] = xv;
    y[k] = yv;
    lo_r[k] = pc.lo.r;
    lo_g[k] = pc.lo.g;
    lo_b[k] = pc.lo.b;
    hi_r[k] = pc.hi.r;
    hi_g[k] = pc.hi.g;
    hi_b[k] = pc.hi.b;
  }
  void scatter(SegmentBatch& batch) const {
    for (int k = 0; k < size; ++k) batch.set(slot[k], {r[k], g[k], b[k], t[k]});
  }
};

template <class Series>
inline void integrate_lanes(SeriesLanes& __restrict l, Series series) {
  for (int k = 0; k < l.size; ++k) {
    const LinearExactIntegrator::Weights w = series(l.u0[k], l.u1[k], l.len[k], l.x[k], l.y[k]);
    l.r[k] = LinearExactIntegrator::channel(l.lo_r[k], l.hi_r[k], w);
    l.g[k] = LinearExactIntegrator::channel(l.lo_g[k], l.hi_g[k], w);
    l.b[k] = LinearExactIntegrator::channel(l.lo_b[k], l.hi_b[k], w);
    l.t[k] = w.transmittance;
  }
}

// One clone per instruction set, picked when the program loads: AVX2 runs four lanes at once
// where the machine has it. Without FMA contraction (-ffp-contract=off) every clone performs
// the same IEEE operations, so images do not depend on which one runs. Not under
// ThreadSanitizer: the clones' resolver runs during relocation, before the TSan runtime is
// up, and its instrumented entry crashes the program at load.
#if defined(__SANITIZE_THREAD__)
#define ZS_SIMD_CLONES
#else
#define ZS_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#endif
ZS_SIMD_CLONES void integrate_thin_lanes(SeriesLanes& l) {
  integrate_lanes(l, LinearExactIntegrator::thin_weights);
}
ZS_SIMD_CLONES void integrate_quarter_lanes(SeriesLanes& l) {
  integrate_lanes(l, LinearExactIntegrator::quarter_weights);
}

}  // namespace

void LinearExactIntegrator::integrate_batch(SegmentBatch& batch) const {
  SeriesLanes thin, quarter;
  int other[kLanes];
  int others = 0, thins = 0, quarters = 0;
  // The previous segment's back end: a ray's next segment usually starts there, in the same
  // piece, and then needs no lookup (find(s) is that piece whenever s_lo <= s < s_hi).
  const TfPieces::Piece* back_piece = nullptr;
  double back_s = 0, back_u = 0, back_kappa = 0;
  for (int i = 0; i < batch.size; ++i) {
    // integrate_pieces() and piece() up to the choice of series; the series are deferred.
    const double s0 = batch.s0[i], s1 = batch.s1[i], len = batch.length[i];
    const TfPieces::Piece* pc = back_piece;
    double u0 = back_u, k0 = back_kappa;
    if (!(pc && s0 == back_s)) {
      pc = &pieces_[pieces_.find(s0)];
      u0 = pc->u_of(s0);
      k0 = pc->kappa(u0);
    }
    back_piece = nullptr;
    if (len > 0 && s1 >= pc->s_lo && s1 < pc->s_hi && !pc->empty) {
      const double u1 = pc->u_of(s1), k1 = pc->kappa(u1);
      back_piece = pc;
      back_s = s1;
      back_u = u1;
      back_kappa = k1;
      const double x = k0 * len, y = k1 * len;
      const double sum = x + y;
      if (sum <= kThin) {
        thin.put(thins++, i, *pc, u0, u1, len, x, y);
        continue;
      }
      if (sum <= kQuarter) {
        quarter.put(quarters++, i, *pc, u0, u1, len, x, y);
        continue;
      }
    }
    other[others++] = i;
  }
  thin.size = thins;
  quarter.size = quarters;
  integrate_thin_lanes(thin);
  integrate_quarter_lanes(quarter);
  thin.scatter(batch);
  quarter.scatter(batch);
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
