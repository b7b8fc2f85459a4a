#include "zsweep/raster/view_setup.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>

#include "zsweep/core/worker_pool.hpp"
#include "zsweep/raster/fixed_point.hpp"

namespace zs {
namespace {

// Plane v = va + vx·(x − xa) + vy·(y − ya) through three screen points carrying value v.
// A degenerate (zero unsnapped area) triangle gets a constant plane.
struct PlaneFit {
  double vx = 0, vy = 0;
};
PlaneFit fit_plane(const Vec3& a, const Vec3& b, const Vec3& c, double va, double vb, double vc) {
  const double e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - a.x, e2y = c.y - a.y;
  const double det = e1x * e2y - e1y * e2x;
  if (det == 0) return {};
  const double d1 = vb - va, d2 = vc - va;
  return {(d1 * e2y - d2 * e1y) / det, (e1x * d2 - e2x * d1) / det};
}

// Sign of twice the snapped area, exact for coordinates up to ±2^62 sub-pixels (far faces reach
// ±2^56).
int area2_sign(const std::int64_t (&X)[3], const std::int64_t (&Y)[3]) {
  const Int128 a = Int128(X[1] - X[0]) * (Y[2] - Y[0]) - Int128(Y[1] - Y[0]) * (X[2] - X[0]);
  return (a > 0) - (a < 0);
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

std::size_t view_setup_bytes(const ViewSetup& v) {
  return v.screen.capacity() * sizeof(Vec3) + v.faces.capacity() * sizeof(FaceSetup) +
         (v.face_near.capacity() + v.face_target.capacity()) * sizeof(float) + v.far_faces.capacity() * sizeof(FarFaceEdges);
}

ViewSetup make_view_setup(const Scene& scene, const MeshTopology& topo, const Camera& camera, const EmptySpace* skipped) {
  ViewSetup vs;
  ViewSetupScratch scratch;
  make_view_setup(scene, topo, camera, skipped, vs, scratch);
  return vs;
}

void make_view_setup(const Scene& scene, const MeshTopology& topo, const Camera& camera, const EmptySpace* skipped,
                     ViewSetup& vs, ViewSetupScratch& scratch) {
  const TetMesh& mesh = *scene.mesh;
  vs.far_faces.clear();
  vs.empty_faces = 0;
  vs.orthographic = camera.orthographic();
  const bool skipping = skipped && skipped->active();
  const std::array<CellId, 2>* face_cells = skipping ? skipped->face_cells.data() : topo.face_cells.data();
  vs.face_cells = face_cells;
  vs.screen.resize(mesh.vertex_count());
  BigVector<double>& scalar = scratch.scalar;  // normalised, shared by every face of a vertex
  scalar.resize(mesh.vertex_count());
  parallel_for(0, mesh.vertex_count(), 8192, [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      vs.screen[i] = camera.to_screen(mesh.points[i]);
      scalar[i] = scene.range.normalise(mesh.scalars[i]);
    }
  });

  const std::size_t nf = topo.face_count();
  vs.faces.resize(nf);
  vs.face_near.resize(nf);
  vs.face_target.resize(nf);
  const int W = camera.width(), H = camera.height();
  std::atomic<std::size_t> empty{0};
  std::mutex far_mutex;
  parallel_for(0, nf, 4096, [&](const auto& r) {
    std::size_t local_empty = 0;
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      FaceSetup& fs = vs.faces[f];
      const std::array<CellId, 2>& cells = face_cells[f];
      if (cells[0] == kNoCell) {  // no visible side: empty space or inside a region, never projected
        fs = FaceSetup{};
        fs.tag = FaceSetup::kEmptyFace;
        vs.face_near[f] = 0;
        continue;
      }
      std::array<VertexId, 3> v = topo.faces[f];
      const bool boundary = cells[1] == kNoCell;
      if (boundary) {
        // Order the vertices outward from the face's visible cell (its own, not its region's
        // label), so the snapped area's sign says whether the ray enters or leaves the mesh (the
        // visible region) here.
        const std::array<CellId, 2>& own = topo.face_cells[f];
        const CellId c = skipping && skipped->hidden[own[0]] ? own[1] : own[0];
        int k = 0;
        while (topo.cell_faces[c][k] != f) ++k;
        v = topo.outward_face(mesh, c, k);
        if (topo.cell_orientation[c] < 0) std::swap(v[1], v[2]);
      }
      const Vec3 a = vs.screen[v[0]], b = vs.screen[v[1]], c = vs.screen[v[2]];
      vs.face_near[f] = static_cast<float>(std::max(0.0, std::min({a.z, b.z, c.z})));
      std::int32_t X[3] = {snap(a.x), snap(b.x), snap(c.x)};
      std::int32_t Y[3] = {snap(a.y), snap(b.y), snap(c.y)};
      const bool far = beyond_guard(a.x) || beyond_guard(b.x) || beyond_guard(c.x) || beyond_guard(a.y) ||
                       beyond_guard(b.y) || beyond_guard(c.y);
      // Far faces only: their exact coordinates and orientation, in 128 bits.
      std::int64_t FX[3] = {}, FY[3] = {};
      if (far) {
        FX[0] = snap_far(a.x), FX[1] = snap_far(b.x), FX[2] = snap_far(c.x);
        FY[0] = snap_far(a.y), FY[1] = snap_far(b.y), FY[2] = snap_far(c.y);
      }
      const std::int64_t ar = far ? area2_sign(FX, FY) : area2(X[0], Y[0], X[1], Y[1], X[2], Y[2]);  // sign only
      const bool off_screen = std::max({a.x, b.x, c.x}) < 0 || std::min({a.x, b.x, c.x}) > W ||
                              std::max({a.y, b.y, c.y}) < 0 || std::min({a.y, b.y, c.y}) > H;
      if (ar == 0 || off_screen) {
        fs = FaceSetup{};
        fs.tag = FaceSetup::kEmptyFace;
        ++local_empty;
        continue;
      }
      Vec3 pa = a, pb = b, pc = c;
      if (ar < 0) {
        std::swap(X[1], X[2]);
        std::swap(Y[1], Y[2]);
        std::swap(FX[1], FX[2]);
        std::swap(FY[1], FY[2]);
        std::swap(pb, pc);
      }
      if (far) {
        const std::lock_guard<std::mutex> lock(far_mutex);
        vs.far_faces.push_back(far_face_edges(static_cast<std::uint32_t>(f), FX, FY));
      }
      // Screen-space outward normal of a world-positive ordering points into the cell (the
      // world→screen map flips handedness), so a clockwise snapped triangle faces away; a
      // mirrored camera (Camera::mirrored) flips that once more.
      const bool enters = camera.mirrored() ? ar < 0 : ar > 0;
      const std::uint32_t flags =
          (!boundary ? 0u : (enters ? kBoundaryEnter : kBoundaryExit)) | (far ? kFarFace : 0u);
      for (int i = 0; i < 3; ++i) {
        fs.X[i] = X[i];
        fs.Y[i] = Y[i];
      }
      const double sa = scalar[v[0]];
      const double sb = scalar[v[ar < 0 ? 2 : 1]];
      const double sc = scalar[v[ar < 0 ? 1 : 2]];
      auto q_of = [&](const Vec3& p) { return vs.orthographic ? p.z : 1.0 / p.z; };
      auto p_of = [&](const Vec3& p, double s) { return vs.orthographic ? s : s / p.z; };
      const PlaneFit qf = fit_plane(pa, pb, pc, q_of(pa), q_of(pb), q_of(pc));
      const PlaneFit pf = fit_plane(pa, pb, pc, p_of(pa, sa), p_of(pb, sb), p_of(pc, sc));
      // The reference point is near the snapped vertex 0: evaluate the true planes there.
      const double xa = plane_origin(X[0]), ya = plane_origin(Y[0]);
      fs.qx = static_cast<float>(qf.vx);
      fs.qy = static_cast<float>(qf.vy);
      fs.qa = static_cast<float>(q_of(pa) + qf.vx * (xa - pa.x) + qf.vy * (ya - pa.y));
      fs.px = static_cast<float>(pf.vx);
      fs.py = static_cast<float>(pf.vy);
      fs.pa = static_cast<float>(p_of(pa, sa) + pf.vx * (xa - pa.x) + pf.vy * (ya - pa.y));
      fs.tag = static_cast<std::uint32_t>(f) | flags;
    }
    empty += local_empty;
  });
  vs.empty_faces = empty.load();
  std::sort(vs.far_faces.begin(), vs.far_faces.end(),
            [](const FarFaceEdges& x, const FarFaceEdges& y) { return x.face < y.face; });

