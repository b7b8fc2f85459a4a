// Hard cases of empty-space skipping (issue 17): cells whose scalar range maps to invisible pieces
// are not rendered, and the sweep renders the visible region as a mesh of its own. Rays leave
// material through invisible cells and enter it again (holes), cross a visible shell around an
// invisible core twice, reach visible islands through invisible cells, and cross several
// invisible bands; on a non-convex mesh, across a seam of duplicated vertices, and in
// perspective. Each runs every policy variant against the reference (hard_case_check.hpp), which
// also renders it with every cell and requires the same image to 1e-6; the counts of skipped
// cells and faces are checked against an independent count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "datasets/generators.hpp"
#include "hard_case_check.hpp"
#include "hard_case_meshes.hpp"

using namespace zs;
using namespace zs::test;

namespace {

// The mesh with its scalars replaced by field(p), p in the box's own [-1,1]^3 coordinates.
template <class Field>
TetMesh with_field(TetMesh mesh, Field field) {
  const Bounds b = mesh_bounds(mesh);
  for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
    const Vec3& p = mesh.points[i];
    const Vec3 unit{2 * (p.x - b.lo.x) / (b.hi.x - b.lo.x) - 1, 2 * (p.y - b.lo.y) / (b.hi.y - b.lo.y) - 1,
                    2 * (p.z - b.lo.z) / (b.hi.z - b.lo.z) - 1};
    mesh.scalars[i] = field(unit);
  }
  return mesh;
}

double distance(const Vec3& a, const Vec3& b) { return length(a - b); }

// Invisible below 0.35 (holes, cores), an absorbing ramp above.
const TransferFunction kLowEmpty{{0.0, 0.35, 0.5, 1.0},
                                 {{0, 0, 0, 0}, {0, 0, 0, 0}, {0.2, 0.8, 0.4, 1.5}, {1.0, 0.3, 0.1, 4.0}}};
// Invisible above 0.3 (islands visible around the field's minima).
const TransferFunction kHighEmpty{{0.0, 0.2, 0.3, 1.0},
                                  {{1.0, 0.5, 0.2, 3.0}, {0.5, 0.5, 0.5, 1.0}, {0, 0, 0, 0}, {0, 0, 0, 0}}};
// Invisible on [0.25, 0.45] and [0.7, 1]: two bands.
const TransferFunction kBands{{0.0, 0.25, 0.45, 0.55, 0.7, 1.0},
                              {{1, 1, 1, 2}, {0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0.5, 0, 3}, {0, 0, 0, 0}, {0, 0, 0, 0}}};
// Emission only, constant above a step: the image is the visible region's chord length.
const TransferFunction kChordAbove{{0.0, 0.35, 0.36, 1.0}, {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 1, 1, 0}, {1, 1, 1, 0}}};

// Two regions of constant emission without absorption ([0, 0.3] and [0.7, 1], different colours)
// with an absorbing band between: rays cross from one region into varied cells and into the other
// region or back into the same one.
const TransferFunction kTwoRegions{{0.0, 0.3, 0.4, 0.6, 0.7, 1.0},
                                   {{0.9, 0.3, 0.1, 0}, {0.9, 0.3, 0.1, 0}, {0.4, 0.6, 0.2, 2.5}, {0.2, 0.2, 0.8, 1.0},
                                    {0.1, 0.5, 0.9, 0}, {0.1, 0.5, 0.9, 0}}};

// Independently of TfPieces: the function takes `want` at both ends of [lo, hi] and at every
// knot between (piecewise linear: then throughout).
template <class Want>
bool all_on(const TransferFunction& tf, double lo, double hi, Want want) {
  if (!want(tf.at(lo)) || !want(tf.at(hi))) return false;
  for (double k : tf.knots)
    if (k > lo && k < hi && !want(tf.at(k))) return false;
  return true;
}
// A cell is invisible when the function is zero on its scalar range.
bool zero_on(const TransferFunction& tf, double lo, double hi) {
  return all_on(tf, lo, hi, [](const Optical& v) { return v.r == 0 && v.g == 0 && v.b == 0 && v.kappa == 0; });
}
// Cells are merged when the function is one non-zero emission without absorption on their range
// (two cells sharing a face: on the union of their ranges).
bool uniform_on(const TransferFunction& tf, double lo, double hi) {
  const Optical first = tf.at(lo);
  if (first.kappa != 0 || (first.r == 0 && first.g == 0 && first.b == 0)) return false;
  return all_on(tf, lo, hi, [&](const Optical& v) {
    return v.r == first.r && v.g == first.g && v.b == first.b && v.kappa == 0;
  });
}

