#include "zsweep/raster/view_setup.hpp"

#include <algorithm>
#include <limits>

#include "zsweep/core/worker_pool.hpp"
#include "zsweep/raster/fixed_point.hpp"

namespace zs {

std::size_t view_setup_bytes(const ViewSetup& v) {
  return v.screen.capacity() * sizeof(Vec3) + v.snapped.capacity() * sizeof(SnappedVertex) +
         v.scalar.capacity() * sizeof(double) +
         v.vertex_target.capacity() * sizeof(float);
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
  const bool skipping = skipped && skipped->active();
  vs.face_cells = skipping ? skipped->face_cells.data() : topo.face_cells.data();
  vs.mesh = &mesh;
  vs.topo = &topo;
  vs.hidden = skipping ? skipped->hidden.data() : nullptr;
  vs.face_count = topo.face_count();
  vs.width = camera.width();
  vs.height = camera.height();
  vs.orthographic = camera.orthographic();
  vs.mirrored = camera.mirrored();
  vs.screen.resize(mesh.vertex_count());
  vs.snapped.resize(mesh.vertex_count());
  vs.scalar.resize(mesh.vertex_count());  // normalised, shared by every face of a vertex
  const double W = vs.width, H = vs.height;
  parallel_for(0, mesh.vertex_count(), 8192, [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3 p = camera.to_screen(mesh.points[i]);
      vs.screen[i] = p;
      using S = SnappedVertex;
      const std::uint32_t code = (p.x < 0 ? S::kLeftOf : 0) | (p.x > W ? S::kRightOf : 0) | (p.y < 0 ? S::kAbove : 0) |
                                 (p.y > H ? S::kBelow : 0) |
                                 (beyond_guard(p.x) || beyond_guard(p.y) ? S::kBeyondGuard : 0);
      vs.snapped[i] = {snap(p.x), snap(p.y), static_cast<float>(p.z), code};
      vs.scalar[i] = scene.range.normalise(mesh.scalars[i]);
    }
  });

  // Target z: farthest vertex over each vertex's face use set, read at the face's leading
  // (nearest, lowest id on ties) vertex (face_target). The projected faces of a vertex are those
  // of its visible cells (with uniform regions, a subset: counting their inner faces only moves a
  // target farther), and any two vertices of a tet share a face, so that is the farthest vertex
  // of its visible cells: gathered from the cell use set rather than a face use set 1.5 times its
  // size.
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
  vs.vertex_target.resize(mesh.vertex_count());
  parallel_for(0, mesh.vertex_count(), 4096, [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      float far = static_cast<float>(vs.screen[v].z);
      for (std::uint32_t c : topo.vertex_cells.row(v)) far = std::max(far, cell_far[c]);
      vs.vertex_target[v] = far;
    }
  });
}

}  // namespace zs
