// 1:8 subdivision: edge index against brute force, counts (SPX1/2/3), conformity, exact
// midpoints, volume and per-child orientation, and deterministic numbering.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "datasets/generators.hpp"
#include "mesh_checks.hpp"
#include "zsweep/mesh/edge_index.hpp"
#include "zsweep/mesh/subdivide.hpp"

using namespace zs;

namespace {

std::vector<std::array<VertexId, 2>> brute_force_edges(const TetMesh& mesh) {
  std::set<std::array<VertexId, 2>> edges;
  for (const Tet& t : mesh.tets)
    for (const auto& [i, j] : kTetEdges) edges.insert({std::min(t[i], t[j]), std::max(t[i], t[j])});
  return {edges.begin(), edges.end()};
}

// Everything one level of subdivision promises, checked against its parent.
void check_one_level(const TetMesh& parent, const TetMesh& child) {
  const EdgeIndex edges = build_edge_index(parent);
  const std::size_t nv = parent.vertex_count();
  REQUIRE(child.cell_count() == 8 * parent.cell_count());
  REQUIRE(child.vertex_count() == nv + edges.edge_count());
  REQUIRE(check_mesh(child).ok());

  // Originals first, untouched; then midpoints in edge order, exact endpoint averages.
  bool originals = true, midpoints = true;
  for (std::size_t v = 0; v < nv; ++v)
    originals &= child.points[v] == parent.points[v] && child.scalars[v] == parent.scalars[v];
  for (std::size_t e = 0; e < edges.edge_count(); ++e) {
    const auto [a, b] = edges.endpoints(e);
    midpoints &= a < b && child.points[nv + e] == (parent.points[a] + parent.points[b]) * 0.5 &&
                 child.scalars[nv + e] == 0.5 * (parent.scalars[a] + parent.scalars[b]);
  }
  CHECK(originals);
  CHECK(midpoints);

  // Children keep their parent's sign; none is flat unless the parent is. Totals are summed with
  // compensation: a plain sum over millions of tets drifts by more than the 1e-12 checked here.
  test::CompensatedSum parent_volume, child_volume;
  bool signs = true, no_flat = true;
  for (std::size_t c = 0; c < parent.cell_count(); ++c) {
    const double pv = test::volume6(parent, c);
    parent_volume.add(std::fabs(pv));
    for (std::size_t k = 0; k < 8; ++k) {
      const double cv = test::volume6(child, 8 * c + k);
      child_volume.add(std::fabs(cv));
      signs &= (pv > 0) == (cv > 0) && (pv < 0) == (cv < 0);
      no_flat &= pv == 0 || cv != 0;
    }
  }
  CHECK(signs);
  CHECK(no_flat);
  CHECK(std::fabs(child_volume.value() - parent_volume.value()) <= 1e-12 * parent_volume.value());

  // Conforming: shared midpoints make each parent face exactly 4 child faces.
  const MeshTopology pt = build_topology(parent);
  const MeshTopology ct = build_topology(child);
  CHECK(ct.nonmanifold_faces == 0);
  CHECK(ct.boundary_faces == 4 * pt.boundary_faces);
  CHECK(ct.face_count() == 4 * pt.face_count() + 8 * parent.cell_count());
  // Euler characteristic is a topological invariant.
  const auto euler = [](const TetMesh& m, const MeshTopology& t) {
    return std::int64_t(m.vertex_count()) - std::int64_t(build_edge_index(m).edge_count()) +
           std::int64_t(t.face_count()) - std::int64_t(m.cell_count());
  };
  CHECK(euler(child, ct) == euler(parent, pt));
}

}  // namespace

TEST_CASE("edge index agrees with a brute-force edge set", "[mesh]") {
  GridFieldSpec spec;
  spec.nx = 3, spec.ny = 2, spec.nz = 4;
  for (const TetMesh& mesh : {generate_grid_field(spec), generate_ball(2, 1.0), generate_nonconvex(3)}) {
    const EdgeIndex index = build_edge_index(mesh);
    const auto want = brute_force_edges(mesh);
    REQUIRE(index.edge_count() == want.size());
    bool ok = true;
    for (std::size_t e = 0; e < want.size(); ++e) {
      ok &= index.endpoints(e) == want[e];
      ok &= index.find(want[e][0], want[e][1]) == e && index.find(want[e][1], want[e][0]) == e;
    }
    CHECK(ok);
    CHECK(index.find(0, 0) == kNoEdge);
    CHECK(index.find(0, static_cast<VertexId>(mesh.vertex_count())) == kNoEdge);
  }
}

TEST_CASE("1:8 subdivision of generated meshes: counts, midpoints, volume, conformity", "[mesh]") {
  GridFieldSpec spec;
  spec.nx = 3, spec.ny = 4, spec.nz = 2;
  spec.jitter = 0.4;
  TetMesh mixed = generate_grid_field(spec);
  // Mixed orientation, as in SPX: flip every third tet.
  for (std::size_t c = 0; c < mixed.cell_count(); c += 3) std::swap(mixed.tets[c][0], mixed.tets[c][1]);
  const std::vector<std::pair<const char*, TetMesh>> meshes{
      {"jittered grid, mixed orientation", mixed},
      {"ball 4", generate_ball(4, 2.0)},
      {"nonconvex 3", generate_nonconvex(3)},
  };
  for (const auto& [name, mesh] : meshes) {
    INFO(name);
    const TetMesh once = subdivide_1to8(mesh);
    check_one_level(mesh, once);
    check_one_level(once, subdivide_1to8(once));
    CHECK(test::same_bytes(once, subdivide_1to8(mesh)));
    CHECK(test::same_bytes(subdivide(mesh, 2), subdivide_1to8(once)));
  }
}

TEST_CASE("subdivide with 0 levels copies, negative levels throw", "[mesh]") {
  const TetMesh cube = generate_cube(2, 1.0);
  CHECK(test::same_bytes(subdivide(cube, 0), cube));
  CHECK_THROWS_AS(subdivide(cube, -1), std::invalid_argument);
}

TEST_CASE("SPX1 and SPX2 have the paper's tet counts and stay conforming", "[mesh]") {
  const TetMesh spx = test::load_spx();
  if (spx.tets.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const TetMesh spx1 = subdivide_1to8(spx);
  const TetMesh spx2 = subdivide_1to8(spx1);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("subdivide SPX -> SPX2: %.3f s (%zu vertices)\n", s, spx2.vertex_count());
  CHECK(spx1.cell_count() == 103'488);
  CHECK(spx2.cell_count() == 827'904);
  // SPX's mixed orientation (12,924 negative, 12 positive) is kept child by child.
  const MeshCheck mc = check_mesh(spx2);
  CHECK(mc.negative_cells == 12'924 * 64);
  CHECK(mc.positive_cells == 12 * 64);
  CHECK(mc.zero_volume_cells == 0);
  check_one_level(spx, spx1);
  check_one_level(spx1, spx2);
}

TEST_CASE("SPX3 has 6,623,232 tets", "[mesh][slow]") {
  const TetMesh spx = test::load_spx();
  if (spx.tets.empty()) return;
  const TetMesh spx2 = subdivide(spx, 2);
  const auto t0 = std::chrono::steady_clock::now();
  const TetMesh spx3 = subdivide(spx, 3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("subdivide(SPX, 3): %.3f s (%zu vertices, %zu tets)\n", s, spx3.vertex_count(), spx3.cell_count());
  CHECK(spx3.cell_count() == 6'623'232);
  CHECK(spx3.vertex_count() == spx2.vertex_count() + build_edge_index(spx2).edge_count());
  check_one_level(spx2, spx3);
}