  // Target z: farthest vertex over each vertex's face use set, read at the face's leading
  // (nearest, lowest id on ties) vertex. The projected faces of a vertex are those of its visible
  // cells (with uniform regions, a subset: counting their inner faces only moves a target
  // farther), and any two vertices of a tet share a face, so that is the farthest vertex of its
  // visible cells: gathered from the cell use set rather than a face use set 1.5 times its size.
  BigVector<float>& cell_far = scratch.cell_far;
  cell_far.resize(mesh.cell_count());
  parallel_for(0, mesh.cell_count(), 8192, [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) {
      const bool visible = !skipping || !skipped->hidden[c];
      float far = -std::numeric_limits<float>::infinity();  // an invisible cell sets no target
      if (visible)
        for (VertexId u : mesh.tets[c]) far = std::max(far, static_cast<float>(vs.screen[u].z));
      cell_far[c] = far;
    }
  });
  BigVector<float>& vertex_far = scratch.vertex_far;
  vertex_far.resize(mesh.vertex_count());
  parallel_for(0, mesh.vertex_count(), 4096, [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      float far = static_cast<float>(vs.screen[v].z);
      for (std::uint32_t c : topo.vertex_cells.row(v)) far = std::max(far, cell_far[c]);
      vertex_far[v] = far;
    }
  });
  parallel_for(0, nf, 8192, [&](const auto& r) {
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      const auto& v = topo.faces[f];  // ascending ids: the first minimum wins ties
      VertexId lead = v[0];
      for (VertexId u : v)
        if (vs.screen[u].z < vs.screen[lead].z) lead = u;
      vs.face_target[f] = vertex_far[lead];
    }
  });
}

}  // namespace zs
