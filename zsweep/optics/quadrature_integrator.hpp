// QuadratureIntegrator: the segment integral split at transfer-function knots, with the
// optical depth exact (τ is quadratic on each piece) and ∫E·e^{−τ} by N-point Gauss–Legendre.
#pragma once

#include <cstdint>
#include <vector>

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

class QuadratureIntegrator {
 public:
  explicit QuadratureIntegrator(const TransferFunction& tf, int points = 4);

  // s0, s1: normalised scalars at the segment's front and back; length in world units.
  SegmentLight integrate(double s0, double s1, double length) const;
  int points() const { return points_; }

 private:
  // One linear piece of the transfer function: value(s) = base + slope·(s − s_lo).
  struct Piece {
    double s_lo, s_hi;
    Optical base, slope;
    bool empty;  // E and κ zero throughout: nothing to integrate
  };
  std::size_t piece_of(double s) const;
  Optical value(std::size_t piece, double s) const;
  SegmentLight integrate_piece(const Optical& front, const Optical& back, double length) const;

  std::vector<Piece> pieces_;
  std::vector<std::uint32_t> bin_piece_;  // piece holding the start of each of kBins bins of [0,1]
  static constexpr int kBins = 1024;
  int points_;
  double node_[8], weight_[8];  // Gauss–Legendre on [0,1]
};

}  // namespace zs
