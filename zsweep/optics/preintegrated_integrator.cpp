// Building the partial pre-integration table: the exact weights of linear_piece_weights at every
// grid point of (τ_f/(τ_f+1), τ_b/(τ_b+1)), timed.
#include "zsweep/optics/preintegrated_integrator.hpp"

#include <chrono>
#include <stdexcept>

#include "zsweep/optics/linear_piece_weights.hpp"

namespace zs {

PreintegratedIntegrator::PreintegratedIntegrator(const TransferFunction& tf, int table_size)
    : pieces_(tf), n_(table_size), scale_(static_cast<float>(table_size - 1)) {
  if (table_size < 2 || table_size > 8192) throw std::invalid_argument("pre-integration table size must be in [2, 8192]");
  const auto start = std::chrono::steady_clock::now();
  table_.assign(2 * static_cast<std::size_t>(n_) * n_, 0.0f);
  // ξ ↦ τ = ξ/(1 − ξ); the last grid point is τ = ∞, left at 0 (both weights vanish there).
  std::vector<double> depth(n_ - 1);
  for (int i = 0; i + 1 < n_; ++i) depth[i] = static_cast<double>(i) / (n_ - 1 - i);
  for (int i = 0; i + 1 < n_; ++i)
    for (int j = 0; j + 1 < n_; ++j) {
      const PieceWeights w = linear_piece_weights(depth[i], depth[j]);
      float* cell = &table_[2 * (static_cast<std::size_t>(i) * n_ + j)];
      cell[0] = static_cast<float>(w.front);
      cell[1] = static_cast<float>(w.back);
    }
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace zs
