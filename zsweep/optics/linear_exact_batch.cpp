// LinearExactIntegrator::integrate_batch: segments sorted into series lanes (one segment per
// SIMD lane), integrated a vector at a time, and the rest one by one, every one bit for bit as
// integrate() would give it.
#include <bit>
#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "zsweep/optics/linear_exact_integrator.hpp"

namespace zs {
namespace {

constexpr int kLanes = SegmentBatch::kCapacity;

// One-piece segments that one series covers, in columns; `slot` is each lane's place in the
// batch. Results are written back in columns too.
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
  // Lane k takes lane j of `from`, which holds the batch in order.
  void take(int k, const SeriesLanes& from, int j) {
    slot[k] = j;
    u0[k] = from.u0[j];
    u1[k] = from.u1[j];
    len[k] = from.len[j];
    x[k] = from.x[j];
    y[k] = from.y[j];
    lo_r[k] = from.lo_r[j];
    lo_g[k] = from.lo_g[j];
    lo_b[k] = from.lo_b[j];
    hi_r[k] = from.hi_r[j];
    hi_g[k] = from.hi_g[j];
    hi_b[k] = from.hi_b[j];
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

// One clone per instruction set, picked when the program loads: AVX-512 runs eight lanes at
// once, AVX2 four. Without FMA contraction (-ffp-contract=off) every clone performs the same
// IEEE operations, so images do not depend on which one runs. Not under ThreadSanitizer: the
// clones' resolver runs during relocation, before the TSan runtime is up, and its
// instrumented entry crashes the program at load.
#if defined(__SANITIZE_THREAD__)
#define ZS_SIMD_CLONES
#else
#define ZS_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
ZS_SIMD_CLONES void integrate_thin_lanes(SeriesLanes& l) {
  integrate_lanes(l, LinearExactIntegrator::thin_weights);
}
ZS_SIMD_CLONES void integrate_quarter_lanes(SeriesLanes& l) {
  integrate_lanes(l, LinearExactIntegrator::quarter_weights);
}

#if defined(__x86_64__)
bool cpu_has_avx512f() { return __builtin_cpu_supports("avx512f"); }

// Lane k gets entry p[k] of a 16-entry column.
__attribute__((target("avx512f"))) inline __m512d piece_field(const double* column, __m512i p) {
  return _mm512_permutex2var_pd(_mm512_loadu_pd(column), p, _mm512_loadu_pd(column + 8));
}

// The scalar classifier's decisions for eight segments at a time, in registers: every lane of
// the batch gets its series inputs in batch order (whatever its class), and its class is
// returned as a bit in one of three masks: thin series, quarter series, other. The piece is found by counting
// the knots at or below s0, which is find()'s answer by its definition (the last piece whose
// lower knot is ≤ s; NaN: piece 0); its fields come from the columns by register permutes.
__attribute__((target("avx512f"))) void classify_wide(const TfPieceColumns& t, const SegmentBatch& b,
                                                        SeriesLanes& all, std::uint64_t& thin_bits,
                                                        std::uint64_t& quarter_bits, std::uint64_t& other_bits) {
  const __m512i one = _mm512_set1_epi64(1);
  const __m512d unit = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  const __m512d thin_max = _mm512_set1_pd(LinearExactIntegrator::kThin);
  const __m512d quarter_max = _mm512_set1_pd(LinearExactIntegrator::kQuarter);
  std::uint64_t thin = 0, quarter = 0, other = 0;
  for (int i = 0; i < b.size; i += 8) {
    const int left = b.size - i;
    const __mmask8 live = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1);
    const __m512d s0 = _mm512_maskz_loadu_pd(live, b.s0 + i);
    const __m512d s1 = _mm512_maskz_loadu_pd(live, b.s1 + i);
    const __m512d len = _mm512_maskz_loadu_pd(live, b.length + i);
    __m512i p = _mm512_setzero_si512();
    for (std::size_t k = 1; k < t.count; ++k)
      p = _mm512_mask_add_epi64(p, _mm512_cmp_pd_mask(s0, _mm512_set1_pd(t.s_lo[k]), _CMP_GE_OQ), p, one);
    // The scalar path's operations, in its order: u = min((s − origin)·inv_width, 1) (minpd
    // returns its second operand for NaN, as u < 1 ? u : 1 does; the maskz form only because
    // GCC 12 warns of an uninitialised operand in the plain one), κ = lo.κ + dκ·u.
    const __m512d origin = piece_field(t.origin, p), inv_width = piece_field(t.inv_width, p);
    const __m512d lo_kappa = piece_field(t.lo_kappa, p), dkappa = piece_field(t.dkappa, p);
    const __m512d u0 = _mm512_maskz_min_pd(0xff, _mm512_mul_pd(_mm512_sub_pd(s0, origin), inv_width), unit);
    const __m512d u1 = _mm512_maskz_min_pd(0xff, _mm512_mul_pd(_mm512_sub_pd(s1, origin), inv_width), unit);
    const __m512d x = _mm512_mul_pd(_mm512_add_pd(lo_kappa, _mm512_mul_pd(dkappa, u0)), len);
    const __m512d y = _mm512_mul_pd(_mm512_add_pd(lo_kappa, _mm512_mul_pd(dkappa, u1)), len);
    const __m512d sum = _mm512_add_pd(x, y);
    __mmask8 one_piece = _mm512_mask_cmp_pd_mask(live, len, zero, _CMP_GT_OQ);
    one_piece = _mm512_mask_cmp_pd_mask(one_piece, s1, piece_field(t.s_lo, p), _CMP_GE_OQ);
    one_piece = _mm512_mask_cmp_pd_mask(one_piece, s1, piece_field(t.s_hi, p), _CMP_LT_OQ);
    one_piece = _mm512_mask_cmp_pd_mask(one_piece, piece_field(t.empty, p), zero, _CMP_EQ_OQ);
    const __mmask8 is_thin = _mm512_mask_cmp_pd_mask(one_piece, sum, thin_max, _CMP_LE_OQ);
    const __mmask8 is_quarter = _mm512_mask_cmp_pd_mask(one_piece & ~is_thin, sum, quarter_max, _CMP_LE_OQ);
    _mm512_storeu_pd(all.u0 + i, u0);
    _mm512_storeu_pd(all.u1 + i, u1);
    _mm512_storeu_pd(all.len + i, len);
    _mm512_storeu_pd(all.x + i, x);
    _mm512_storeu_pd(all.y + i, y);
    _mm512_storeu_pd(all.lo_r + i, piece_field(t.lo_r, p));
    _mm512_storeu_pd(all.lo_g + i, piece_field(t.lo_g, p));
    _mm512_storeu_pd(all.lo_b + i, piece_field(t.lo_b, p));
    _mm512_storeu_pd(all.hi_r + i, piece_field(t.hi_r, p));
    _mm512_storeu_pd(all.hi_g + i, piece_field(t.hi_g, p));
    _mm512_storeu_pd(all.hi_b + i, piece_field(t.hi_b, p));
    thin |= std::uint64_t(is_thin) << i;
    quarter |= std::uint64_t(is_quarter) << i;
    other |= std::uint64_t(live & ~is_thin & ~is_quarter) << i;
  }
  all.size = b.size;
  thin_bits = thin;
  quarter_bits = quarter;
  other_bits = other;
}

// The lanes' results in batch order, as the float quads compositing takes.
__attribute__((target("avx512f"))) void store_in_order(const SeriesLanes& l, SegmentBatch& batch) {
  for (int k = 0; k < l.size; ++k) batch.set(k, {l.r[k], l.g[k], l.b[k], l.t[k]});
}
#else
bool cpu_has_avx512f() { return false; }
#endif

}  // namespace

LinearExactIntegrator::LinearExactIntegrator(const TransferFunction& tf, Classifier classifier)
    : pieces_(tf), columns_(pieces_), wide_(classifier == Classifier::Best && columns_.count > 0 && cpu_has_avx512f()) {}

void LinearExactIntegrator::integrate_batch(SegmentBatch& batch) const {
  if (wide_) integrate_batch_wide(batch);
  else integrate_batch_scalar(batch);
}

// Every lane runs the thin series, in batch order, so nothing is gathered or scattered for the
// thin segments (nearly all on a fine mesh); the others then overwrite their lanes' results.
void LinearExactIntegrator::integrate_batch_wide(SegmentBatch& batch) const {
#if defined(__x86_64__)
  SeriesLanes all, quarter;
  std::uint64_t thin_bits, quarter_bits, other_bits;
  classify_wide(columns_, batch, all, thin_bits, quarter_bits, other_bits);
  integrate_thin_lanes(all);
  store_in_order(all, batch);
  int quarters = 0;
  for (std::uint64_t m = quarter_bits; m; m &= m - 1) quarter.take(quarters++, all, std::countr_zero(m));
  quarter.size = quarters;
  integrate_quarter_lanes(quarter);
  quarter.scatter(batch);
  for (std::uint64_t m = other_bits; m; m &= m - 1) {
    const int i = std::countr_zero(m);
    batch.set(i, integrate(batch.s0[i], batch.s1[i], batch.length[i]));
  }
#else
  integrate_batch_scalar(batch);
#endif
}

void LinearExactIntegrator::integrate_batch_scalar(SegmentBatch& batch) const {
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

}  // namespace zs
