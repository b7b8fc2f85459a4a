// A seeded corpus of ray segments for the integrator tests: typical segments of the built-in
// transfer function plus every hard case of shared/OPTICS.md, each labelled with its kind.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "datasets/seeded_random.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs::test {

struct CorpusSegment {
  const TransferFunction* tf;
  double s0, s1, length;
  int kind;  // index into IntegratorCorpus::kind_names
};

class IntegratorCorpus {
 public:
  enum Kind {
    kTypical,          // builtin "default" per world unit (unit-diagonal mesh), ℓ ∈ [0, 0.02]
    kDense,            // builtin "dense": depth up to ~8 per segment
    kRandom,           // random TFs (2–40 knots), scalars slightly outside [0,1] too, ℓ 1e-4…10
    kTinyLength,       // ℓ from 1e-300 to 1e-8
    kHugeLength,       // ℓ from 1e3 to 1e12
    kNoAbsorption,     // κ = 0 throughout
    kDepth1000,        // optical depth ~1e3 in one segment
    kConstantScalar,   // s0 = s1
    kManyKnots,        // crossing most of 256 knots
    kCloseKnots,       // two knots 1e-7 apart, segment across or between them
    kNoEmission,       // E = 0
    kBrightClear,      // E ~ 1e6, κ ~ 1e-10
    kRisingFromZero,   // κ₀ = 0 < κ₁
    kFallingToZero,    // κ₀ > κ₁ = 0
    kKinds
  };
  static constexpr const char* kind_names[kKinds] = {
      "typical", "dense", "random", "tiny length", "huge length", "no absorption", "depth 1e3",
      "constant scalar", "many knots", "close knots", "no emission", "bright clear", "rising from 0",
      "falling to 0"};

  explicit IntegratorCorpus(std::uint64_t seed, int size) : rng_(seed) {
    build_tfs();
    segments_.reserve(size);
    for (int i = 0; i < size; ++i) {
      // 40 % typical, 5 % dense, 20 % random, the rest spread over the hard kinds.
      const int r = i % 20;
      const Kind kind = r < 8 ? kTypical : r == 8 ? kDense : r < 13 ? kRandom : static_cast<Kind>(kTinyLength + (i / 20) % (kKinds - kTinyLength));
      segments_.push_back(make(kind));
    }
  }
  const std::vector<CorpusSegment>& segments() const { return segments_; }
  // Largest emission of any channel at any knot: the scale of the absolute error floor.
  static double max_emission(const TransferFunction& tf) {
    double e = 0;
    for (const Optical& v : tf.values) e = std::max({e, v.r, v.g, v.b});
    return e;
  }

 private:
  double uniform(double lo, double hi) { return rng_.uniform(lo, hi); }
  double log_uniform(double lo_exp, double hi_exp) { return std::pow(10.0, uniform(lo_exp, hi_exp)); }

  TransferFunction random_tf(int knots, double e_max, double k_max, bool zero_kappa, bool zero_emission) {
    TransferFunction tf;
    std::vector<double> s;
    for (int i = 0; i < knots; ++i) s.push_back(uniform(0, 1));
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    for (double k : s) {
      // A fifth of the values are exactly zero: E and κ reaching 0 at a knot are common in practice.
      auto draw = [&](double max) { return uniform(0, 1) < 0.2 ? 0.0 : uniform(0, max); };
      tf.knots.push_back(k);
      tf.values.push_back({zero_emission ? 0 : draw(e_max), zero_emission ? 0 : draw(e_max),
                           zero_emission ? 0 : draw(e_max), zero_kappa ? 0 : draw(k_max)});
    }
    return tf;
  }