struct Expected {
  std::size_t cells = 0, merged = 0, faces = 0;
};
Expected expected_skips(const TetMesh& mesh, const TransferFunction& tf) {
  const MeshTopology topo = build_topology(mesh);
  const ScalarRange range = scalar_range(mesh);
  std::vector<bool> hidden(mesh.cell_count()), uniform(mesh.cell_count());
  std::vector<double> lo(mesh.cell_count(), 2), hi(mesh.cell_count(), -1);
  Expected e;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    for (VertexId v : mesh.tets[c]) {
      lo[c] = std::min(lo[c], range.normalise(mesh.scalars[v]));
      hi[c] = std::max(hi[c], range.normalise(mesh.scalars[v]));
    }
    hidden[c] = zero_on(tf, lo[c], hi[c]);
    uniform[c] = uniform_on(tf, lo[c], hi[c]);
    e.cells += hidden[c];
    e.merged += uniform[c];
  }
  for (const auto& fc : topo.face_cells) {
    const bool both_hidden = hidden[fc[0]] && (fc[1] == kNoCell || hidden[fc[1]]);
    const bool one_region = fc[1] != kNoCell && uniform[fc[0]] && uniform[fc[1]] &&
                            uniform_on(tf, std::min(lo[fc[0]], lo[fc[1]]), std::max(hi[fc[0]], hi[fc[1]]));
    e.faces += both_hidden || one_region;
  }
  return e;
}

// Checks the case, and that it skipped what the independent count says, something but not
// everything (so that both the skipping and the visible region's bookkeeping are exercised).
void check_empty_space(HardCase c, const TransferFunction& tf, double tol = 1e-5) {
  c.tf = tf;
  c.tol = tol;
  const Expected want = expected_skips(*c.mesh, tf);
  INFO(c.name << ": expected " << want.cells << " cells skipped, " << want.merged << " merged, " << want.faces
              << " faces skipped");
  REQUIRE(want.cells + want.merged > 0);
  REQUIRE(want.cells + want.merged < c.mesh->cell_count());
  const CaseResult r = check_hard_case(c);
  CHECK(r.cells_skipped == want.cells);
  CHECK(r.cells_merged == want.merged);
  CHECK(r.faces_skipped == want.faces);
  CHECK(r.keep_max_abs >= 0);
}

HardCase oblique_case(const TetMesh& mesh, const std::string& name) {
  HardCase c;
  c.mesh = &mesh;
  c.name = name + ", oblique";
  c.view = scaled_view(mesh_bounds(mesh), 64, 64, 24.0, 30.0, 20.0);
  c.snap = true;
  return c;
}

HardCase aligned_case(const TetMesh& mesh, const std::string& name) {
  HardCase c;
  c.mesh = &mesh;
  c.name = name + ", face-on aligned";  // rays through vertices and along edges of the region's boundary
  c.view = scaled_view(mesh_bounds(mesh), 41, 41, 16.0);
  c.nudge = true;
  return c;
}

HardCase perspective_case(const TetMesh& mesh, const std::string& name) {
  HardCase c;
  c.mesh = &mesh;
  c.name = name + ", perspective";
  c.view.width = c.view.height = 64;
  c.view.rot_y_deg = 70;
  c.view.rot_x_deg = 10;
  c.view.projection = Projection::Perspective;
  c.snap = true;
  return c;
}

const TetMesh& box() {
  static const TetMesh m = smooth_box({8, 8, 8}, {-1, -1, -1}, {1, 1, 1});
  return m;
}

// The box with low values around two points: holes, islands or cores, as the function says.
TetMesh two_points_box() {
  const Vec3 a{-0.4, 0.1, 0.0}, b{0.45, -0.2, 0.3};
  return with_field(box(), [&](const Vec3& p) { return std::min(distance(p, a), distance(p, b)); });
}
TetMesh nonconvex_shell() {
  return with_field(generate_nonconvex(6), [](const Vec3& p) { return length(p - Vec3{0.2, 0, 0}); });
}
TetMesh seam_shell() {
  return with_field(seam_box(8, 3), [](const Vec3& p) { return length(p - Vec3{-0.3, 0.1, 0}); });
}
// Face-on views along the non-convex mesh's tunnel and across the seam box's seam.
HardCase along_tunnel_case(const TetMesh& nonconvex, const std::string& name) {
  HardCase c = aligned_case(nonconvex, name + ", along the tunnel");
  c.view = scaled_view(mesh_bounds(nonconvex), 41, 41, 24.0, 90.0);
  return c;
}
HardCase across_seam_case(const TetMesh& seam, const std::string& name) {
  HardCase c = aligned_case(seam, name + ", across the seam");
  c.view = scaled_view(mesh_bounds(seam), 41, 41, 12.0, 90.0);
  return c;
}

}  // namespace

TEST_CASE("hard case, empty space: holes a ray leaves material through and re-enters it after", "[hard][sweep]") {
  const TetMesh mesh = two_points_box();
  check_empty_space(oblique_case(mesh, "two holes"), kLowEmpty);
  check_empty_space(aligned_case(mesh, "two holes"), kLowEmpty);
  check_empty_space(oblique_case(mesh, "two holes / chord"), kChordAbove);
}

