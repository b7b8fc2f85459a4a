#include "zsweep/raster/face_setup.hpp"

#include <atomic>

#include "zsweep/core/worker_pool.hpp"

namespace zs {
namespace {

// Plane v = va + vx·(x − xa) + vy·(y − ya) through three screen points carrying value v, for
// two values at once (they share the triangle). A degenerate (zero unsnapped area) triangle gets
// constant planes.
struct PlaneFit {
  double vx = 0, vy = 0;
};
std::array<PlaneFit, 2> fit_planes(const Vec3& a, const Vec3& b, const Vec3& c, const double (&va)[2],
                                   const double (&vb)[2], const double (&vc)[2]) {
  const double e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - a.x, e2y = c.y - a.y;
  const double det = e1x * e2y - e1y * e2x;
  if (det == 0) return {};
  const double inv = 1.0 / det;
  std::array<PlaneFit, 2> fits;
  for (int k = 0; k < 2; ++k) {
    const double d1 = vb[k] - va[k], d2 = vc[k] - va[k];
    fits[k] = {(d1 * e2y - d2 * e1y) * inv, (e1x * d2 - e2x * d1) * inv};
  }
  return fits;
}

// The same edge functions (and top-left rule) as rasterize_face_spans, expanded about the
// origin so that they can be evaluated anywhere on screen in 128 bits.
FarFaceEdges far_face_edges(std::uint32_t face, const std::int64_t (&X)[3], const std::int64_t (&Y)[3]) {
  FarFaceEdges e{};
  e.face = face;
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const std::int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
    const int bias = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
    e.a[i] = -dy;
    e.b[i] = dx;
    e.c[i] = Int128(dy) * X[i] - Int128(dx) * Y[i] + bias;
  }
  return e;
}

}  // namespace

bool set_up_face(const ViewSetup& view, FaceId f, FaceSetup& fs, FarFaceEdges& far) {
  const std::array<CellId, 2>& cells = view.face_cells[f];
  if (cells[0] == kNoCell) return false;  // no visible side: empty space or inside a region
  const MeshTopology& topo = *view.topo;
  std::array<VertexId, 3> v = topo.faces[f];
  const bool boundary = cells[1] == kNoCell;
  if (boundary) [[unlikely]] {
    // Order the vertices outward from the face's visible cell (its own, not its region's
    // label), so the snapped area's sign says whether the ray enters or leaves the mesh (the
    // visible region) here.
    const std::array<CellId, 2>& own = topo.face_cells[f];
    const CellId c = view.hidden && view.hidden[own[0]] ? own[1] : own[0];
    int k = 0;
    while (topo.cell_faces[c][k] != f) ++k;
    v = topo.outward_face(*view.mesh, c, k);
    if (topo.cell_orientation[c] < 0) std::swap(v[1], v[2]);
  }
  FaceCorners corners(view, v);
  const int ar = corners.orientation();
  if (ar == 0 || corners.off_screen()) return false;
  Vec3 pa = corners.p[0], pb = corners.p[1], pc = corners.p[2];
  std::int32_t* X = corners.X;
  std::int32_t* Y = corners.Y;
  if (ar < 0) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    std::swap(pb, pc);
  }
  if (corners.far()) [[unlikely]] {
    std::int64_t FX[3], FY[3];
    corners.far_coordinates(FX, FY);
    if (ar < 0) {
      std::swap(FX[1], FX[2]);
      std::swap(FY[1], FY[2]);
    }
    far = far_face_edges(static_cast<std::uint32_t>(f), FX, FY);
  }
  // Screen-space outward normal of a world-positive ordering points into the cell (the
  // world→screen map flips handedness), so a clockwise snapped triangle faces away; a
  // mirrored camera (Camera::mirrored) flips that once more.
  const bool enters = view.mirrored ? ar < 0 : ar > 0;
  const std::uint32_t flags =
      (!boundary ? 0u : (enters ? kBoundaryEnter : kBoundaryExit)) | (corners.far() ? kFarFace : 0u);
  for (int i = 0; i < 3; ++i) {
    fs.X[i] = X[i];
    fs.Y[i] = Y[i];
  }
  const double sa = view.scalar[v[0]];
  const double sb = view.scalar[v[ar < 0 ? 2 : 1]];
  const double sc = view.scalar[v[ar < 0 ? 1 : 2]];
  const bool ortho = view.orthographic;
  auto q_of = [&](const Vec3& p) { return ortho ? p.z : 1.0 / p.z; };
  auto p_of = [&](const Vec3& p, double s) { return ortho ? s : s / p.z; };
  const double va[2] = {q_of(pa), p_of(pa, sa)}, vb[2] = {q_of(pb), p_of(pb, sb)}, vc[2] = {q_of(pc), p_of(pc, sc)};
  const auto [qf, pf] = fit_planes(pa, pb, pc, va, vb, vc);
  // The reference point is near the snapped vertex 0: evaluate the true planes there.
  const double xa = plane_origin(X[0]), ya = plane_origin(Y[0]);
  fs.qx = static_cast<float>(qf.vx);
  fs.qy = static_cast<float>(qf.vy);
  fs.qa = static_cast<float>(va[0] + qf.vx * (xa - pa.x) + qf.vy * (ya - pa.y));
  fs.px = static_cast<float>(pf.vx);
  fs.py = static_cast<float>(pf.vy);
  fs.pa = static_cast<float>(va[1] + pf.vx * (xa - pa.x) + pf.vy * (ya - pa.y));
  fs.tag = static_cast<std::uint32_t>(f) | flags;
  return true;
}

std::size_t count_undrawn_faces(const ViewSetup& view) {
  std::atomic<std::size_t> undrawn{0};
  parallel_for(0, view.face_count, 8192, [&](const auto& r) {
    std::size_t mine = 0;
    for (std::size_t f = r.begin(); f != r.end(); ++f)
      if (view.face_cells[f][0] != kNoCell && !FaceBox(view, static_cast<FaceId>(f)).drawn) ++mine;
    undrawn += mine;
  });
  return undrawn.load();
}

}  // namespace zs
