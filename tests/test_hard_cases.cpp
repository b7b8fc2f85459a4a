// Hard geometric cases (issue 7), each generated here and rendered by original and tiled under
// every policy: rays through vertices and along edges, faces seen edge-on, slivers and flat
// cells, duplicated seam vertices, sweep ties, a non-convex mesh with holes and two parts.
// Each is checked against the reference (see hard_case_check.hpp for everything asserted).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "datasets/generators.hpp"
#include "hard_case_check.hpp"
#include "hard_case_meshes.hpp"

using namespace zs;
using namespace zs::test;

namespace {

const TransferFunction kRamp = builtin_transfer_function("default");

// One geometry under the chord image (cracks and double hits) or the absorbing colour ramp
// (depth and scalar planes, which entries pair into segments, compositing order). The ramp
// runs every policy variant; the chord image every tiling and scheduler once.
void check_chord(HardCase c, double tol = 1e-5) {
  c.name += " / chord";
  c.tf = chord_tf();
  c.tol = tol;
  c.full_variants = false;
  check_hard_case(c);
}
void check_ramp(HardCase c, double tol = 1e-5) {
  c.name += " / ramp";
  c.tf = kRamp;
  c.tol = tol;
  check_hard_case(c);
}
void check_both(const HardCase& c, double chord_tol, double ramp_tol) {
  check_chord(c, chord_tol);
  check_ramp(c, ramp_tol);
}

std::string number(double v) {
  char d[32];
  std::snprintf(d, sizeof d, "%g", v);
  return d;
}

// The slab with both prism layers (every middle tet interior), in its three views.
HardCase slab_view(const TetMesh& mesh, const std::string& label, int view) {
  HardCase c;
  c.mesh = &mesh;
  if (view == 0) {
    c.name = label + ", oblique";
    c.view = scaled_view(mesh_bounds(mesh), 64, 64, 20.0, 25.0, 35.0);
  } else if (view == 1) {
    c.name = label + ", face-on aligned";  // rays across the middle layer, through its vertices
    c.view = scaled_view(mesh_bounds(mesh), 41, 41, 16.0);
    c.nudge = true;
  } else {
    c.name = label + ", edge-on aligned";  // rays inside the middle layer's plane
    c.view = scaled_view(mesh_bounds(mesh), 41, 41, 16.0, 90.0);
    c.nudge = true;
  }
  return c;
}

// The slab without its lower layer, so the flat tets' low faces are boundary faces of
// zero-volume cells, between two blocks: any wrong enter/exit flag integrates a gap.
TetMesh slab_on_boundary(bool flat_order_positive) {
  TetMesh mesh = sliver_slab(8, 0.0, false, flat_order_positive);
  mesh = merged(std::move(mesh), smooth_box({4, 4, 2}, {-1, -1, -1.5}, {1, 1, -0.75}));
  return merged(std::move(mesh), smooth_box({4, 4, 2}, {-1, -1, 1.5}, {1, 1, 2.0}));
}
HardCase boundary_slab_view(const TetMesh& mesh, const std::string& label, int view) {
  HardCase c;
  c.mesh = &mesh;
  const double rot_y = view % 2 == 0 ? 0.0 : 180.0;  // from below, from above
  if (view < 2) {
    c.name = label + ", face-on rot_y " + number(rot_y);
    c.view = scaled_view(mesh_bounds(mesh), 41, 41, 16.0, rot_y);
    c.nudge = true;
  } else {
    c.name = label + ", oblique rot_y " + number(rot_y + 20);
    c.view = scaled_view(mesh_bounds(mesh), 64, 64, 12.0, rot_y + 20, 15.0);
  }
  return c;
}

// The seam box: oblique from both sides, rays inside the seam, rays across it from both sides.
HardCase seam_view(const TetMesh& mesh, const std::string& label, int view) {
  HardCase c;
  c.mesh = &mesh;
  switch (view) {
    case 0:
    case 1:
      c.name = label + ", oblique rot_y " + number(view == 0 ? 30 : 210);
      c.view = scaled_view(mesh_bounds(mesh), 64, 64, 22.0, view == 0 ? 30.0 : 210.0, 20.0);
      c.snap = true;
      break;
    case 2:
      c.name = label + ", edge-on aligned";
      c.view = scaled_view(mesh_bounds(mesh), 41, 41, 12.0);
      c.nudge = true;
      break;
    default:
      c.name = label + ", face-on aligned rot_y " + number(view == 3 ? 90 : -90);
      c.view = scaled_view(mesh_bounds(mesh), 41, 41, 12.0, view == 3 ? 90.0 : -90.0);
      c.nudge = true;
  }
  return c;
}

}  // namespace

