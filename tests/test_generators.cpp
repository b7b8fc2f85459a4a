// Synthetic generators: seeded determinism, validity and orientation, the cube's exact volume,
// the ball's convexity, the non-convex mesh's two parts and tunnel, Marschner–Lobb values.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "datasets/analytic_fields.hpp"
#include "datasets/generators.hpp"
#include "datasets/seeded_random.hpp"
#include "mesh_checks.hpp"

using namespace zs;

namespace {

double total_volume6(const TetMesh& m) {
  double v = 0;
  for (std::size_t c = 0; c < m.cell_count(); ++c) v += test::volume6(m, c);
  return v;
}

// Signed distances of every vertex to the plane of each boundary face, scaled to unit normals:
// the extreme values on the two sides over all faces that straddle most.
struct PlaneSides {
  double worst_straddle = 0;  // min(max above, max below) over faces: 0 for a convex mesh
};
PlaneSides boundary_plane_sides(const TetMesh& mesh, const MeshTopology& topo) {
  PlaneSides out;
  for (std::size_t f = 0; f < topo.face_count(); ++f) {
    if (!topo.is_boundary(static_cast<FaceId>(f))) continue;
    const auto& v = topo.faces[f];
    const Vec3 a = mesh.points[v[0]];
    const Vec3 n = normalized(cross(mesh.points[v[1]] - a, mesh.points[v[2]] - a));
    double above = 0, below = 0;
    for (const Vec3& p : mesh.points) {
      const double d = dot(n, p - a);
      above = std::max(above, d);
      below = std::max(below, -d);
    }
    out.worst_straddle = std::max(out.worst_straddle, std::min(above, below));
  }
  return out;
}

bool inside_tet(const TetMesh& m, const Tet& t, const Vec3& p) {
  const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]], &d = m.points[t[3]];
  const double v = signed_volume6(a, b, c, d);
  const double s[4] = {signed_volume6(p, b, c, d), signed_volume6(a, p, c, d), signed_volume6(a, b, p, d),
                       signed_volume6(a, b, c, p)};
  for (double x : s)
    if (x * v < 0) return false;
  return true;
}
bool inside_mesh(const TetMesh& m, const Vec3& p) {
  for (const Tet& t : m.tets)
    if (inside_tet(m, t, p)) return true;
  return false;
}

void require_valid_positive(const TetMesh& mesh) {
  const MeshCheck mc = check_mesh(mesh);
  REQUIRE(mc.ok());
  CHECK(mc.positive_cells == mesh.cell_count());
}

}  // namespace

TEST_CASE("SplitMix64 reproduces the reference sequence", "[mesh]") {
  SplitMix64 rng(0);
  CHECK(rng.next() == 0xe220a8397b1dcdafull);
  CHECK(hash_draw(0, 0) == 0xe220a8397b1dcdafull);
  CHECK(unit_double(~0ull) < 1.0);
}

TEST_CASE("grid fields are deterministic per seed", "[mesh]") {
  GridFieldSpec spec;
  spec.nx = 6, spec.ny = 5, spec.nz = 4;
  spec.jitter = 0.3;
  spec.seed = 42;
  const TetMesh a = generate_grid_field(spec);
  CHECK(test::same_bytes(a, generate_grid_field(spec)));
  spec.seed = 43;
  const TetMesh b = generate_grid_field(spec);
  CHECK(test::same_bytes(a.tets, b.tets));
  CHECK_FALSE(test::same_bytes(a.points, b.points));
  CHECK_FALSE(test::same_bytes(a.scalars, b.scalars));
  spec.field = GridField::MarschnerLobb;
  spec.jitter = 0;
  CHECK(test::same_bytes(generate_grid_field(spec), generate_grid_field(spec)));
}

TEST_CASE("generated meshes are valid and positively oriented", "[mesh]") {
  for (HexSplit split : {HexSplit::Five, HexSplit::Six, HexSplit::SixMirrored})
    for (double jitter : {0.0, 0.2, 0.45}) {
      INFO("split " << int(split) << " jitter " << jitter);
      GridFieldSpec spec;
      spec.nx = 8, spec.ny = 6, spec.nz = 4;
      spec.lo = {-3, 0, 1}, spec.hi = {5, 1, 1.5};
      spec.split = split;
      spec.jitter = jitter;
      const TetMesh mesh = generate_grid_field(spec);
      require_valid_positive(mesh);
      CHECK(mesh.cell_count() == std::size_t(8 * 6 * 4 * tets_per_hex(split)));
    }
  require_valid_positive(generate_cube(5, 3.0));
  require_valid_positive(generate_cube(4, 2.0, HexSplit::Six));
  for (int n : {2, 4, 8, 16}) require_valid_positive(generate_ball(n, 1.5));
  for (int n : {3, 4, 7}) require_valid_positive(generate_nonconvex(n));
}

TEST_CASE("jitter moves interior vertices but keeps the box and its faces", "[mesh]") {
  GridFieldSpec spec;
  spec.nx = 6, spec.ny = 6, spec.nz = 6;
  spec.lo = {-1, -2, -3}, spec.hi = {1, 2, 3};
  const TetMesh plain = generate_grid_field(spec);
  spec.jitter = 0.45;
  const TetMesh mesh = generate_grid_field(spec);
  const Bounds b = mesh_bounds(mesh);
  CHECK(b.lo == spec.lo);
  CHECK(b.hi == spec.hi);
  std::size_t moved = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) moved += !(mesh.points[v] == plain.points[v]);
  CHECK(moved >= 7 * 7 * 7 - 8);  // all but the box corners move (in some axis)
  // Every boundary triangle still lies in a box face plane.
  const MeshTopology topo = build_topology(mesh);
  bool planar = true;
  for (std::size_t f = 0; f < topo.face_count(); ++f) {
    if (!topo.is_boundary(static_cast<FaceId>(f))) continue;
    bool on_some_plane = false;
    for (int a = 0; a < 3; ++a)
      for (double side : {spec.lo[a], spec.hi[a]}) {
        bool all = true;
        for (VertexId v : topo.faces[f]) all &= mesh.points[v][a] == side;
        on_some_plane |= all;
      }
    planar &= on_some_plane;
  }
  CHECK(planar);
  CHECK(topo.boundary_faces == 4 * 3 * 36);
}

