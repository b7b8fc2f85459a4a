// SegmentBatch: the segments of many rays integrated together. A compositing pass queues every
// final segment here and integrates them in blocks, so an integrator can run one segment per
// SIMD lane instead of one latency-bound chain at a time; accumulation along each ray stays in
// order and sequential.
#pragma once

#include <cstdint>

#include "zsweep/optics/optical_model.hpp"

namespace zs {

struct SegmentBatch {
  static constexpr int kCapacity = 64;  // with the integrator's own columns, well inside L1
  int size = 0;
  // In: the ray (pixel) each segment belongs to, its scalars (front, back) and world length.
  alignas(64) std::uint32_t ray[kCapacity];
  alignas(64) double s0[kCapacity], s1[kCapacity], length[kCapacity];
  // Out: each segment's r, g, b and transmittance rounded to float, the precision the pixels
  // accumulate in, side by side so a pixel takes a segment in one vector operation.
  alignas(64) float light[kCapacity][4];

  bool full() const { return size == kCapacity; }
  void push(std::uint32_t pixel, double front, double back, double len) { put(size++, pixel, front, back, len); }
  // Segment k, for a caller that keeps the count itself and sets `size` after.
  void put(int k, std::uint32_t pixel, double front, double back, double len) {
    ray[k] = pixel;
    s0[k] = front;
    s1[k] = back;
    length[k] = len;
  }
  void set(int i, const SegmentLight& s) {
    light[i][0] = static_cast<float>(s.r);
    light[i][1] = static_cast<float>(s.g);
    light[i][2] = static_cast<float>(s.b);
    light[i][3] = static_cast<float>(s.transmittance);
  }
};

// An integrator with its own integrate_batch (one that vectorises) uses it; any other is
// called segment by segment. Either way every segment gets exactly integrate()'s value.
template <class Integrator>
void integrate_batch(const Integrator& integrator, SegmentBatch& batch) {
  if constexpr (requires { integrator.integrate_batch(batch); }) {
    integrator.integrate_batch(batch);
  } else {
    for (int i = 0; i < batch.size; ++i)
      batch.set(i, integrator.integrate(batch.s0[i], batch.s1[i], batch.length[i]));
  }
}

}  // namespace zs
