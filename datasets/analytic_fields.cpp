// Evaluation of the analytic fields; the Gaussian parameters come from SplitMix64 so every
// platform draws the same blobs for the same seed.
#include "datasets/analytic_fields.hpp"

#include <cmath>
#include <numbers>

#include "datasets/seeded_random.hpp"

namespace zs {

double marschner_lobb(const Vec3& p, double f_m, double alpha) {
  using std::numbers::pi;
  const double r = std::sqrt(p.x * p.x + p.y * p.y);
  const double rho_r = std::cos(2 * pi * f_m * std::cos(pi * r / 2));
  return (1 - std::sin(pi * p.z / 2) + alpha * (1 + rho_r)) / (2 * (1 + alpha));
}

double GaussianSum::operator()(const Vec3& p) const {
  double s = 0;
  for (const Gaussian& g : terms) {
    const Vec3 d = p - g.centre;
    s += g.amplitude * std::exp(-dot(d, d) / (2 * g.sigma * g.sigma));
  }
  return s;
}

GaussianSum GaussianSum::seeded(int count, std::uint64_t seed) {
  SplitMix64 rng(seed);
  GaussianSum sum;
  for (int i = 0; i < count; ++i) {
    Gaussian g;
    // Drawn in a fixed statement order: argument evaluation order is unspecified in C++.
    g.centre.x = rng.uniform(-0.7, 0.7);
    g.centre.y = rng.uniform(-0.7, 0.7);
    g.centre.z = rng.uniform(-0.7, 0.7);
    g.sigma = rng.uniform(0.15, 0.45);
    g.amplitude = rng.uniform(0.5, 1.0);
    sum.terms.push_back(g);
  }
  return sum;
}

}  // namespace zs
