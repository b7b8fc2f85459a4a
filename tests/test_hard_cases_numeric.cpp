// Hard numerical cases (issue 7): a mesh far from the origin, meshes scaled to 1e-6 and 1e6, a
// cell covering the whole screen and every tile, saturating and zero opacity, transfer-function
// features narrower than a cell, and inconsistent cell orientation. Each is checked against
// the reference under every policy (hard_case_check.hpp).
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

TetMesh jittered_grid(int n) {
  GridFieldSpec g;
  g.nx = g.ny = g.nz = n;
  g.jitter = 0.3;
  return generate_grid_field(g);
}

Image render_default(const TetMesh& mesh, const TransferFunction& tf, const CameraSpec& view) {
  const MeshTopology topo = build_topology(mesh);
  const Scene scene = make_scene(mesh, tf, LengthUnit::Diagonal);
  RenderOptions o;
  o.tiling = TilingSpec::parse("4x4");
  return render_frame(scene, topo, Camera(view, scene.bounds), o).image;
}

CameraSpec oblique(int size) {
  CameraSpec v;
  v.width = v.height = size;
  v.rot_y_deg = 30;
  v.rot_x_deg = 20;
  return v;
}

}  // namespace

TEST_CASE("hard case: a mesh 1e6 from the origin with cells of 1e-2", "[hard][sweep]") {
  const Vec3 far{1e6, -1e6, 1e6};
  const TetMesh near_mesh = smooth_box({8, 8, 8}, {0, 0, 0}, {0.08, 0.08, 0.08});
  const TetMesh far_mesh = smooth_box({8, 8, 8}, far, far + Vec3{0.08, 0.08, 0.08});
  for (const TransferFunction& tf : {chord_tf(), kRamp}) {
    HardCase c;
    c.mesh = &far_mesh;
    c.tf = tf;
    c.name = std::string("offset 1e6, cells 1e-2 / ") + (tf.knots.size() == 2 ? "chord" : "ramp");
    c.view = oblique(64);
    c.snap = true;
    check_hard_case(c);
    // The far mesh's rounding (positions to ~1e-10, 1e-8 of a cell) must not show.
    const ImageDiff d = compare_images(render_default(far_mesh, tf, c.view), render_default(near_mesh, tf, c.view));
    INFO("far vs near max_abs " << d.max_abs);
    REQUIRE(d.max_abs < 1e-5);
  }
}

TEST_CASE("hard case: the same mesh scaled to 1e-6 and to 1e6", "[hard][sweep]") {
  const TetMesh unit = jittered_grid(6);
  const CameraSpec view = oblique(64);
  for (double scale : {1e-6, 1e6}) {
    const TetMesh mesh = transformed(unit, scale, {0, 0, 0});
    for (const TransferFunction& tf : {chord_tf(), kRamp}) {
      HardCase c;
      c.mesh = &mesh;
      c.tf = tf;
      c.name = "scale " + std::string(scale < 1 ? "1e-6" : "1e6") + (tf.knots.size() == 2 ? " / chord" : " / ramp");
      c.view = view;
      c.snap = true;
      check_hard_case(c);
      // Per-diagonal optics make the image scale-invariant.
      const ImageDiff d = compare_images(render_default(mesh, tf, view), render_default(unit, tf, view));
      INFO(c.name << ": vs unit scale max_abs " << d.max_abs);
      REQUIRE(d.max_abs < 1e-5);
    }
  }
}

TEST_CASE("hard case: one cell spanning the whole screen and every tile", "[hard][sweep]") {
  const TetMesh mesh = single_tet();
  for (double zoom : {5.0, 40.0}) {
    HardCase c;
    c.mesh = &mesh;
    c.tf = kRamp;
    c.name = "single cell, zoom " + std::to_string(int(zoom));
    c.view = oblique(64);
    c.snap = true;
    c.view.zoom = zoom;
    const CaseResult r = check_hard_case(c);
    (void)r;
    // It really covers every pixel.
    const Image img = render_default(mesh, kRamp, c.view);
    std::size_t empty = 0;
    for (std::size_t p = 0; p < img.pixel_count(); ++p) empty += img.rgba[p * 4 + 3] == 0.0f;
    REQUIRE(empty == 0);
  }
}

