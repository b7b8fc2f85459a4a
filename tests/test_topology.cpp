// build_topology against SPX's published counts, brute-force use sets on small generated meshes
// and the exact face/edge counts of hex grids (Euler characteristic 1 for a box).
#include <chrono>
#include <cstdio>

#include "datasets/generators.hpp"
#include "mesh_checks.hpp"
#include "zsweep/mesh/edge_index.hpp"
#include "zsweep/mesh/subdivide.hpp"

using namespace zs;

TEST_CASE("SPX topology has the published face counts", "[mesh]") {
  const TetMesh spx = test::load_spx();
  if (spx.tets.empty()) return;
  REQUIRE(spx.vertex_count() == 2896);
  REQUIRE(spx.cell_count() == 12936);
  const MeshTopology topo = build_topology(spx);
  CHECK(topo.face_count() == 27252);
  CHECK(topo.boundary_faces == 2760);
  CHECK(topo.nonmanifold_faces == 0);
  test::check_topology_invariants(spx, topo, false);
}

TEST_CASE("topology invariants hold on generated meshes, use sets by brute force", "[mesh]") {
  GridFieldSpec jittered;
  jittered.nx = 3, jittered.ny = 4, jittered.nz = 2;
  jittered.jitter = 0.3;
  GridFieldSpec six = jittered;
  six.split = HexSplit::Six;
  const std::vector<std::pair<const char*, TetMesh>> meshes{
      {"grid 3x4x2 five, jittered", generate_grid_field(jittered)},
      {"grid 3x4x2 six, jittered", generate_grid_field(six)},
      {"cube 3", generate_cube(3, 1.0)},
      {"ball 4", generate_ball(4, 1.0)},
      {"nonconvex 3", generate_nonconvex(3)},
  };
  for (const auto& [name, mesh] : meshes) {
    INFO(name);
    REQUIRE(check_mesh(mesh).ok());
    const MeshTopology topo = build_topology(mesh);
    test::check_topology_invariants(mesh, topo, true);
  }
}

namespace {

struct GridCounts {
  std::size_t vertices, edges, faces, boundary_faces, cells;
};

// Derived per split: every quad of the grid is cut into 2 triangles; inside each hex the 5-tet
// split adds 4 faces (the centre tet's) and no edge, the 6-tet split 6 faces and 1 edge (the main
// diagonal). The boundary is the box's 2(nx ny + ny nz + nz nx) quads, 2 triangles each.
GridCounts expected_grid_counts(std::size_t nx, std::size_t ny, std::size_t nz, HexSplit split) {
  const std::size_t hexes = nx * ny * nz;
  const std::size_t quads = (nx + 1) * ny * nz + nx * (ny + 1) * nz + nx * ny * (nz + 1);
  const std::size_t grid_edges = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz;
  const bool five = split == HexSplit::Five;
  return {(nx + 1) * (ny + 1) * (nz + 1), grid_edges + quads + (five ? 0 : hexes),
          2 * quads + (five ? 4 : 6) * hexes, 4 * (nx * ny + ny * nz + nz * nx), (five ? 5 : 6) * hexes};
}

}  // namespace

TEST_CASE("hex grids have the exact face and edge counts of their split", "[mesh]") {
  for (HexSplit split : {HexSplit::Five, HexSplit::Six, HexSplit::SixMirrored})
    for (const auto& [nx, ny, nz] : {std::array<int, 3>{1, 1, 1}, {2, 2, 2}, {2, 4, 6}, {7, 3, 5}, {8, 8, 8}}) {
      if (split == HexSplit::SixMirrored && (nx % 2 || ny % 2 || nz % 2)) continue;
      INFO("split " << int(split) << " dims " << nx << "x" << ny << "x" << nz);
      const TetMesh mesh = box_grid_mesh({nx, ny, nz}, {0, 0, 0}, {1, 2, 3}, split);
      const GridCounts want = expected_grid_counts(nx, ny, nz, split);
      const MeshTopology topo = build_topology(mesh);
      const std::size_t edges = build_edge_index(mesh).edge_count();
      CHECK(mesh.vertex_count() == want.vertices);
      CHECK(mesh.cell_count() == want.cells);
      CHECK(edges == want.edges);
      CHECK(topo.face_count() == want.faces);
      CHECK(topo.boundary_faces == want.boundary_faces);
      CHECK(topo.nonmanifold_faces == 0);
      // A box is a 3-ball: V - E + F - C = 1.
      CHECK(std::int64_t(mesh.vertex_count()) - std::int64_t(edges) + std::int64_t(topo.face_count()) -
                std::int64_t(mesh.cell_count()) ==
            1);
    }
}

TEST_CASE("SPX3 topology: counts and build time", "[mesh][slow]") {
  const TetMesh spx = test::load_spx();
  if (spx.tets.empty()) return;
  const TetMesh spx3 = subdivide(spx, 3);
  REQUIRE(spx3.cell_count() == 6'623'232);
  const auto t0 = std::chrono::steady_clock::now();
  const MeshTopology topo = build_topology(spx3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("build_topology(SPX3): %.3f s, %zu faces, %.1f MiB\n", s, topo.face_count(), topo.bytes() / 1048576.0);
  CHECK(topo.face_count() == 13'334'784);  // F <- 4F + 8C per level, from 27,252
  CHECK(topo.boundary_faces == 2760 * 64);
  CHECK(topo.nonmanifold_faces == 0);
  test::check_topology_invariants(spx3, topo, false);
}
