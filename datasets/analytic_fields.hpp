// Analytic scalar fields sampled by the synthetic generators: Marschner–Lobb and seeded
// Gaussian sums, both defined on the normalised cube [-1,1]^3.
#pragma once

#include <cstdint>
#include <vector>

#include "zsweep/core/vec3.hpp"

namespace zs {

// Marschner & Lobb (1994): (1 - sin(pi z/2) + alpha (1 + rho_r(sqrt(x^2+y^2)))) / (2 (1 + alpha)),
// rho_r(r) = cos(2 pi fM cos(pi r / 2)). Range [0,1]; the classic parameters are the defaults.
double marschner_lobb(const Vec3& p, double f_m = 6.0, double alpha = 0.25);

struct Gaussian {
  Vec3 centre;
  double sigma = 1;
  double amplitude = 1;
};

struct GaussianSum {
  std::vector<Gaussian> terms;
  double operator()(const Vec3& p) const;
  // `count` blobs, centres in [-0.7,0.7]^3, sigma in [0.15,0.45], amplitude in [0.5,1]: wide
  // enough to overlap, narrow enough to give the transfer function several features.
  static GaussianSum seeded(int count, std::uint64_t seed);
};

}  // namespace zs
