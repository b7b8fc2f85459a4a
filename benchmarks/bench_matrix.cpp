// Case names and the default / quick case matrices: which policy combinations are registered,
// in an order that runs each family's threads:1 case before its other thread counts.
#include "bench_matrix.hpp"

namespace zs::bench {
namespace {

struct Combo {
  Culling culling;
  const char* tiling;
  SchedulerKind scheduler;
  AllocatorKind allocator;
};

// The full matrix: culling × tiling × scheduler with the pool, plus the other allocators
// for tiled 16x16 dynamic.
std::vector<Combo> default_combos() {
  std::vector<Combo> c;
  for (Culling cull : {Culling::Bins, Culling::Octree})
    for (const char* t : {"8x8", "16x16", "32x32"})
      for (SchedulerKind s : {SchedulerKind::Static, SchedulerKind::Dynamic, SchedulerKind::WorkStealing})
        c.push_back({cull, t, s, AllocatorKind::Pool});
  for (Culling cull : {Culling::Bins, Culling::Octree})
    for (AllocatorKind a : {AllocatorKind::Heap, AllocatorKind::Arena, AllocatorKind::Tbb})
      c.push_back({cull, "16x16", SchedulerKind::Dynamic, a});
  return c;
}

// CI scale: every culling, scheduler and allocator appears at least once.
std::vector<Combo> quick_combos() {
  return {{Culling::Bins, "16x16", SchedulerKind::Dynamic, AllocatorKind::Pool},
          {Culling::Octree, "16x16", SchedulerKind::Dynamic, AllocatorKind::Pool},
          {Culling::Bins, "8x8", SchedulerKind::Static, AllocatorKind::Pool},
          {Culling::Octree, "32x32", SchedulerKind::WorkStealing, AllocatorKind::Pool},
          {Culling::Bins, "16x16", SchedulerKind::Dynamic, AllocatorKind::Heap},
          {Culling::Bins, "16x16", SchedulerKind::Dynamic, AllocatorKind::Arena},
          {Culling::Bins, "16x16", SchedulerKind::Dynamic, AllocatorKind::Tbb}};
}

}  // namespace

std::string optics_name(const RenderOptions& o) { return o.optics.name(); }

std::string CaseSpec::family() const {
  const RenderOptions& o = options;
  const bool original = o.algorithm == Algorithm::Original;
  return "render/" + dataset + "/" + std::to_string(size) + "/" + algorithm_name(o.algorithm) + "/" +
         (original ? std::string("none") : culling_name(o.culling)) + "/" +
         (original ? std::string("1x1") : o.tiling.name()) + "/" + scheduler_name(o.scheduler) + "/" +
         allocator_name(o.allocator) + "/" + optics_name(o);
}

std::string CaseSpec::name() const { return family() + "/threads:" + std::to_string(options.threads); }

int CaseSpec::tiles_x() const { return options.algorithm == Algorithm::Original ? 1 : options.tiling.nx; }
int CaseSpec::tiles_y() const { return options.algorithm == Algorithm::Original ? 1 : options.tiling.ny; }

std::vector<CaseSpec> build_matrix(const BenchSelection& sel) {
  const std::vector<Combo> combos = sel.quick ? quick_combos() : default_combos();
  std::vector<CaseSpec> cases;
  for (const std::string& d : sel.datasets)
    for (int size : sel.sizes) {
      CaseSpec original{d, size, {}};
      original.options.algorithm = Algorithm::Original;
      original.options.threads = 1;  // the sequential sweep: one thread is its definition
      cases.push_back(original);
      for (const Combo& c : combos)
        for (int t : sel.threads) {
          CaseSpec k{d, size, {}};
          k.options.algorithm = Algorithm::Tiled;
          k.options.culling = c.culling;
          k.options.tiling = TilingSpec::parse(c.tiling);
          k.options.scheduler = c.scheduler;
          k.options.allocator = c.allocator;
          k.options.threads = t;
          cases.push_back(k);
        }
    }
  return cases;
}

}  // namespace zs::bench
