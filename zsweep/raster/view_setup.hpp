// ViewSetup: everything per frame that depends only on the camera — screen-space vertices, their
// scalars and target depths — and FaceSetup, one face ready to rasterise, formed from them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/raster/fixed_point.hpp"
#include "zsweep/render/empty_space.hpp"
#include "zsweep/render/scene.hpp"

namespace zs {

// Entry flags: what compositing must know about the face an intersection came from.
inline constexpr std::uint32_t kFaceIdMask = (1u << 29) - 1;
inline constexpr std::uint32_t kFarFace = 1u << 29;        // a vertex beyond the guard band
inline constexpr std::uint32_t kBoundaryEnter = 1u << 30;  // boundary face, ray enters the mesh
inline constexpr std::uint32_t kBoundaryExit = 1u << 31;   // boundary face, ray leaves the mesh

// A face ready to rasterise. The planes give, at a pixel centre (px, py) in pixels,
// q = qa + qx·(px − xa) + qy·(py − ya) and likewise p, where (xa, ya) is the snapped vertex 0
// rounded down to 1/256 pixel (plane_origin).
// Orthographic: q is depth and p the normalised scalar. Perspective: q = 1/depth, p = s/depth.
struct FaceSetup {
  std::int32_t X[3], Y[3];  // snapped, ordered so area2 > 0 (clamped to the guard band if kFarFace)
  float qa, qx, qy;
  float pa, px, py;
  std::uint32_t tag;        // face id | kFarFace | kBoundaryEnter / kBoundaryExit
};

// The exact coverage of a kFarFace: E_i = a_i·X + b_i·Y + c_i at a snapped pixel centre (X, Y),
// top-left bias included; a centre is covered iff all three are ≥ 0.
struct FarFaceEdges {
  std::uint32_t face;
  std::int64_t a[3], b[3];
  Int128 c[3];
};

// A vertex as culling reads it: snapped (clamped to the guard band), its depth in float (the
// nearest of a face's, never negative, is the face's sweep key) and where it lies off screen.
struct SnappedVertex {
  std::int32_t X, Y;
  float depth;
  std::uint32_t code;  // kLeftOf | kRightOf | kAbove | kBelow | kBeyondGuard
  static constexpr std::uint32_t kLeftOf = 1, kRightOf = 2, kAbove = 4, kBelow = 8, kOffScreen = 15;
  static constexpr std::uint32_t kBeyondGuard = 16;
};

// What a frame keeps of the camera: per vertex only. A face's set-up (FaceSetup) is formed where
// it is swept, from its three vertices here: it costs a few dozen operations, which is less than
// writing a FaceSetup for every face of the mesh each frame (first-touched memory on a large
// mesh) and reading it back in sweep order, a cache miss per face.
struct ViewSetup {
  BigVector<Vec3> screen;     // per vertex: (x, y, depth)
  BigVector<SnappedVertex> snapped;  // per vertex
  BigVector<double> scalar;   // per vertex: normalised scalar
  // per vertex: the paper's target z when a face whose nearest vertex this is gets swept, i.e.
  // the depth of the farthest vertex of the vertex's face use set
  BigVector<float> vertex_target;
  // The two cells of each face as the sweep sees them (to order near-tied entries): the mesh's,
  // or, when cells are skipped as empty space, the visible region's (EmptySpace::face_cells).
  const std::array<CellId, 2>* face_cells = nullptr;
  const TetMesh* mesh = nullptr;
  const MeshTopology* topo = nullptr;
  const std::uint8_t* hidden = nullptr;  // per cell, when skipping: 1 if invisible
  std::size_t face_count = 0;
  int width = 0, height = 0;
  bool orthographic = true;
  bool mirrored = false;  // Camera::mirrored
};

// The per-vertex and per-cell temporaries of a view set-up, kept by a Renderer between frames
// so a later frame of the same mesh writes into memory the first one already faulted in.
struct ViewSetupScratch {
  BigVector<float> cell_far;  // per cell: farthest vertex depth (-inf if invisible)
  std::size_t bytes() const { return cell_far.capacity() * sizeof(float); }
};

// Bytes held by a view set-up's arrays (capacities, so a reused set-up counts what it keeps).
std::size_t view_setup_bytes(const ViewSetup& view);

// Parallel over vertices and cells. Requires fewer than 2^29 faces. With `empty` active, the
// faces are those of the visible region: a face with no visible cell is never drawn, and a face
// between a visible and an invisible cell is a boundary face, oriented outward from its visible
// cell. `scene`, `topo` and `empty` must outlive the set-up (it points into them).
ViewSetup make_view_setup(const Scene& scene, const MeshTopology& topo, const Camera& camera,
                          const EmptySpace* empty = nullptr);
// The same set-up written into `view`, reusing its arrays and `scratch`'s (every element is
// rewritten, so nothing of the previous frame survives).
void make_view_setup(const Scene& scene, const MeshTopology& topo, const Camera& camera, const EmptySpace* empty,
                     ViewSetup& view, ViewSetupScratch& scratch);

}  // namespace zs