TEST_CASE("hard case, empty space: a visible shell around an invisible core, crossed twice", "[hard][sweep]") {
  const TetMesh mesh = with_field(box(), [](const Vec3& p) { return length(p); });
  check_empty_space(oblique_case(mesh, "shell"), kLowEmpty);
  check_empty_space(aligned_case(mesh, "shell"), kLowEmpty);
  check_empty_space(perspective_case(mesh, "shell"), kLowEmpty);
  check_empty_space(aligned_case(mesh, "shell / chord"), kChordAbove);
}

TEST_CASE("hard case, empty space: visible islands reached through invisible cells", "[hard][sweep]") {
  const Vec3 a{-0.5, -0.3, 0.2}, b{0.4, 0.5, -0.35};
  const TetMesh mesh = with_field(box(), [&](const Vec3& p) { return std::min(distance(p, a), 0.8 * distance(p, b)); });
  check_empty_space(oblique_case(mesh, "islands"), kHighEmpty);
  check_empty_space(aligned_case(mesh, "islands"), kHighEmpty);
  check_empty_space(perspective_case(mesh, "islands"), kHighEmpty);
}

TEST_CASE("hard case, empty space: two invisible bands between visible layers", "[hard][sweep]") {
  const TetMesh mesh =
      with_field(box(), [](const Vec3& p) { return 0.5 + 0.45 * std::sin(2.2 * p.x + 0.8 * p.y) * std::cos(1.3 * p.z); });
  check_empty_space(oblique_case(mesh, "bands"), kBands);
  check_empty_space(aligned_case(mesh, "bands"), kBands);
}

TEST_CASE("hard case, empty space: a non-convex mesh, and a seam of duplicated vertices", "[hard][sweep]") {
  const TetMesh nonconvex = nonconvex_shell();
  check_empty_space(oblique_case(nonconvex, "nonconvex shell"), kLowEmpty);
  check_empty_space(along_tunnel_case(nonconvex, "nonconvex shell"), kLowEmpty);
  // The seam's two sides are separate boundaries: an invisible region on one side only, and a
  // shell whose core straddles the seam.
  const TetMesh seam = seam_shell();
  check_empty_space(oblique_case(seam, "seam shell"), kLowEmpty);
  check_empty_space(across_seam_case(seam, "seam shell"), kLowEmpty);
}

TEST_CASE("hard case, uniform regions: runs of constant emission merged, rays leaving and re-entering them", "[hard][sweep]") {
  // Low islands (one region) around two points inside a high shell (the other region).
  const TetMesh holes = two_points_box();
  check_empty_space(oblique_case(holes, "two regions, islands in a shell"), kTwoRegions);
  check_empty_space(perspective_case(holes, "two regions, islands in a shell"), kTwoRegions);
  check_empty_space(aligned_case(holes, "two regions, islands in a shell"), kTwoRegions);
  // Most of a non-convex mesh one region: along the tunnel rays leave it through the mesh's
  // boundary and enter it again through another boundary face of the same region.
  const TetMesh nonconvex = nonconvex_shell();
  check_empty_space(along_tunnel_case(nonconvex, "two regions, nonconvex"), kTwoRegions);
  check_empty_space(oblique_case(nonconvex, "two regions, nonconvex"), kTwoRegions);
  // A seam of duplicated vertices through a region: its two sides are coincident boundary faces
  // of one label, left and entered at the same depth.
  const TetMesh seam = seam_shell();
  check_empty_space(across_seam_case(seam, "two regions"), kTwoRegions);
  check_empty_space(oblique_case(seam, "two regions, seam"), kTwoRegions);
}

TEST_CASE("empty space: a function invisible everywhere projects nothing and renders zeros", "[hard][sweep]") {
  const TetMesh& mesh = box();
  const MeshTopology topo = build_topology(mesh);
  const TransferFunction nothing{{0.0, 1.0}, {{0, 0, 0, 0}, {0, 0, 0, 0}}};
  const Scene scene = make_scene(mesh, nothing, LengthUnit::Diagonal);
  const Camera camera(scaled_view(mesh_bounds(mesh), 48, 48, 18.0, 25.0, 15.0), scene.bounds);
  for (Algorithm a : {Algorithm::Original, Algorithm::Tiled}) {
    RenderOptions o;
    o.algorithm = a;
    o.tiling = TilingSpec::parse("4x4");
    const Frame f = render_frame(scene, topo, camera, o);
    CHECK(f.stats.cells_skipped == mesh.cell_count());
    CHECK(f.stats.faces_skipped == topo.face_count());
    CHECK(f.stats.counts.faces_projected == 0);
    CHECK(f.stats.counts.entries_inserted == 0);
    for (float v : f.image.rgba) REQUIRE(v == 0.0f);
  }
}
