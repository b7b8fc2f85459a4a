// The reference renderer: analytic images of homogeneous media, including rays that run
// exactly through vertices, along edges and inside shared faces.
#include <catch2/catch.hpp>

#include <cmath>

#include "datasets/generators.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/reference/reference_renderer.hpp"
#include "zsweep/render/render_frame.hpp"

using namespace zs;

namespace {

TransferFunction constant_tf(double e, double kappa) {
  return TransferFunction{{0.0, 1.0}, {{e, 0.5 * e, 0.25 * e, kappa}, {e, 0.5 * e, 0.25 * e, kappa}}};
}

// Orthographic, face-on, 4 pixels per world unit with every grid vertex of the cube
// [-1,1]^3 (n = 4) on a pixel centre: rays along cell edges and inside shared faces.
Camera aligned_camera(const Scene& scene, int width) {
  CameraSpec spec;
  spec.width = spec.height = width;
  spec.zoom = scene.bounds.radius() * 8.0 / width;
  return Camera(spec, scene.bounds);
}

}  // namespace

TEST_CASE("reference: a homogeneous cube seen face-on is E/kappa(1-exp(-kappa L)) to 1e-9", "[reference]") {
  const TetMesh cube = generate_cube(3, 2.0);
  const double E = 0.8, kappa = 2.5;
  const Scene scene = make_scene(cube, constant_tf(E, kappa), LengthUnit::World);
  CameraSpec spec;
  spec.width = spec.height = 40;
  const Camera camera(spec, scene.bounds);
  std::vector<double> exact;
  ReferenceOptions opt;
  opt.rgba_double = &exact;
  const Image img = render_reference(scene, camera, opt);
  const double want_r = E / kappa * -std::expm1(-kappa * 2.0);
  const double want_a = -std::expm1(-kappa * 2.0);
  int inside = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const Vec3 w = camera.from_screen({x + 0.5, y + 0.5, 1.0});
      const bool in = std::fabs(w.x) < 1 && std::fabs(w.y) < 1;
      const double* d = &exact[(static_cast<std::size_t>(y) * 40 + x) * 4];
      INFO("pixel " << x << "," << y);
      if (in) {
        REQUIRE(std::fabs(d[0] - want_r) <= 1e-9 * want_r);
        REQUIRE(std::fabs(d[1] - 0.5 * want_r) <= 1e-9 * 0.5 * want_r);
        REQUIRE(std::fabs(d[3] - want_a) <= 1e-9 * want_a);
        REQUIRE(img.pixel(x, y)[0] == static_cast<float>(d[0]));
        ++inside;
      } else {
        REQUIRE(d[0] == 0.0);
        REQUIRE(d[3] == 0.0);
      }
    }
  REQUIRE(inside > 100);
}

TEST_CASE("reference: rays through vertices, along edges and inside shared faces see the full chord", "[reference]") {
  const TetMesh cube = generate_cube(4, 2.0);
  const double E = 0.5;
  const Scene scene = make_scene(cube, constant_tf(E, 0.0), LengthUnit::World);
  const Camera camera = aligned_camera(scene, 17);
  // Vertex x = -1 lands on the centre of pixel column 4 (8.5 - 4 = 4.5).
  REQUIRE(camera.to_screen({-1, 0, 0}).x == Approx(4.5));
  ReferenceStats stats;
  const Image img = render_reference(scene, camera, {}, &stats);
  REQUIRE(stats.overlaps_clipped > 0);  // rays inside shared faces hit both cells
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 17; ++x) {
      const bool strictly_in = x > 4 && x < 12 && y > 4 && y < 12;
      const bool outside = x < 4 || x > 12 || y < 4 || y > 12;
      INFO("pixel " << x << "," << y);
      if (strictly_in) REQUIRE(img.pixel(x, y)[0] == Approx(E * 2.0).epsilon(1e-9));
      if (outside) REQUIRE(img.pixel(x, y)[0] == 0.0f);
    }
}

TEST_CASE("sweep: rays through vertices and along edges match the reference", "[sweep]") {
  const TetMesh cube = generate_cube(4, 2.0);
  const MeshTopology topo = build_topology(cube);
  const Scene scene = make_scene(cube, constant_tf(0.5, 0.7), LengthUnit::World);
  const Camera camera = aligned_camera(scene, 17);
  const Image ref = render_reference(scene, camera);
  for (const std::string tiling : {"1x1", "3x3", "17x17"}) {
    RenderOptions o;
    o.tiling = TilingSpec::parse(tiling);
    const Frame f = render_frame(scene, topo, camera, o);
    // Boundary pixels (centre exactly on the cube's silhouette) are owned by the fill rule on
    // one side only, so they may legitimately differ from the closed-cell reference.
    for (int y = 5; y < 12; ++y)
      for (int x = 5; x < 12; ++x) {
        INFO(tiling << " pixel " << x << "," << y);
        REQUIRE(f.image.pixel(x, y)[0] == Approx(ref.pixel(x, y)[0]).epsilon(1e-5));
      }
  }
}
