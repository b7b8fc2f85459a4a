// The sweep renderers: watertight coverage, agreement with the reference, determinism across
// policies and thread counts, and the bookkeeping invariants of the pixel lists.
#include <catch2/catch.hpp>

#include <cmath>

#include "datasets/generators.hpp"
#include "datasets/registry.hpp"
#include "test_support.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/reference/reference_renderer.hpp"
#include "zsweep/render/render_frame.hpp"

using namespace zs;

namespace {

TransferFunction constant_tf(double e, double kappa) {
  return TransferFunction{{0.0, 1.0}, {{e, e, e, kappa}, {e, e, e, kappa}}};
}

RenderOptions tiled(const std::string& tiling, SchedulerKind s = SchedulerKind::Dynamic, int threads = 1,
                    AllocatorKind a = AllocatorKind::Pool) {
  RenderOptions o;
  o.tiling = TilingSpec::parse(tiling);
  o.scheduler = s;
  o.threads = threads;
  o.allocator = a;
  return o;
}

}  // namespace

TEST_CASE("a constant cube seen face-on matches the analytic image at every tiling", "[sweep]") {
  const TetMesh cube = generate_cube(3, 2.0);
  const MeshTopology topo = build_topology(cube);
  const double E = 0.7, kappa = 1.3;
  const Scene scene = make_scene(cube, constant_tf(E, kappa), LengthUnit::World);
  CameraSpec spec;
  spec.width = spec.height = 48;
  const Camera camera(spec, scene.bounds);
  const double expected = E / kappa * (1 - std::exp(-kappa * 2.0));
  for (const std::string tiling : {"1x1", "2x3", "16x16", "48x48"}) {
    SECTION("tiling " + tiling) {
      const Frame f = render_frame(scene, topo, camera, tiled(tiling));
      int inside = 0;
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
          const Vec3 w = camera.from_screen({x + 0.5, y + 0.5, 1.0});
          const bool in = std::fabs(w.x) < 1 && std::fabs(w.y) < 1;
          const double want = in ? expected : 0.0;
          INFO("pixel " << x << "," << y);
          REQUIRE(f.image.pixel(x, y)[0] == Approx(want).margin(1e-5));
          REQUIRE(f.image.pixel(x, y)[3] == Approx(in ? 1 - std::exp(-kappa * 2.0) : 0.0).margin(1e-5));
          inside += in;
        }
      REQUIRE(inside > 0);
      REQUIRE(f.stats.counts.entries_inserted == f.stats.counts.entries_composited);
    }
  }
}

TEST_CASE("a rotated constant cube has no crack or double hit against the exact chord image", "[sweep]") {
  const TetMesh cube = generate_cube(4, 2.0);
  const MeshTopology topo = build_topology(cube);
  const Scene scene = make_scene(cube, constant_tf(0.25, 0.0), LengthUnit::World);
  CameraSpec spec;
  spec.width = spec.height = 40;
  spec.rot_y_deg = 33;
  spec.rot_x_deg = 21;
  const Camera camera(spec, scene.bounds);
  const FaceOctree octree = build_face_octree(cube, topo, 8);
  const Image ref = render_reference(scene, camera);
  for (const std::string tiling : {"1x1", "5x7", "40x40"}) {
    SECTION("tiling " + tiling) {
      for (int variant = 0; variant < 3; ++variant) {
        RenderOptions o = tiled(tiling);
        o.algorithm = variant == 0 ? Algorithm::Original : Algorithm::Tiled;
        o.culling = variant == 2 ? Culling::Octree : Culling::Bins;
        const Frame f = render_frame(scene, topo, camera, o, &octree);
        const ImageDiff d = compare_images(f.image, ref);
        INFO(algorithm_name(o.algorithm) << "/" << culling_name(o.culling) << " max_abs " << d.max_abs);
        // A crack loses a whole cell (≥ 0.25 · 0.5 / 4); a double hit adds one.
        REQUIRE(d.max_abs < 1e-5);
        REQUIRE(d.non_finite == 0);
      }
    }
  }
}

