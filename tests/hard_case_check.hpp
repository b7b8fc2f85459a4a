// The check every hard case goes through: the sweep under original and tiled (several tilings,
// schedulers, thread counts, allocators) against the double-precision reference, finite and in
// range, watertight at the raster level, and bitwise identical across every policy.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hard_case_meshes.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/raster/face_raster.hpp"
#include "zsweep/raster/face_setup.hpp"
#include "zsweep/reference/reference_renderer.hpp"
#include "zsweep/render/empty_space.hpp"
#include "zsweep/render/render_frame.hpp"

namespace zs::test {

// Constant emission, no absorption: the image is the chord length (per bounding-box
// diagonal), so a crack loses a cell's chord and a double hit on the boundary adds the gap
// behind it.
inline TransferFunction chord_tf(double e = 1.0) {
  return TransferFunction{{0.0, 1.0}, {{e, e, e, 0.0}, {e, e, e, 0.0}}};
}

// The sub-pixel nudge equivalent to the sweep's top-left rule (see nudged_camera): eps along x,
// eps^2 along y. eps^2/eps = 1e-6 is below the smallest snapped edge slope (2^-8 / width) of
// any image up to 3900 pixels wide, and eps^2 is ~100x the rounding of on-centre vertices.
inline constexpr double kNudgeX = 1e-6, kNudgeY = 1e-12;

struct HardCase {
  std::string name;
  const TetMesh* mesh = nullptr;
  TransferFunction tf = chord_tf();
  LengthUnit unit = LengthUnit::Diagonal;
  CameraSpec view;
  // Exact-geometry views (every vertex on the sweep's sub-pixel grid): the reference samples
  // each pixel where the fill rule decides, so silhouette and edge-on pixels are compared too.
  bool nudge = false;
  // Generic views: render (and reference) the mesh snapped to the sweep's sub-pixel grid for
  // this camera, with the nudged reference; the mesh as given is checked too, more loosely.
  bool snap = false;
  // Max abs error allowed against the reference, every channel and pixel.
  double tol = 1e-5;
  // All policy variants, or the short list (every tiling and scheduler once).
  bool full_variants = true;
};

struct Variant {
  Algorithm algorithm = Algorithm::Tiled;
  std::string tiling = "1x1";
  SchedulerKind scheduler = SchedulerKind::Dynamic;
  int threads = 1;
  AllocatorKind allocator = AllocatorKind::Pool;
  Culling culling = Culling::Bins;
  std::string trigger = "target-z";
  std::string name() const {
    if (algorithm == Algorithm::Original) return "original";
    return tiling + " " + scheduler_name(scheduler) + " x" + std::to_string(threads) + " " + allocator_name(allocator) +
           (culling == Culling::Octree ? " octree" : "") + (trigger != "target-z" ? " " + trigger : "");
  }
};

// original, then per tiling (1x1, uneven, many small tiles, 16x16, adaptive) the 1-thread
// image and three multi-threaded ones: every scheduler at 2 or 3 threads (alternating per
// tiling), allocators rotated; one octree run and the two other compositing triggers.
inline std::vector<Variant> hard_case_variants(bool full = true) {
  std::vector<Variant> v;
  if (!full) {
    // Every tiling kind once, each scheduler once: enough for coverage (cracks, double hits).
    v.push_back({Algorithm::Original});
    v.push_back({Algorithm::Tiled, "1x1", SchedulerKind::Dynamic, 1, AllocatorKind::Pool});
    v.push_back({Algorithm::Tiled, "3x2", SchedulerKind::Static, 2, AllocatorKind::Heap});
    v.push_back({Algorithm::Tiled, "7x5", SchedulerKind::WorkStealing, 3, AllocatorKind::Tbb});
    v.push_back({Algorithm::Tiled, "16x16", SchedulerKind::Dynamic, 3, AllocatorKind::Arena});
    v.push_back({Algorithm::Tiled, "adaptive", SchedulerKind::Static, 2, AllocatorKind::Pool});
    v.push_back({Algorithm::Tiled, "7x5", SchedulerKind::WorkStealing, 2, AllocatorKind::Pool, Culling::Octree});
    return v;
  }
  v.push_back({Algorithm::Original});
  const SchedulerKind schedulers[] = {SchedulerKind::Static, SchedulerKind::Dynamic, SchedulerKind::WorkStealing};
  const AllocatorKind allocators[] = {AllocatorKind::Heap, AllocatorKind::Arena, AllocatorKind::Tbb,
                                      AllocatorKind::Pool};
  int k = 0;
  for (const std::string tiling : {"1x1", "3x2", "7x5", "16x16", "adaptive"}) {
    v.push_back({Algorithm::Tiled, tiling, SchedulerKind::Dynamic, 1, AllocatorKind::Pool});
    for (int s = 0; s < 3; ++s, ++k)
      v.push_back({Algorithm::Tiled, tiling, schedulers[s], 2 + (k + s) % 2, allocators[k % 4]});
  }
  v.push_back({Algorithm::Tiled, "7x5", SchedulerKind::WorkStealing, 2, AllocatorKind::Pool, Culling::Octree});
  v.push_back({Algorithm::Tiled, "7x5", SchedulerKind::Dynamic, 2, AllocatorKind::Arena, Culling::Bins, "every:1"});
  v.push_back({Algorithm::Tiled, "16x16", SchedulerKind::Static, 3, AllocatorKind::Heap, Culling::Bins, "end"});
  return v;
}

struct RasterCoverage {
  std::uint64_t covered = 0;              // (face, pixel centre) pairs: what the sweep must insert
  std::uint64_t bad_cell_pixels = 0;      // a cell's faces covering a pixel other than 0 or 2 times
  std::uint64_t bad_boundary_pixels = 0;  // boundary enters minus exits not 0 at a pixel
};

// Exact, independent of the sweep: each cell's four set-up faces must cover every pixel centre
// zero or two times (in and out), and boundary enters must balance exits at every pixel. With
// `empty` (the cells the sweep skips), of the visible region's faces.
inline RasterCoverage raster_coverage(const Scene& scene, const MeshTopology& topo, const Camera& camera,
                                      const EmptySpace* empty = nullptr) {
  const ViewSetup vs = make_view_setup(scene, topo, camera, empty);
  const PixelRect screen{0, 0, camera.width(), camera.height()};
  RasterCoverage out;
  std::vector<int> balance(screen.area(), 0);
  FaceSetup f;
  FarFaceEdges far;
  for (FaceId fid = 0; fid < vs.face_count; ++fid) {
    if (!set_up_face(vs, fid, f, far)) continue;
    const int sign = (f.tag & kBoundaryEnter) ? 1 : (f.tag & kBoundaryExit) ? -1 : 0;
    rasterize_face(f, screen, far, [&](int x, int y) {
      ++out.covered;
      balance[static_cast<std::size_t>(y) * screen.width() + x] += sign;
    });
  }
  for (int b : balance) out.bad_boundary_pixels += b != 0;
  std::vector<int> count;
  for (std::size_t c = 0; c < topo.cell_faces.size(); ++c) {
    // A skipped cell keeps only its faces that bound visible ones: not a closed cell any more.
    const auto& cells = vs.face_cells[topo.cell_faces[c][0]];
    if (cells[0] != c && cells[1] != c) continue;
    PixelRect box{screen.x1, screen.y1, screen.x0, screen.y0};
    for (FaceId fid : topo.cell_faces[c]) {
      if (!set_up_face(vs, fid, f, far)) continue;
      const PixelRect r = face_pixel_bounds(f, screen);
      if (r.empty()) continue;
      box = {std::min(box.x0, r.x0), std::min(box.y0, r.y0), std::max(box.x1, r.x1), std::max(box.y1, r.y1)};
    }
    if (box.empty()) continue;
    count.assign(box.area(), 0);
    for (FaceId fid : topo.cell_faces[c]) {
      if (!set_up_face(vs, fid, f, far)) continue;
      rasterize_face(f, box, far,
                     [&](int x, int y) { ++count[static_cast<std::size_t>(y - box.y0) * box.width() + (x - box.x0)]; });
    }
    for (int k : count) out.bad_cell_pixels += k != 0 && k != 2;
  }
  return out;
}

struct CaseResult {
  double max_abs = 0;  // worst over variants, vs the reference
  double rmse = 0;
  std::uint64_t hash = 0;
  double unsnapped_max_abs = -1;  // snapped cases: the mesh as given, vs its own reference
  // Empty space (RenderOptions::skip_empty_space, the default): what the frames skipped, and
  // the largest difference from the same view rendered with every cell (-1: nothing skipped).
  std::size_t cells_skipped = 0, cells_merged = 0, faces_skipped = 0;
  double keep_max_abs = -1;
};

struct TopoScene {
  MeshTopology topo;
  Scene scene;
};

inline void report_case(const std::string& name, const CaseResult& r, double tol) {
  if (const char* e = std::getenv("ZS_HARD_CASES_REPORT"); e && *e)
    std::printf("hard case | %-62s | max_abs %.3e | rmse %.3e | tol %.1e | unsnapped %.3e | skipped %zu | hash %016llx\n",
                name.c_str(), r.max_abs, r.rmse, tol, r.unsnapped_max_abs, r.cells_skipped,
                static_cast<unsigned long long>(r.hash));
}

// "(x, y): sweep rgba / reference rgba" of the pixel with the largest difference.
inline std::string worst_pixel(const Image& a, const Image& b) {
  std::size_t worst = 0;
  float most = -1;
  for (std::size_t p = 0; p < a.pixel_count(); ++p)
    for (int k = 0; k < 4; ++k)
      if (const float e = std::fabs(a.rgba[p * 4 + k] - b.rgba[p * 4 + k]); e > most) {
        most = e;
        worst = p;
      }
  char s[160];
  const float* x = &a.rgba[worst * 4];
  const float* y = &b.rgba[worst * 4];
  std::snprintf(s, sizeof s, "(%d, %d): %.6g %.6g %.6g %.6g / %.6g %.6g %.6g %.6g", int(worst % a.width),
                int(worst / a.width), x[0], x[1], x[2], x[3], y[0], y[1], y[2], y[3]);
  return s;
}

// Renders `c` under every variant and checks everything a hard case must satisfy.
inline CaseResult check_hard_case(const HardCase& c) {
  INFO("case: " << c.name);
  REQUIRE(c.mesh != nullptr);
  REQUIRE(check_mesh(*c.mesh).ok());
  // The camera is always the one of the mesh as given, also for its snapped copy.
  const Bounds view_bounds = mesh_bounds(*c.mesh);
  const Camera camera(c.view, view_bounds);
  TetMesh snapped;
  if (c.snap) snapped = snapped_to_subpixels(*c.mesh, camera);
  const TetMesh& mesh = c.snap ? snapped : *c.mesh;
  const MeshTopology topo = build_topology(mesh);
  REQUIRE(topo.nonmanifold_faces == 0);
  const Scene scene = make_scene(mesh, c.tf, c.unit);
  const Camera ref_camera = c.nudge || c.snap ? nudged_camera(c.view, view_bounds, kNudgeX, kNudgeY) : camera;
  ReferenceOptions ropt;
  ropt.threads = 2;
  const Image ref = render_reference(scene, ref_camera, ropt);
  const EmptySpace empty = find_empty_space(scene, topo);
  const RasterCoverage cov = raster_coverage(scene, topo, camera, &empty);
  CHECK(cov.bad_cell_pixels == 0);
  CHECK(cov.bad_boundary_pixels == 0);

  const FaceOctree octree = build_face_octree(mesh, topo, 32);
  CaseResult result;
  bool first = true;
  for (const Variant& v : hard_case_variants(c.full_variants)) {
    RenderOptions o;
    o.algorithm = v.algorithm;
    o.tiling = TilingSpec::parse(v.tiling);
    o.scheduler = v.scheduler;
    o.threads = v.threads;
    o.allocator = v.allocator;
    o.culling = v.culling;
    o.trigger = CompositeTrigger::parse(v.trigger);
    o.optics = OpticsSpec::parse("linear-exact");  // the geometry's error alone, whatever auto would take
    const Frame f = render_frame(scene, topo, camera, o, &octree);
    INFO("variant: " << v.name());
    const ImageDiff d = compare_images(f.image, ref);
    REQUIRE(d.non_finite == 0);
    bool in_range = true;
    for (std::size_t p = 0; p < f.image.pixel_count(); ++p) {
      const float* px = &f.image.rgba[p * 4];
      in_range &= px[0] >= 0 && px[1] >= 0 && px[2] >= 0 && px[3] >= 0 && px[3] <= 1;
    }
    REQUIRE(in_range);
    // Every (face, covered pixel) pair inserted exactly once, whatever the tiles (or dropped
    // because the pixel is already fully opaque, T = 0): no face is lost or projected twice
    // at a tile border.
    REQUIRE(f.stats.counts.entries_inserted + f.stats.counts.entries_terminated == cov.covered);
    REQUIRE(f.stats.counts.entries_inserted == f.stats.counts.entries_composited);
    INFO("max_abs vs reference " << d.max_abs << " (tol " << c.tol << "), pixels over 1/255: " << d.pixels_over_1_255
                                  << ", worst at " << worst_pixel(f.image, ref));
    CHECK(d.max_abs <= c.tol);
    const std::uint64_t h = image_hash(f.image);
    if (first) {
      result.hash = h;
      result.cells_skipped = f.stats.cells_skipped;
      result.cells_merged = f.stats.cells_merged;
      result.faces_skipped = f.stats.faces_skipped;
    }
    first = false;
    CHECK(f.stats.cells_skipped == result.cells_skipped);
    // Same image bitwise for every policy, thread count, tiling and for original.
    CHECK(h == result.hash);
    result.max_abs = std::max(result.max_abs, d.max_abs);
    result.rmse = std::max(result.rmse, d.rmse);
  }
  if (empty.active()) {
    // Every cell rendered: the same image but for segments inside invisible cells whose float
    // end scalars stray past the invisible range's end (a rounding of the scalar planes).
    RenderOptions o;
    o.tiling = TilingSpec::parse("7x5");
    o.optics = OpticsSpec::parse("linear-exact");
    o.skip_empty_space = false;
    const Frame kept = render_frame(scene, topo, camera, o);
    CHECK(kept.stats.cells_skipped == 0);
    const RasterCoverage all = raster_coverage(scene, topo, camera);
    CHECK(kept.stats.counts.entries_inserted + kept.stats.counts.entries_terminated == all.covered);
    const ImageDiff k = compare_images(kept.image, ref);
    INFO("every cell rendered: max_abs vs reference " << k.max_abs);
    CHECK(k.max_abs <= c.tol);
    o.skip_empty_space = true;
    result.keep_max_abs = compare_images(render_frame(scene, topo, camera, o).image, kept.image).max_abs;
    INFO("skipping vs every cell: max_abs " << result.keep_max_abs);
    CHECK(result.keep_max_abs <= 1e-6);
  }
  if (c.snap) {
    // The mesh as given, with the sweep's sub-pixel snapping of coverage: pixel centres within
    // 1/92682 pixel (half a snap step's diagonal) of an edge may take the neighbouring face's
    // plane, a continuous error that stays below what an 8-bit image shows.
    const TopoScene plain = {build_topology(*c.mesh), make_scene(*c.mesh, c.tf, c.unit)};
    const Image plain_ref = render_reference(plain.scene, c.nudge ? ref_camera : camera, ropt);
    RenderOptions o;
    o.tiling = TilingSpec::parse("7x5");
    o.optics = OpticsSpec::parse("linear-exact");
    const ImageDiff d = compare_images(render_frame(plain.scene, plain.topo, camera, o).image, plain_ref);
    result.unsnapped_max_abs = d.max_abs;
    INFO("unsnapped mesh: max_abs vs reference " << d.max_abs);
    CHECK(d.non_finite == 0);
    CHECK(d.pixels_over_1_255 == 0);
  }
  report_case(c.name, result, c.tol);
  return result;
}

}  // namespace zs::test
