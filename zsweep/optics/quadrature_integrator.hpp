// QuadratureIntegrator: the segment integral split at transfer-function knots, with the
// optical depth exact (τ is quadratic on each piece) and ∫E·e^{−τ} by N-point Gauss–Legendre.
#pragma once

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/tf_pieces.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

class QuadratureIntegrator {
 public:
  explicit QuadratureIntegrator(const TransferFunction& tf, int points = 4);

  // s0, s1: normalised scalars at the segment's front and back; length in world units.
  SegmentLight integrate(double s0, double s1, double length) const {
    return integrate_pieces(pieces_, s0, s1, length, [this](const TfPieces::Piece& p, double u0, double u1, double len) {
      return integrate_piece(p.at(u0), p.at(u1), len);
    });
  }
  int points() const { return points_; }

 private:
  SegmentLight integrate_piece(const Optical& front, const Optical& back, double length) const;

  TfPieces pieces_;
  int points_;
  double node_[8], weight_[8];  // Gauss–Legendre on [0,1]
};

}  // namespace zs
