// A frame's tile time off its cores (reports/lib/frame_disturbance.hpp): the share computed from
// planted tiles, and measured on a real frame whose workers must share their cores with as many
// spinning threads.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "datasets/generators.hpp"
#include "reports/lib/frame_disturbance.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/render/render_frame.hpp"
#include "test_support.hpp"

using namespace zs;
using namespace zs::reports;

namespace {

TileRecord tile(double start_s, double end_s, double cpu_s) {
  TileRecord t;
  t.start_s = start_s;
  t.end_s = end_s;
  t.cpu_s = cpu_s;
  return t;
}

}  // namespace

TEST_CASE("tile time off core: planted tiles", "[reports][disturbance]") {
  // Each tile's off-core time is its wall less its CPU less one clock read.
  const double read = thread_clock_read_s();
  REQUIRE(read > 0);
  REQUIRE(read < 1e-3);
  Frame f;
  CHECK(tile_time_off_core(f) == 0.0);  // no tiles
  // 0.25 s of 1 s off core, and a tile whose CPU clock read a hair above its wall time counts 0.
  f.tiles = {tile(0.0, 1.0, 0.75 - read), tile(1.0, 3.0, 2.0 + 1e-6)};
  CHECK(tile_time_off_core(f) == Approx(0.25 / 3.0).epsilon(1e-9));
  CHECK_FALSE(OffCoreJudge{}(f));  // 8.3%: under the limit
  f.tiles.push_back(tile(3.0, 4.0, 0.5 - read));  // now 0.75 s of 4 s
  CHECK(tile_time_off_core(f) == Approx(0.75 / 4.0).epsilon(1e-9));
  CHECK(OffCoreJudge{}(f));
  // Exactly one clock read beyond its CPU time: nothing off core.
  Frame quiet;
  quiet.tiles = {tile(0.0, 1.0, 1.0 - read)};
  CHECK(tile_time_off_core(quiet) == Approx(0.0).margin(1e-12));
  CHECK_FALSE(OffCoreJudge{}(std::vector<Frame>{quiet, quiet}));
  CHECK(OffCoreJudge{}(std::vector<Frame>{quiet, f}));
}

TEST_CASE("tile time off core: a frame whose workers share their cores with spinners", "[reports][disturbance]") {
  const std::vector<int> cpus = test::allowed_cpus();
  REQUIRE_FALSE(cpus.empty());
  GridFieldSpec g;
  g.nx = g.ny = g.nz = 14;
  const TetMesh mesh = generate_grid_field(g);
  const MeshTopology topo = build_topology(mesh);
  const Scene scene = make_scene(mesh, builtin_transfer_function("default"), LengthUnit::Diagonal);
  CameraSpec spec;
  spec.width = spec.height = 256;
  const Camera cam(spec, scene.bounds);
  RenderOptions o;
  o.threads = static_cast<int>(cpus.size());
  o.tiling = TilingSpec::parse("8x8");
  // One spinner pinned to each allowed CPU: every worker then gets about half of a core.
  std::atomic<bool> stop{false};
  std::vector<std::thread> spinners;
  for (int c : cpus) {
    spinners.emplace_back([&stop] {
      volatile unsigned long x = 0;
      while (!stop.load(std::memory_order_relaxed)) x = x + 1;
    });
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(c, &one);
    REQUIRE(pthread_setaffinity_np(spinners.back().native_handle(), sizeof one, &one) == 0);
  }
  double most = 0;
  for (int i = 0; i < 3; ++i) most = std::max(most, tile_time_off_core(render_frame(scene, topo, cam, o)));
  stop = true;
  for (std::thread& t : spinners) t.join();
  INFO("most tile time off core: " << most);
  CHECK(most > kMostTimeOffCore);
  CHECK(most < 1.0);
}
