// The ground-truth segment integral: adaptive Gauss–Kronrod summed in long double, against which
// every closed form and table in zsweep/optics is checked. It uses no closed form of its own.
#pragma once

#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace zs {

// Light of a segment of world length `length` along which the normalised scalar runs linearly
// from s0 (front, eye side) to s1 (back); tf values are per world unit. Each colour channel is
// accurate to rel_tol relative, floored at 1e-14 because the integrand is evaluated in double
// (measured error ~5e-16); the transmittance is exp(−optical depth), the depth summed exactly
// in long double.
// length ≤ 0 gives no light and T = 1; a non-finite s0 or s1, or a NaN length, gives NaN.
// Pure function, no shared state: safe to call from any number of threads.
SegmentLight reference_segment(const TransferFunction& tf, double s0, double s1, double length,
                               double rel_tol = 1e-12);

// ∫ κ dt over the same segment: exact up to rounding, since κ is piecewise linear in t.
double reference_optical_depth(const TransferFunction& tf, double s0, double s1, double length);

}  // namespace zs