TEST_CASE("hard case: rays exactly through vertices and along edges, face-on (ties in depth too)", "[hard][sweep]") {
  // 8^3 hexes over [-1,1]^3 at 16 px per unit: every vertex on a pixel centre, every z edge
  // along a pixel ray, every vertex of a z layer at exactly one depth; the side faces and
  // all interior x and y faces are seen exactly edge-on.
  for (HexSplit split : {HexSplit::Five, HexSplit::Six}) {
    const TetMesh mesh = smooth_box({8, 8, 8}, {-1, -1, -1}, {1, 1, 1}, split);
    HardCase c;
    c.name = std::string("aligned face-on, split ") + (split == HexSplit::Five ? "5" : "6");
    c.mesh = &mesh;
    c.view = scaled_view(mesh_bounds(mesh), 41, 41, 16.0);
    c.nudge = true;
    check_both(c, 1e-5, 1e-5);
  }
}

TEST_CASE("hard case: rays along face diagonals inside edge-on interior faces (45 degrees, Kuhn split)",
          "[hard][sweep]") {
  // Kuhn hexes cut along the planes x = z (in cell units); seen from 45 degrees about y those
  // faces are edge-on and their diagonal edges run along pixel rays. Columns: (x - z)/sqrt2
  // steps of 2 px; rows: 3 px.
  const double s = 8.0 * std::sqrt(2.0);
  const double hy = 3.0 / s;
  const TetMesh mesh = smooth_box({8, 6, 8}, {-1, -3 * hy, -1}, {1, 3 * hy, 1}, HexSplit::Six);
  HardCase c;
  c.name = "aligned 45 degrees, Kuhn";
  c.mesh = &mesh;
  c.view = scaled_view(mesh_bounds(mesh), 41, 31, s, 45.0);
  c.nudge = true;
  check_both(c, 1e-5, 1e-5);
}

TEST_CASE("hard case: faces edge-on in an oblique view (rows aligned, columns generic)", "[hard][sweep]") {
  // Rotating about y keeps every y = const face edge-on; rows of vertices sit on pixel-centre
  // rows (4 px apart), columns fall anywhere.
  const TetMesh mesh = smooth_box({8, 8, 8}, {-1, -1, -1}, {1, 1, 1});
  HardCase c;
  c.name = "edge-on y faces, rot_y 30";
  c.mesh = &mesh;
  c.view = scaled_view(mesh_bounds(mesh), 57, 41, 16.0, 30.0);
  c.nudge = true;
  c.snap = true;  // rows are on the grid already; this puts the columns there too
  check_both(c, 1e-5, 1e-5);
}

TEST_CASE("hard case: many vertices at exactly equal depth (sweep ties)", "[hard][sweep]") {
  // 12^3 Kuhn hexes face-on: 169 vertices share each of 13 depths; faces tie on their nearest
  // vertex, entries tie on depth (broken by face id).
  const TetMesh mesh = smooth_box({12, 12, 12}, {-1, -1, -1}, {1, 1, 1}, HexSplit::Six);
  HardCase c;
  c.name = "sweep ties, 12^3 face-on";
  c.mesh = &mesh;
  c.view = scaled_view(mesh_bounds(mesh), 41, 41, 18.0);
  c.nudge = true;
  check_both(c, 1e-5, 1e-5);
}

TEST_CASE("hard case: slivers between two prism layers", "[hard][sweep]") {
  // Thickness 1e-2 of the cell size is resolved by float depths everywhere. Thinner slivers
  // stay exact in the chord image and face-on; the ramp in the other views is checked in
  // "Coincident faces of different cells ..." below.
  for (double delta : {1e-2, 1e-5, 1e-9}) {
    const TetMesh mesh = sliver_slab(8, delta, true);
    const MeshCheck mc = check_mesh(mesh);
    REQUIRE(mc.negative_cells == 0);
    REQUIRE(mc.zero_volume_cells == 0);
    for (int view : {0, 1}) {
      const HardCase c = slab_view(mesh, "slivers delta " + number(delta), view);
      check_chord(c);
      // Oblique: the unsnapped-silhouette bound, see "Coincident faces ..." below.
      if (delta == 1e-2 || (delta == 1e-5 && view == 1)) check_ramp(c, view == 0 ? 3e-5 : 1e-5);
    }
  }
}

