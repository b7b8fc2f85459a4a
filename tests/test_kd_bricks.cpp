// The k-d decomposition and the one-process sort-last frame: bricks tile the box, the
// visibility order is the order rays cross them, and bricks composited front to back match the
// reference renderer of the whole mesh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "datasets/generators.hpp"
#include "datasets/registry.hpp"
#include "test_support.hpp"
#include "zsweep/decompose/brick_render.hpp"
#include "zsweep/decompose/plane_clip.hpp"
#include "zsweep/reference/reference_renderer.hpp"

using namespace zs;

namespace {

double box_volume(const Bounds& b) {
  const Vec3 e = b.hi - b.lo;
  return e.x * e.y * e.z;
}

// Entry parameter of a ray into a box, or +inf when it misses (slab test).
double box_entry(const Bounds& b, const Vec3& o, const Vec3& d) {
  double t0 = 0, t1 = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return INFINITY;
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0 ? t0 : INFINITY;
}

Camera view(const Scene& scene, int size, Projection projection, double rot_y, double rot_x) {
  CameraSpec spec;
  spec.width = spec.height = size;
  spec.projection = projection;
  spec.rot_y_deg = rot_y;
  spec.rot_x_deg = rot_x;
  return Camera(spec, scene.bounds);
}

// Max abs error of the composited bricks against the reference, for P bricks.
double brick_error(const Scene& scene, const Camera& camera, int bricks) {
  const Image ref = render_reference(scene, camera);
  const KdTree tree = build_kd_tree(*scene.mesh, bricks);
  RenderOptions options;
  const BrickFrame f = render_bricks(scene, tree, camera, options);
  REQUIRE(f.brick_cells.size() == static_cast<std::size_t>(bricks));
  const ImageDiff d = compare_images(f.image, ref);
  REQUIRE(d.non_finite == 0);
  return d.max_abs;
}

}  // namespace

TEST_CASE("k-d bricks tile the mesh box, balanced by cells, for any P", "[decompose]") {
  GridFieldSpec spec;
  spec.nx = 12, spec.ny = 8, spec.nz = 6;
  spec.jitter = 0.2;
  const TetMesh mesh = generate_grid_field(spec);
  const Bounds whole = mesh_bounds(mesh);
  const double volume = mesh_volume(mesh);
  for (int p : {1, 2, 3, 4, 5, 7, 8}) {
    INFO("P = " << p);
    const KdTree tree = build_kd_tree(mesh, p);
    REQUIRE(tree.brick_count() == p);
    double boxes = 0, cells_volume = 0;
    std::size_t most = 0, fewest = mesh.cell_count() * 10;
    for (const Bounds& b : tree.bricks) {
      boxes += box_volume(b);
      const TetMesh brick = clip_to_box(mesh, b);
      cells_volume += mesh_volume(brick);
      most = std::max(most, brick.cell_count());
      fewest = std::min(fewest, brick.cell_count());
    }
    REQUIRE(boxes == Approx(box_volume(whole)).epsilon(1e-12));
    REQUIRE(cells_volume == Approx(volume).epsilon(1e-12));
    // Balanced by centroids; cut cells add pieces on both sides.
    if (p > 1) REQUIRE(static_cast<double>(most) <= 1.75 * static_cast<double>(fewest));
  }
  REQUIRE_THROWS_AS(build_kd_tree(mesh, 0), std::invalid_argument);
}

TEST_CASE("the visibility order is the order rays enter the bricks, orthographic and perspective", "[decompose]") {
  const TetMesh mesh = generate_grid_field({});
  const Scene scene = make_scene(mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  const KdTree tree = build_kd_tree(mesh, 7);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-180, 180);
  for (Projection projection : {Projection::Orthographic, Projection::Perspective})
    for (int v = 0; v < 12; ++v) {
      const Camera camera = view(scene, 32, projection, angle(rng), angle(rng) / 2);
      const std::vector<int> order = visibility_order(tree, camera);
      std::vector<int> rank(order.size());
      for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
      for (int y = 0; y < 32; y += 3)
        for (int x = 0; x < 32; x += 3) {
          const Ray r = camera.ray(x + 0.5, y + 0.5);
          std::vector<std::pair<double, int>> hits;
          for (int b = 0; b < tree.brick_count(); ++b)
            if (double t = box_entry(tree.bricks[b], r.origin, r.direction); t < INFINITY) hits.push_back({t, b});
          std::sort(hits.begin(), hits.end());
          for (std::size_t i = 1; i < hits.size(); ++i)
            if (hits[i].first > hits[i - 1].first + 1e-9) REQUIRE(rank[hits[i - 1].second] < rank[hits[i].second]);
        }
    }
}