TEST_CASE("cube volume is exact and its scalar constant", "[mesh]") {
  for (HexSplit split : {HexSplit::Five, HexSplit::Six, HexSplit::SixMirrored}) {
    const TetMesh cube = generate_cube(4, 2.0, split);
    CHECK(total_volume6(cube) == 6 * 8.0);
    CHECK(mesh_bounds(cube).lo == Vec3{-1, -1, -1});
    CHECK(mesh_bounds(cube).hi == Vec3{1, 1, 1});
    const ScalarRange r = scalar_range(cube);
    CHECK(r.lo == 0.5);
    CHECK(r.hi == 0.5);
  }
  CHECK(total_volume6(generate_cube(3, 1.5)) / 6 == Approx(1.5 * 1.5 * 1.5).epsilon(1e-12));
  CHECK_THROWS_AS(generate_cube(0, 1.0), std::invalid_argument);
}

TEST_CASE("ball is convex, round and centred", "[mesh]") {
  const double radius = 1.5;
  for (int n : {2, 4, 8, 12}) {
    INFO("n " << n);
    const TetMesh ball = generate_ball(n, radius);
    const MeshTopology topo = build_topology(ball);
    CHECK(topo.nonmanifold_faces == 0);
    CHECK(boundary_plane_sides(ball, topo).worst_straddle <= 1e-12 * radius);
    bool on_sphere = true;
    for (std::size_t f = 0; f < topo.face_count(); ++f)
      if (topo.is_boundary(static_cast<FaceId>(f)))
        for (VertexId v : topo.faces[f]) on_sphere &= std::fabs(length(ball.points[v]) - radius) <= 1e-12 * radius;
    CHECK(on_sphere);
    const double sphere = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    const double volume = total_volume6(ball) / 6;
    CHECK(volume < sphere);
    CHECK(volume > (n >= 8 ? 0.95 : 0.5) * sphere);
    CHECK(scalar_range(ball).hi == 1.0);
    CHECK(scalar_range(ball).lo == Approx(0.0).margin(1e-12));
  }
  CHECK_THROWS_AS(generate_ball(3, 1.0), std::invalid_argument);
}

TEST_CASE("non-convex mesh has two parts, a tunnel and a notch", "[mesh]") {
  for (int n : {3, 6}) {
    INFO("n " << n);
    const TetMesh mesh = generate_nonconvex(n);
    const MeshTopology topo = build_topology(mesh);
    CHECK(topo.nonmanifold_faces == 0);
    CHECK(test::face_connected_components(mesh, topo) == 2);
    CHECK(boundary_plane_sides(mesh, topo).worst_straddle > 0.1);
    bool every_vertex_used = true;
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) every_vertex_used &= topo.vertex_cells.row(v).size() > 0;
    CHECK(every_vertex_used);
    // Centre of the first part's tunnel, of the gap, and of the second part's notch: empty;
    // points in the walls: inside.
    const double half_x = (2 * n + 1) / (2.0 * n);
    CHECK_FALSE(inside_mesh(mesh, {-half_x + 0.5, 0.0, 0.0}));
    CHECK_FALSE(inside_mesh(mesh, {0.0, 0.0, 0.0}));
    CHECK_FALSE(inside_mesh(mesh, {half_x - 0.5, 0.45, 0.45}));
    CHECK(inside_mesh(mesh, {-half_x + 0.5, -0.45, 0.0}));
    CHECK(inside_mesh(mesh, {half_x - 0.5, -0.45, -0.45}));
  }
}

TEST_CASE("Marschner-Lobb takes its known values", "[mesh]") {
  // r = 0 gives rho_r = cos(12 pi) = 1, so (1 - sin(pi z / 2) + 2 alpha) / 2.5.
  CHECK(marschner_lobb({0, 0, 0}) == Approx(0.6).margin(1e-12));
  CHECK(marschner_lobb({0, 0, 1}) == Approx(0.2).margin(1e-12));
  CHECK(marschner_lobb({0, 0, -1}) == Approx(1.0).margin(1e-12));
  // r = 1/3: cos(pi/6) = sqrt(3)/2, rho_r = cos(6 sqrt(3) pi).
  const double rho_r = std::cos(6 * std::sqrt(3.0) * std::numbers::pi);
  CHECK(marschner_lobb({1.0 / 3, 0, 0}) == Approx((1 + 0.25 * (1 + rho_r)) / 2.5).margin(1e-12));
  GridFieldSpec spec;
  spec.field = GridField::MarschnerLobb;
  const TetMesh grid = generate_grid_field(spec);  // 16^3 over [-1,1]^3: vertex (8,8,8) is the origin
  const GridDims dims{spec.nx, spec.ny, spec.nz};
  CHECK(grid.points[dims.vertex(8, 8, 8)] == Vec3{0, 0, 0});
  CHECK(grid.scalars[dims.vertex(8, 8, 8)] == Approx(0.6).margin(1e-12));
  CHECK(grid.scalars[dims.vertex(8, 8, 16)] == Approx(0.2).margin(1e-12));
}