TEST_CASE("hard case: zero-volume cells inside a conforming mesh", "[hard][sweep]") {
  // delta = 0: 64 flat tets, each the four coplanar corners of a square whose two
  // triangulations (one per side) they glue together; both vertex orders of the flat tets.
  for (bool order : {true, false}) {
    const TetMesh mesh = sliver_slab(8, 0.0, true, order);
    REQUIRE(check_mesh(mesh).zero_volume_cells == 64);
    const std::string label = std::string("flat cells inside") + (order ? "" : " (reversed order)");
    for (int view : {0, 1, 2}) check_chord(slab_view(mesh, label, view));
    check_ramp(slab_view(mesh, label, 2));  // the other views: "Coincident faces ..." below
  }
}

TEST_CASE("hard case: zero-volume cells on the boundary, with parts in front and behind", "[hard][sweep]") {
  const TetMesh mesh = slab_on_boundary(true);
  REQUIRE(check_mesh(mesh).zero_volume_cells == 64);
  for (int view : {0, 1, 2, 3}) check_chord(boundary_slab_view(mesh, "flat cells on the boundary", view));
}

TEST_CASE("hard case: duplicated coincident vertices along a seam (Post's seam)", "[hard][sweep]") {
  // Two halves sharing no vertex (plus unused copies of seam vertices). With 4 hexes per half
  // along x both halves cut the seam quads along the same diagonals, so the interpolated
  // field is continuous across the seam.
  const TetMesh mesh = seam_box(8, 7);
  for (int view : {0, 1, 2, 3, 4}) check_both(seam_view(mesh, "seam", view), 1e-5, 1e-5);
}

TEST_CASE("hard case: a seam whose two sides cut its quads along crossing diagonals", "[hard][sweep]") {
  // 3 hexes per half: the halves triangulate each seam quad differently, so the field jumps
  // across the seam (each side interpolates its own triangles). The chord image must still be
  // exact; the ramp where the seam is not crossed (the other views: "Coincident faces ..." below).
  const TetMesh mesh = seam_box(6, 0);
  for (int view : {0, 1, 2, 3, 4}) check_chord(seam_view(mesh, "crossing seam", view));
  check_ramp(seam_view(mesh, "crossing seam", 2));
}

TEST_CASE("hard case: a non-convex mesh with a tunnel, a notch and two disjoint parts", "[hard][sweep]") {
  const TetMesh mesh = generate_nonconvex(6);
  HardCase c;
  c.mesh = &mesh;
  c.name = "nonconvex, oblique";
  c.view = scaled_view(mesh_bounds(mesh), 72, 64, 26.0, 30.0, 20.0);
  c.snap = true;
  check_both(c, 1e-5, 1e-5);
  c.snap = false;
  c.name = "nonconvex, along the tunnel, aligned";  // tunnel walls edge-on, rays grazing them
  c.view = scaled_view(mesh_bounds(mesh), 41, 41, 24.0, 90.0);
  c.nudge = true;
  check_both(c, 1e-5, 1e-5);
  c.name = "nonconvex, perspective";
  c.nudge = false;
  c.snap = true;
  c.view = CameraSpec{};
  c.view.width = c.view.height = 64;
  c.view.rot_y_deg = 70;
  c.view.rot_x_deg = 10;
  c.view.projection = Projection::Perspective;
  check_both(c, 1e-5, 1e-5);
}