TEST_CASE("bricks composited in visibility order match the reference within 1/255", "[decompose]") {
  const double tol = 1.0 / 255;
  GridFieldSpec spec;
  spec.nx = spec.ny = spec.nz = 8;
  spec.jitter = 0.25;
  const TetMesh gaussians = generate_grid_field(spec);
  const TetMesh ball = generate_ball(6, 1.0);
  // Two parts with a tunnel and a notch: holes cross the split planes.
  const TetMesh nonconvex = generate_nonconvex(5);
  for (const TetMesh* mesh : {&gaussians, &ball, &nonconvex}) {
    const Scene scene = make_scene(*mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
    for (Projection projection : {Projection::Orthographic, Projection::Perspective})
      for (int p : {2, 3, 4, 8}) {
        const Camera camera = view(scene, 40, projection, 27, 19);
        INFO("mesh " << (mesh == &gaussians ? "gaussians" : mesh == &ball ? "ball" : "nonconvex") << " P " << p
                     << (projection == Projection::Perspective ? " perspective" : " orthographic"));
        REQUIRE(brick_error(scene, camera, p) <= tol);
      }
  }
}

TEST_CASE("SPX as bricks matches the reference within 1/255", "[decompose]") {
  const Dataset spx = load_dataset("spx");
  const Scene scene = make_scene(spx.mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  for (Projection projection : {Projection::Orthographic, Projection::Perspective})
    for (int p : {2, 3, 4, 8}) {
      INFO("P " << p << (projection == Projection::Perspective ? " perspective" : " orthographic"));
      REQUIRE(brick_error(scene, view(scene, 64, projection, 30, 20), p) <= 1.0 / 255);
    }
}

// At 8 sub-pixel bits pixel (19,30) of brick 1 (P = 2, 4, 8; perspective) was off by 0.011: a
// small clipped boundary face of a hole's wall near the cut plane, seen nearly edge-on, is a
// sliver whose exact projection holds that centre while its snapped one did not. The clipped
// mesh was exact there (its chord lengths sum to the uncut ones) and the reference renderer of
// the brick alone agreed with the whole mesh.
TEST_CASE("SPX bricks at 48^2 in perspective: a clipped sliver decides its pixel as the reference does", "[decompose]") {
  const Dataset spx = load_dataset("spx");
  const Scene scene = make_scene(spx.mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  for (int p : {2, 4, 8}) {
    INFO("P " << p);
    REQUIRE(brick_error(scene, view(scene, 48, Projection::Perspective, 30, 20), p) <= 1.0 / 255);
  }
}

TEST_CASE("Blunt Fin and Post as bricks match the reference within 1/255", "[decompose][slow]") {
  for (const char* name : {"bluntfin", "post"}) {
    const Dataset d = load_dataset(name);
    const Scene scene = make_scene(d.mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
    for (Projection projection : {Projection::Orthographic, Projection::Perspective})
      for (int p : {2, 3, 4, 8}) {
        INFO(name << " P " << p << (projection == Projection::Perspective ? " perspective" : " orthographic"));
        REQUIRE(brick_error(scene, view(scene, 64, projection, 30, 20), p) <= 1.0 / 255);
      }
  }
}

TEST_CASE("brick rendering refuses early ray termination", "[decompose]") {
  const TetMesh cube = generate_cube(2, 2.0);
  const Scene scene = make_scene(cube, builtin_transfer_function("default"), LengthUnit::Diagonal);
  RenderOptions options;
  options.early_termination = 0.01;
  REQUIRE_THROWS_AS(render_brick(scene, view(scene, 8, Projection::Orthographic, 0, 0), options), std::invalid_argument);
}