  void build_tfs() {
    auto own = [&](TransferFunction tf) {
      tfs_.push_back(std::make_unique<TransferFunction>(std::move(tf)));
      return tfs_.back().get();
    };
    default_ = own(builtin_transfer_function("default"));
    dense_ = own(builtin_transfer_function("dense"));
    for (int i = 0; i < 8; ++i) random_.push_back(own(random_tf(2 + 5 * i, 10, i % 2 ? 50 : 5, false, false)));
    clear_ = own(random_tf(12, 10, 0, true, false));
    dark_ = own(random_tf(12, 0, 20, false, true));
    many_ = own(random_tf(256, 5, 20, false, false));
    close_ = own(TransferFunction{{0.0, 0.5, 0.5 + 1e-7, 1.0}, {{2, 1, 0, 1}, {2, 1, 0, 1}, {100, 0, 50, 50}, {100, 0, 50, 50}}});
    bright_ = own(TransferFunction{{0.0, 1.0}, {{1e6, 3e6, 5e6, 1e-10}, {2e6, 1e6, 0, 3e-10}}});
    rising_ = own(TransferFunction{{0.0, 1.0}, {{1, 2, 3, 0}, {3, 2, 1, 1}}});
    falling_ = own(TransferFunction{{0.0, 1.0}, {{1, 2, 3, 1}, {3, 2, 1, 0}}});
  }

  CorpusSegment make(Kind kind) {
    switch (kind) {
      case kTypical: {
        const double s0 = uniform(0, 1);
        return {default_, s0, std::clamp(s0 + uniform(-0.05, 0.05), 0.0, 1.0), uniform(0, 0.02), kind};
      }
      case kDense: {
        const double s0 = uniform(0, 1);
        return {dense_, s0, std::clamp(s0 + uniform(-0.05, 0.05), 0.0, 1.0), uniform(0, 0.02), kind};
      }
      case kRandom:
        return {random_[rng_.next() % random_.size()], uniform(-0.1, 1.1), uniform(-0.1, 1.1), log_uniform(-4, 1), kind};
      case kTinyLength:
        return {random_[rng_.next() % random_.size()], uniform(0, 1), uniform(0, 1), log_uniform(-300, -8), kind};
      case kHugeLength:
        return {random_[rng_.next() % random_.size()], uniform(0, 1), uniform(0, 1), log_uniform(3, 12), kind};
      case kNoAbsorption:
        return {clear_, uniform(-0.1, 1.1), uniform(-0.1, 1.1), log_uniform(-3, 3), kind};
      case kDepth1000: {
        // κ up to 50 in the odd random TFs: ℓ ≈ 40–200 gives depths around 10³.
        return {random_[1 + 2 * (rng_.next() % 4)], uniform(0, 1), uniform(0, 1), uniform(40, 200), kind};
      }
      case kConstantScalar: {
        const double s = uniform(0, 1);
        return {random_[rng_.next() % random_.size()], s, s, log_uniform(-3, 2), kind};
      }
      case kManyKnots:
        return {many_, uniform(0, 0.05), uniform(0.95, 1), log_uniform(-2, 1), kind};
      case kCloseKnots: {
        const bool inside = uniform(0, 1) < 0.3;
        const double a = inside ? 0.5 + uniform(0, 1e-7) : uniform(0.45, 0.5);
        const double b = inside ? 0.5 + uniform(0, 1e-7) : uniform(0.5 + 1e-7, 0.55);
        return {close_, uniform(0, 1) < 0.5 ? a : b, uniform(0, 1) < 0.5 ? b : a, log_uniform(-3, 1), kind};
      }
      case kNoEmission:
        return {dark_, uniform(0, 1), uniform(0, 1), log_uniform(-3, 1), kind};
      case kBrightClear:
        return {bright_, uniform(0, 1), uniform(0, 1), log_uniform(-2, 4), kind};
      case kRisingFromZero:
        return {rising_, 0, uniform(0, 1), log_uniform(-2, 4), kind};
      case kFallingToZero:
        return {falling_, uniform(0, 1), 1, log_uniform(-2, 4), kind};
      default:
        return {default_, 0, 0, 0, kind};
    }
  }

  SplitMix64 rng_;
  std::vector<std::unique_ptr<TransferFunction>> tfs_;
  const TransferFunction *default_, *dense_, *clear_, *dark_, *many_, *close_, *bright_, *rising_, *falling_;
  std::vector<const TransferFunction*> random_;
  std::vector<CorpusSegment> segments_;
};

}  // namespace zs::test
