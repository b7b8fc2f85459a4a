// The paper's target z, by its definition: a face's target is the depth of the farthest vertex
// of the face use set of its leading (nearest, lowest id on ties) vertex, over the faces that are
// projected (with empty-space skipping, those with a visible cell). The view set-up gathers it
// from cell use sets instead (per vertex; face_target reads it at the face's leading vertex);
// this checks it against faces found by brute force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

#include "datasets/generators.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/raster/face_setup.hpp"
#include "zsweep/render/empty_space.hpp"

using namespace zs;

namespace {

std::vector<float> targets_by_definition(const TetMesh& mesh, const MeshTopology& topo, const ViewSetup& view) {
  const std::size_t nv = mesh.vertex_count(), nf = topo.face_count();
  std::vector<float> vertex_far(nv);
  for (std::size_t v = 0; v < nv; ++v) vertex_far[v] = static_cast<float>(view.screen[v].z);
  for (std::size_t f = 0; f < nf; ++f) {
    if (view.face_cells[f][0] == kNoCell) continue;  // no visible cell: never projected
    float far = -std::numeric_limits<float>::infinity();
    for (VertexId u : topo.faces[f]) far = std::max(far, static_cast<float>(view.screen[u].z));
    for (VertexId u : topo.faces[f]) vertex_far[u] = std::max(vertex_far[u], far);
  }
  std::vector<float> target(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    VertexId lead = topo.faces[f][0];
    for (VertexId u : topo.faces[f])
      if (view.screen[u].z < view.screen[lead].z) lead = u;
    target[f] = vertex_far[lead];
  }
  return target;
}

}  // namespace

TEST_CASE("target z is the farthest vertex of the leading vertex's face use set", "[sweep]") {
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 7;
  g.jitter = 0.3;
  const TetMesh mesh = generate_grid_field(g);
  const MeshTopology topo = build_topology(mesh);
  // Invisible below 0.35: cells skipped as empty space must not set targets.
  const TransferFunction low_empty{{0.0, 0.35, 0.5, 1.0},
                                   {{0, 0, 0, 0}, {0, 0, 0, 0}, {0.2, 0.8, 0.4, 1.5}, {1.0, 0.3, 0.1, 4.0}}};
  for (const TransferFunction* tf : {&low_empty, static_cast<const TransferFunction*>(nullptr)}) {
    const Scene scene = make_scene(mesh, tf ? *tf : builtin_transfer_function("default"), LengthUnit::Diagonal);
    const EmptySpace empty = find_empty_space(scene, topo);
    REQUIRE(empty.active() == (tf != nullptr));
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
      CameraSpec spec;
      spec.width = spec.height = 64;
      spec.rot_y_deg = 23;
      spec.rot_x_deg = 11;
      spec.projection = projection;
      const Camera camera(spec, scene.bounds);
      const ViewSetup view = make_view_setup(scene, topo, camera, &empty);
      const std::vector<float> want = targets_by_definition(mesh, topo, view);
      INFO((tf ? "empty space skipped" : "every cell visible") << (projection == Projection::Perspective ? ", perspective" : ", orthographic"));
      std::size_t differ = 0;
      for (FaceId f = 0; f < topo.face_count(); ++f) differ += want[f] != face_target(view, f);
      REQUIRE(differ == 0);
    }
  }
}
