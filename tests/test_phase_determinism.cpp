// The parallel phases before the sweep (issue 18): subdivision, topology, octree, empty space,
// view set-up and binning give the same arrays, element for element, on 1, 2 and 3 workers (a
// face's set-up is a function of the view's per-vertex arrays, which are compared).
#include <catch2/catch.hpp>

#include <cstring>

#include "datasets/generators.hpp"
#include "zsweep/core/worker_pool.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/mesh/subdivide.hpp"
#include "zsweep/raster/face_setup.hpp"
#include "zsweep/render/empty_space.hpp"
#include "zsweep/sweep/face_bins.hpp"
#include "zsweep/sweep/face_octree.hpp"
#include "zsweep/sweep/sweep_key.hpp"

using namespace zs;

namespace {

struct Phases {
  TetMesh mesh;
  MeshTopology topo;
  FaceOctree octree;
  EmptySpace empty;
  ViewSetup view;
  FaceBins bins;
  std::size_t undrawn = 0;  // faces with a visible side not drawn, as binning counts them
};

const TransferFunction kLowEmpty{{0.0, 0.35, 0.5, 1.0},
                                 {{0, 0, 0, 0}, {0, 0, 0, 0}, {0.2, 0.8, 0.4, 1.5}, {1.0, 0.3, 0.1, 4.0}}};

Phases run_phases(int workers) {
  const ConcurrencyScope scope(workers);
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 8;  // over 4 of build_topology's 1024-vertex chunks once subdivided
  g.jitter = 0.3;
  Phases p;
  p.mesh = subdivide_1to8(generate_grid_field(g));
  p.topo = build_topology(p.mesh);
  p.octree = build_face_octree(p.mesh, p.topo, 32);
  const Scene scene = make_scene(p.mesh, kLowEmpty, LengthUnit::Diagonal);
  p.empty = find_empty_space(scene, p.topo);
  CameraSpec spec;
  spec.width = 80;
  spec.height = 72;
  spec.rot_y_deg = 30;
  spec.rot_x_deg = 10;
  spec.zoom = 3;  // some faces off screen: not drawn
  const Camera camera(spec, scene.bounds);
  p.view = make_view_setup(scene, p.topo, camera, &p.empty);
  std::vector<PixelRect> tiles;
  for (int y = 0; y < 72; y += 9)
    for (int x = 0; x < 80; x += 10) tiles.push_back({x, y, x + 10, y + 9});
  p.undrawn = bin_faces(p.view, tiles, 80, 72, p.bins);
  REQUIRE(p.undrawn == count_undrawn_faces(p.view));
  return p;
}

template <class A, class B>
bool same_bytes(const A& a, const B& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

}  // namespace

TEST_CASE("the set-up phases give identical arrays on every worker count", "[renderer][determinism]") {
  const Phases one = run_phases(1);
  REQUIRE(one.mesh.vertex_count() > 4 * 1024);
  REQUIRE(one.empty.cells_skipped > 0);
  REQUIRE(one.bins.size() > one.view.face_count / 4);
  REQUIRE(one.undrawn > 0);
  for (int workers : {2, 3}) {
    INFO("workers " << workers);
    const Phases p = run_phases(workers);
    REQUIRE(same_bytes(p.mesh.points, one.mesh.points));
    REQUIRE(same_bytes(p.mesh.scalars, one.mesh.scalars));
    REQUIRE(same_bytes(p.mesh.tets, one.mesh.tets));
    REQUIRE(same_bytes(p.topo.faces, one.topo.faces));
    REQUIRE(same_bytes(p.topo.face_cells, one.topo.face_cells));
    REQUIRE(same_bytes(p.topo.cell_faces, one.topo.cell_faces));
    REQUIRE(p.topo.vertex_cells.offsets == one.topo.vertex_cells.offsets);
    REQUIRE(p.topo.vertex_cells.items == one.topo.vertex_cells.items);
    REQUIRE(p.topo.cell_orientation == one.topo.cell_orientation);
    REQUIRE(p.octree.leaf_faces.offsets == one.octree.leaf_faces.offsets);
    REQUIRE(p.octree.leaf_faces.items == one.octree.leaf_faces.items);
    REQUIRE(same_bytes(p.empty.face_cells, one.empty.face_cells));
    REQUIRE(same_bytes(p.view.screen, one.view.screen));
    REQUIRE(same_bytes(p.view.scalar, one.view.scalar));
    REQUIRE(same_bytes(p.view.vertex_target, one.view.vertex_target));
    REQUIRE(p.undrawn == one.undrawn);
    REQUIRE(p.bins.tiles == one.bins.tiles);
    for (std::size_t t = 0; t < one.bins.tiles; ++t) {
      std::vector<std::uint64_t> mine, theirs;
      p.bins.append_tile(t, mine);
      one.bins.append_tile(t, theirs);
      REQUIRE(mine == theirs);
    }
  }
}

TEST_CASE("binning into a frame's bins again gives fresh bins' keys and reuses its scratch", "[renderer][determinism]") {
  Phases p = run_phases(2);
  std::vector<PixelRect> tiles;
  for (int y = 0; y < 72; y += 9)
    for (int x = 0; x < 80; x += 10) tiles.push_back({x, y, x + 10, y + 9});
  // The same view binned again into the bins it filled: every face is listed where a fresh
  // binning lists it.
  const std::size_t scratch_bytes = p.bins.scratch_bytes();
  REQUIRE(scratch_bytes > 0);
  REQUIRE_FALSE(p.bins.scratch.empty());
  const FaceBins::Listed* listed = p.bins.scratch[0].value.listed.data();
  std::vector<std::vector<std::uint64_t>> fresh(p.bins.tiles);
  for (std::size_t t = 0; t < p.bins.tiles; ++t) p.bins.append_tile(t, fresh[t]);
  // Whatever the scratch holds from before must not matter: plant in each tile's stamp the id of
  // the first face binning will list there.
  std::vector<std::uint32_t>& stamp = p.bins.scratch[0].value.stamp;
  REQUIRE(stamp.size() == p.bins.tiles);
  for (std::size_t t = 0; t < p.bins.tiles; ++t)
    if (!fresh[t].empty()) stamp[t] = key_id(fresh[t].front());
  {
    const ConcurrencyScope scope(2);
    REQUIRE(bin_faces(p.view, tiles, 80, 72, p.bins) == p.undrawn);
  }
  for (std::size_t t = 0; t < p.bins.tiles; ++t) {
    std::vector<std::uint64_t> again;
    p.bins.append_tile(t, again);
    REQUIRE(again == fresh[t]);
  }
  // One chunk of faces, so one binning worker, whose buffer held the chunk before.
  REQUIRE(p.view.face_count <= FaceBins::kChunkFaces);
  CHECK(p.bins.scratch_bytes() == scratch_bytes);
  CHECK(p.bins.scratch[0].value.listed.data() == listed);
}