TEST_CASE("images are bitwise identical across schedulers, allocators, thread counts and algorithms", "[sweep]") {
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 6;
  g.jitter = 0.3;
  const TetMesh mesh = generate_grid_field(g);
  const MeshTopology topo = build_topology(mesh);
  const Scene scene = make_scene(mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  CameraSpec spec;
  spec.width = 64;
  spec.height = 56;
  spec.rot_y_deg = 20;
  spec.rot_x_deg = -15;
  const Camera camera(spec, scene.bounds);
  RenderOptions base;
  base.algorithm = Algorithm::Original;
  const std::uint64_t want = image_hash(render_frame(scene, topo, camera, base).image);
  for (const std::string tiling : {"1x1", "4x4", "16x16"})
    for (SchedulerKind s : {SchedulerKind::Static, SchedulerKind::Dynamic, SchedulerKind::WorkStealing})
      for (AllocatorKind a : {AllocatorKind::Heap, AllocatorKind::Pool, AllocatorKind::Arena, AllocatorKind::Tbb})
        for (int threads : {1, 2, 3, 8}) {
          const Frame f = render_frame(scene, topo, camera, tiled(tiling, s, threads, a));
          INFO(tiling << " " << scheduler_name(s) << " " << allocator_name(a) << " threads " << threads);
          REQUIRE(image_hash(f.image) == want);
          REQUIRE(f.stats.counts.entries_inserted == f.stats.counts.entries_composited);
        }
  const FaceOctree octree = build_face_octree(mesh, topo, 16);
  for (const std::string tiling : {"1x1", "3x5", "64x56"}) {
    RenderOptions o = tiled(tiling, SchedulerKind::WorkStealing, 2);
    o.culling = Culling::Octree;
    INFO("octree " << tiling);
    REQUIRE(image_hash(render_frame(scene, topo, camera, o, &octree).image) == want);
  }
}

TEST_CASE("compositing triggers change memory and passes, never the image", "[sweep]") {
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 5;
  const TetMesh mesh = generate_grid_field(g);
  const MeshTopology topo = build_topology(mesh);
  const Scene scene = make_scene(mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  CameraSpec spec;
  spec.width = spec.height = 50;
  spec.rot_y_deg = 40;
  const Camera camera(spec, scene.bounds);
  RenderOptions o = tiled("4x4");
  const Frame target = render_frame(scene, topo, camera, o);
  o.trigger = CompositeTrigger::parse("end");
  const Frame end = render_frame(scene, topo, camera, o);
  o.trigger = CompositeTrigger::parse("every:7");
  const Frame every = render_frame(scene, topo, camera, o);
  REQUIRE(image_hash(target.image) == image_hash(end.image));
  REQUIRE(image_hash(target.image) == image_hash(every.image));
  REQUIRE(end.stats.counts.composite_passes == 16);  // one final pass per tile
  REQUIRE(target.stats.counts.composite_passes > 16);
  REQUIRE(target.stats.counts.peak_list_length < end.stats.counts.peak_list_length);
}

TEST_CASE("entries never land before the sweep front: tilings agree bitwise on a dense jittered mesh", "[sweep]") {
  // Plane extrapolation at snapped pixel centres can put an entry slightly nearer than its
  // face's nearest vertex; unless clamped, a compositing pass may already have passed it,
  // and the result would depend on where the tile boundaries fall. With every vertex moved
  // onto a pixel centre, a face's planes are evaluated in float exactly at its vertices, where
  // rounding puts some entries an ulp before the nearest one.
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 14;
  g.jitter = 0.2;
  TetMesh mesh = generate_grid_field(g);
  CameraSpec spec;
  spec.width = spec.height = 300;
  spec.rot_y_deg = 31;
  spec.rot_x_deg = 17;
  const Camera camera(spec, make_scene(mesh, builtin_transfer_function("default"), LengthUnit::Diagonal).bounds);
  for (Vec3& p : mesh.points) {
    const Vec3 s = camera.to_screen(p);
    p = camera.from_screen({std::floor(s.x) + 0.5, std::floor(s.y) + 0.5, s.z});
  }
  const MeshTopology topo = build_topology(mesh);
  const Scene scene = make_scene(mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  RenderOptions base;
  base.algorithm = Algorithm::Original;
  const std::uint64_t want = image_hash(render_frame(scene, topo, camera, base).image);
  std::uint64_t clamped = 0;
  for (const std::string tiling : {"1x1", "7x5", "16x16", "37x41", "adaptive"}) {
    INFO("tiling " << tiling);
    const Frame f = render_frame(scene, topo, camera, tiled(tiling));
    REQUIRE(image_hash(f.image) == want);
    clamped += f.stats.counts.entries_clamped;
  }
  REQUIRE(clamped > 0);  // the mesh and view really exercise the clamp
}

TEST_CASE("Post at 1024^2: tilings agree bitwise with the original sweep", "[sweep][slow]") {
  // The view where unclamped plane extrapolation made 16x16 and 32x32 differ from original.
  const std::string xyz = zs::test::shared_data("plot3d/postxyz.bin");
  if (xyz.empty()) return;
  const Dataset post = load_dataset("post");
  const MeshTopology topo = build_topology(post.mesh);
  const Scene scene = make_scene(post.mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  CameraSpec spec;
  spec.width = spec.height = 1024;
  spec.rot_y_deg = 30;
  spec.rot_x_deg = 20;
  const Camera camera(spec, scene.bounds);
  RenderOptions base;
  base.algorithm = Algorithm::Original;
  const std::uint64_t want = image_hash(render_frame(scene, topo, camera, base).image);
  for (const std::string tiling : {"16x16", "32x32"}) {
    INFO("tiling " << tiling);
    REQUIRE(image_hash(render_frame(scene, topo, camera, tiled(tiling, SchedulerKind::Dynamic, 2)).image) == want);
  }
}

TEST_CASE("early ray termination changes the image by at most epsilon and stays tiling-independent", "[sweep]") {
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 8;
  const TetMesh mesh = generate_grid_field(g);
  const MeshTopology topo = build_topology(mesh);
  // `dense` has E = κ, so whatever lies behind a transmittance T adds at most T·1.
  const Scene scene = make_scene(mesh, builtin_transfer_function("dense"), LengthUnit::Diagonal);
  CameraSpec spec;
  spec.width = spec.height = 64;
  spec.rot_y_deg = 15;
  const Camera camera(spec, scene.bounds);
  const Frame exact = render_frame(scene, topo, camera, tiled("4x4"));
  const double eps = 1e-3;
  std::uint64_t hash = 0;
  for (const std::string tiling : {"1x1", "4x4", "9x7"}) {
    RenderOptions o = tiled(tiling);
    o.early_termination = eps;
    const Frame f = render_frame(scene, topo, camera, o);
    INFO("tiling " << tiling);
    REQUIRE(f.stats.counts.entries_terminated > 0);
    REQUIRE(f.stats.counts.entries_inserted == f.stats.counts.entries_composited);
    REQUIRE(compare_images(f.image, exact.image).max_abs <= eps + 1e-6);
    REQUIRE(compare_images(f.image, exact.image).max_abs > 0);
    if (hash == 0) hash = image_hash(f.image);
    REQUIRE(image_hash(f.image) == hash);
  }
}

TEST_CASE("Post at 1024^2: boundary faces seen edge-on match the reference within 1/255", "[sweep][slow]") {
  // Post's outer walls are planes of the grid: the default view sees some exactly edge-on and
  // 0.01 degrees off it nearly so, where a face's depth changes by many pixels across a snap
  // step. At 8 sub-pixel bits coverage taken from the snapped triangle put 4 pixels 0.504 off
  // the reference in the default view and 23 pixels up to 0.026 off at 0.01 degrees.
  const Dataset post = load_dataset("post");
  const MeshTopology topo = build_topology(post.mesh);
  const Scene scene = make_scene(post.mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  for (double rot_y : {0.0, 0.01}) {
    CameraSpec spec;
    spec.width = spec.height = 1024;
    spec.rot_y_deg = rot_y;
    const Camera camera(spec, scene.bounds);
    const ImageDiff d = compare_images(render_frame(scene, topo, camera, tiled("16x16", SchedulerKind::Dynamic, 2)).image,
                                       render_reference(scene, camera));
    INFO("rot_y " << rot_y << " max_abs " << d.max_abs << " pixels over 1/255 " << d.pixels_over_1_255);
    REQUIRE(d.max_abs <= 1.0 / 255);
  }
}
