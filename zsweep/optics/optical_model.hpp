// The optical model, shared by every renderer and integrator in the project.
//
// Max's emission–absorption model (Max 1995). Along a ray through the mesh the radiance
// reaching the eye is
//
//     L = ∫₀^D E(s(t)) · exp(−∫₀ᵗ κ(s(u)) du) dt,
//
// where t is world distance along the ray from the eye side, s(t) is the scalar, linear
// inside each tetrahedron (barycentric interpolation of the vertex scalars, normalised to
// [0,1] by the mesh's scalar range), and E (RGB emission) and κ (extinction) come from the
// transfer function. Lengths are world units everywhere: E is radiance per world unit and κ
// is per world unit, so a transfer function given per bounding-box diagonal is rescaled once
// (bind_to_length). Outside the mesh (and in gaps of a non-convex mesh) the medium is empty;
// the background is black. Pixels store premultiplied radiance (r, g, b) and α = 1 − T,
// T the transmittance of the whole ray.
//
// A ray is cut into segments, each inside one cell; on a segment s is linear in t, so after
// splitting at transfer-function knots E and κ are linear in t. Segments are composited
// front to back: C += T_acc · L_seg; T_acc *= T_seg.
#pragma once

namespace zs {

// What one segment contributes: radiance as seen from its front end, and its transmittance.
struct SegmentLight {
  double r = 0, g = 0, b = 0;
  double transmittance = 1;
};

// Front-to-back accumulation along one ray, in double.
struct RayLight {
  double r = 0, g = 0, b = 0;
  double transmittance = 1;

  void add(const SegmentLight& s) {
    r += transmittance * s.r;
    g += transmittance * s.g;
    b += transmittance * s.b;
    transmittance *= s.transmittance;
  }
  double alpha() const { return 1.0 - transmittance; }
};

}  // namespace zs
