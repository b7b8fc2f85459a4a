// A face's set-up, formed from the frame's per-vertex view wherever it is needed: its snapped
// corners and pixel bounds (culling, tiling) and its full FaceSetup (the sweep). Every function
// reads only the view and the mesh, so a face sets up to the same bits in every tile, thread and
// process that sweeps it.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include "zsweep/raster/face_raster.hpp"
#include "zsweep/raster/fixed_point.hpp"
#include "zsweep/raster/pixel_rect.hpp"
#include "zsweep/raster/view_setup.hpp"

namespace zs {

// A face's snapped corners and their off-screen codes, as the view set them up per vertex:
// all that culling and tiling read of most faces.
struct SnappedCorners {
  std::int32_t X[3], Y[3];
  std::uint32_t all, any;  // the corners' SnappedVertex codes, and-ed and or-ed

  SnappedCorners(const ViewSetup& view, const std::array<VertexId, 3>& v) : all(~0u), any(0) {
    for (int i = 0; i < 3; ++i) {
      const SnappedVertex& s = view.snapped[v[i]];
      X[i] = s.X;
      Y[i] = s.Y;
      all &= s.code;
      any |= s.code;
    }
  }
  // A corner beyond the guard band: coverage needs FarFaceEdges, orientation the far snap.
  bool far() const { return (any & SnappedVertex::kBeyondGuard) != 0; }
  // All three corners beyond one side of the screen.
  bool off_screen() const { return (all & SnappedVertex::kOffScreen) != 0; }
  // Sign of twice the snapped area, > 0 clockwise on screen; a far face's needs FaceCorners.
  int snapped_orientation() const {
    const std::int64_t a = area2(X[0], Y[0], X[1], Y[1], X[2], Y[2]);
    return (a > 0) - (a < 0);
  }
};

// A face's three corners on screen, in the order given: their positions and snapped corners.
struct FaceCorners : SnappedCorners {
  Vec3 p[3];

  FaceCorners(const ViewSetup& view, const std::array<VertexId, 3>& v)
      : SnappedCorners(view, v), p{view.screen[v[0]], view.screen[v[1]], view.screen[v[2]]} {}
  // The corners snapped without the guard band's clamp (up to ±2^40 pixels).
  void far_coordinates(std::int64_t (&FX)[3], std::int64_t (&FY)[3]) const {
    for (int i = 0; i < 3; ++i) {
      FX[i] = snap_far(p[i].x);
      FY[i] = snap_far(p[i].y);
    }
  }
  // Sign of twice the snapped area (the exact one for far faces): > 0 clockwise on screen.
  int orientation() const {
    if (far()) [[unlikely]] {
      std::int64_t FX[3], FY[3];
      far_coordinates(FX, FY);
      const Int128 a = Int128(FX[1] - FX[0]) * (FY[2] - FY[0]) - Int128(FY[1] - FY[0]) * (FX[2] - FX[0]);
      return (a > 0) - (a < 0);
    }
    return snapped_orientation();
  }
};

// Depth of the nearest of three vertices, never negative (a face's sweep key). Rounding to float
// is monotonic: this is the nearest depth in double, rounded.
inline float nearest_depth(const ViewSetup& view, const std::array<VertexId, 3>& v) {
  return std::max(0.0f, std::min({view.snapped[v[0]].depth, view.snapped[v[1]].depth, view.snapped[v[2]].depth}));
}

// Face f as culling and tiling see it, from the view's snapped vertices alone (the full set-up's
// doubles are read only for a face beyond the guard band): whether it is drawn at all — it has a
// visible side, a snapped area and a corner on screen, as set_up_face decides it — its snapped
// corners and its sweep key.
struct FaceBox {
  std::int32_t X[3], Y[3];
  float near;
  bool drawn;

  FaceBox(const ViewSetup& view, FaceId f) {
    if (view.face_cells[f][0] == kNoCell) {
      drawn = false;
      return;
    }
    const std::array<VertexId, 3>& v = view.topo->faces[f];
    const SnappedCorners c(view, v);
    std::copy_n(c.X, 3, X);
    std::copy_n(c.Y, 3, Y);
    near = nearest_depth(view, v);
    const int orientation = c.far() ? FaceCorners(view, v).orientation() : c.snapped_orientation();
    drawn = orientation != 0 && !c.off_screen();
  }
};

// Depth of face f's nearest vertex (its sweep key).
inline float face_near(const ViewSetup& view, FaceId f) { return nearest_depth(view, view.topo->faces[f]); }

// The target z when face f is swept: that of its leading vertex (the nearest; the lowest id
// of the mesh's ascending face order on ties).
inline float face_target(const ViewSetup& view, FaceId f) {
  const std::array<VertexId, 3>& v = view.topo->faces[f];
  VertexId lead = v[0];
  for (VertexId u : v)
    if (view.screen[u].z < view.screen[lead].z) lead = u;
  return view.vertex_target[lead];
}

// The full set-up of a drawn face (false where FaceBox::drawn is): corners ordered clockwise
// on screen (a boundary face's first outward from its visible cell, so the order says whether the
// ray enters or leaves), planes about the snapped corner 0, flags; `far` filled for kFarFace.
bool set_up_face(const ViewSetup& view, FaceId f, FaceSetup& out, FarFaceEdges& far);

// Faces with a visible side that are not drawn (zero snapped area or off screen), in parallel.
std::size_t count_undrawn_faces(const ViewSetup& view);

}  // namespace zs