// ---------------------------------------------------------------------------------------------
// Coincident and near-coincident faces of different cells (a flat cell's faces, a seam cut
// along crossing diagonals, slivers thinner than float depth resolves) reach a pixel list in
// the order rounding gives them; compositing orders each near-tied cluster by the chain of
// cells (tile_sweeper.hpp, next_in_cell), so a segment never takes its end scalar from the
// face on the other side. Before that, max abs vs reference: flat cells face-on 8.4e-3,
// oblique 3.2e-3; slivers delta 1e-5 oblique 2.6e-4, 1e-9 up to 1.3e-2; boundary flat cells
// 1.3e-2; crossing seam 4.9e-3.
//
// The oblique slab views cannot be snapped to the sweep's sub-pixel grid (half a step, 1/131072
// pixel, is ~4e-7 world units here, more than the thinnest sliver, so snapping inverts cells), so they compare
// the mesh as given: at a pixel centre within a snap step of a silhouette vertex the sweep
// crosses faces the true ray misses, and takes the nearest depth of such a cluster as the
// cell boundary; a length error up to ~3e-5 at this zoom (measured 1.7e-5).
TEST_CASE("Coincident faces of different cells pair into segments by the chain of cells", "[hard][sweep]") {
  for (double delta : {1e-5, 1e-9}) {
    const TetMesh mesh = sliver_slab(8, delta, true);
    check_ramp(slab_view(mesh, "slivers delta " + number(delta), 0), 3e-5);
    if (delta == 1e-9) check_ramp(slab_view(mesh, "slivers delta " + number(delta), 1));
  }
  for (bool order : {true, false}) {
    const TetMesh mesh = sliver_slab(8, 0.0, true, order);
    const std::string label = std::string("flat cells inside") + (order ? "" : " (reversed order)");
    check_ramp(slab_view(mesh, label, 0), 3e-5);
    check_ramp(slab_view(mesh, label, 1));
  }
  const TetMesh boundary = slab_on_boundary(true);
  for (int view : {0, 1, 2, 3}) check_ramp(boundary_slab_view(boundary, "flat cells on the boundary", view));
  const TetMesh seam = seam_box(6, 0);
  for (int view : {0, 1, 3, 4}) check_ramp(seam_view(seam, "crossing seam", view));
}

// Minimal case of the same: 9x9 face-on from below (rot_x 0), emission s and extinction
// 2s per world unit (s the scalar). Was max abs 0.15 at pixel (3,3): sweep 0.1789, reference
// 0.2541. (Without the flat tet, the two pyramids only touching, the error was the same.)
TEST_CASE("Two pyramids glued by a flat tet", "[hard][sweep]") {
  const TetMesh mesh = glued_pyramids();
  HardCase c;
  c.name = "glued pyramids, face-on";
  c.mesh = &mesh;
  c.tf = TransferFunction{{0.0, 1.0}, {{0, 0, 0, 0}, {1, 1, 1, 2}}};
  c.unit = LengthUnit::World;
  c.view.width = c.view.height = 9;
  c.snap = true;  // the view plane is the square's: it stays flat
  check_hard_case(c);
}

// A boundary face is oriented outward from its cell's signed volume; a zero-volume cell takes
// the orientation consistent with its neighbours (MeshTopology::cell_orientation). It used to
// keep its stored vertex order, so with the flat tets' vertices in the other order rays
// counted in and out wrongly and integrated the gaps between parts (chord image off by up to
// 0.37, coverage balance wrong at 510-1024 pixels).
TEST_CASE("Boundary faces of zero-volume cells enter and leave as their neighbours do", "[hard][sweep]") {
  const TetMesh mesh = slab_on_boundary(false);
  REQUIRE(check_mesh(mesh).zero_volume_cells == 64);
  for (int view : {0, 1, 2, 3})
    check_chord(boundary_slab_view(mesh, "flat cells on the boundary (reversed order)", view));
}

// Minimal case: a pyramid standing on a flat tet stored (A,B,C,D), a separate tet below; chord
// image (E = 1 per world unit), 9x9. Stored (A,B,C,D) the centre pixel used to be 0.5 instead
// of 1.409 from below (rot_x 0; the pyramid lost) and 2.409 from above (the gap integrated).
TEST_CASE("A flat tet's boundary faces under a pyramid, a tet behind", "[hard][sweep]") {
  for (bool abcd : {false, true}) {
    const TetMesh mesh = pyramid_on_flat_tet(abcd);
    for (double rot_x : {0.0, 180.0}) {
      HardCase c;
      c.name = std::string("pyramid on flat tet ") + (abcd ? "(A,B,C,D)" : "(A,B,D,C)") + ", rot_x " + number(rot_x);
      c.mesh = &mesh;
      c.tf = chord_tf();
      c.unit = LengthUnit::World;
      c.view.width = c.view.height = 9;
      c.view.rot_x_deg = rot_x;
      c.snap = true;
      check_hard_case(c);
    }
  }
}