TEST_CASE("hard case: saturating opacity (opaque after one cell)", "[hard][sweep]") {
  const TetMesh mesh = jittered_grid(8);
  // Extinction per diagonal: one cell (~1/14 of the diagonal) has optical depth ~7e3 and ~7e28.
  for (double kappa : {1e5, 1e30}) {
    const TransferFunction tf{{0.0, 0.5, 1.0},
                              {{0.5 * kappa, 0.2 * kappa, 0.1 * kappa, kappa},
                               {0.1 * kappa, 0.6 * kappa, 0.3 * kappa, 2 * kappa},
                               {0.3 * kappa, 0.3 * kappa, 0.9 * kappa, 0.5 * kappa}}};
    HardCase c;
    c.mesh = &mesh;
    c.tf = tf;
    char k[16];
    std::snprintf(k, sizeof k, "%g", kappa);
    c.name = std::string("saturating kappa ") + k;
    c.view = oblique(64);
    c.snap = true;
    check_hard_case(c);
  }
  HardCase c;
  c.mesh = &mesh;
  c.tf = builtin_transfer_function("dense");
  c.name = "builtin dense";
  c.view = oblique(64);
  c.snap = true;
  check_hard_case(c);
}

TEST_CASE("hard case: zero opacity, and nothing at all", "[hard][sweep]") {
  const TetMesh mesh = jittered_grid(8);
  HardCase c;
  c.mesh = &mesh;
  c.tf = builtin_transfer_function("emissive");
  c.name = "zero extinction (emissive)";
  c.view = oblique(64);
  c.snap = true;
  check_hard_case(c);
  // Neither emission nor extinction: every pixel exactly zero.
  c.tf = TransferFunction{{0.0, 1.0}, {{0, 0, 0, 0}, {0, 0, 0, 0}}};
  c.name = "zero emission and extinction";
  c.tol = 0;
  check_hard_case(c);
  const Image img = render_default(mesh, c.tf, c.view);
  for (float v : img.rgba) REQUIRE(v == 0.0f);
}

TEST_CASE("hard case: transfer-function features narrower than one cell", "[hard][sweep]") {
  const TetMesh mesh = jittered_grid(6);
  const ScalarRange range = scalar_range(mesh);
  // A spike 2e-5 wide in the normalised scalar (a cell spans ~0.1), and one centred exactly on
  // a vertex's scalar.
  const double on_vertex = range.normalise(mesh.scalars[mesh.vertex_count() / 2]);
  for (double centre : {0.4137, on_vertex}) {
    // On a vertex, segments end inside the spike, whose slope (2e4 / 1e-5 per unit scalar)
    // multiplies the float rounding of the sweep's scalar planes (~1e-7): 2e-5 measured.
    // Elsewhere the spike lies inside segments and only the float geometry counts.
    const double tol = centre == on_vertex ? 1e-4 : 1e-5;
    const double w = 1e-5;
    const TransferFunction tf{
        {0.0, centre - w, centre, centre + w, 1.0},
        {{0.1, 0.1, 0.1, 0.2}, {0.1, 0.1, 0.1, 0.2}, {2e4, 1e4, 5e3, 3e3}, {0.1, 0.1, 0.1, 0.2}, {0.2, 0.1, 0.0, 0.4}}};
    HardCase c;
    c.mesh = &mesh;
    c.tf = tf;
    c.name = "narrow spike at " + std::to_string(centre);
    c.view = oblique(64);
    c.snap = true;
    c.tol = tol;
    check_hard_case(c);
  }
}

TEST_CASE("hard case: inconsistent cell orientation", "[hard][sweep]") {
  const TetMesh base = jittered_grid(6);
  const TetMesh mixed = flip_some(base, 0.5, 7);
  const MeshCheck mc = check_mesh(mixed);
  REQUIRE(mc.negative_cells > 100);
  REQUIRE(mc.positive_cells > 100);
  for (const TransferFunction& tf : {chord_tf(), kRamp}) {
    HardCase c;
    c.mesh = &mixed;
    c.tf = tf;
    c.name = std::string("mixed orientation") + (tf.knots.size() == 2 ? " / chord" : " / ramp");
    c.view = oblique(64);
    c.snap = true;
    check_hard_case(c);
    const ImageDiff d = compare_images(render_default(mixed, tf, c.view), render_default(base, tf, c.view));
    INFO("vs consistently oriented max_abs " << d.max_abs);
    REQUIRE(d.max_abs < 1e-6);
  }
}

// A face with a vertex beyond the guard band (±2^13 pixels) is covered from exact 128-bit edge
// functions (FarFaceEdges). Clamping its vertices to the band instead moved its edges across
// the screen: single_tet(), 64x64, rot_y 30, rot_x 20, zoom 1e6 (vertices ~2.5e7 px out) was
// off by 0.316 (pixel (0,0) alpha 0.789 vs 0.643). Zoom 1e9 puts vertices ~2^35 px out.
TEST_CASE("hard case: a cell far beyond the guard band", "[hard][sweep]") {
  const TetMesh mesh = single_tet();
  for (double zoom : {1e6, 1e9}) {
    HardCase c;
    c.mesh = &mesh;
    c.tf = kRamp;
    c.name = zoom == 1e6 ? "single cell, zoom 1e6" : "single cell, zoom 1e9";
    c.view = oblique(64);
    c.view.zoom = zoom;
    check_hard_case(c);
  }
}
