// The body of every render case: untimed set-up and image check, timed frames confined to the
// case's thread count, then counters (rates over real time, per-frame averages, peaks).
#include "bench_cases.hpp"

#include "counters/region_counters.hpp"
#include "zsweep/render/render_frame.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "bench_scene.hpp"
#include "zsweep/image/image.hpp"

namespace zs::bench {
namespace {

using Clock = std::chrono::steady_clock;

int g_failed = 0;

struct CaseState {
  CaseSpec spec;
  bool checked = false;
  std::string error;  // set by the image check; every later call reports it
};

// Mean frame time of each family's threads:1 case in this run, for the efficiency counter.
struct Baselines {
  std::map<std::string, std::pair<double, std::int64_t>> seconds_frames;
};

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

// Renders one untimed frame and compares its hash with the 1-thread `original`'s.
std::string check_image(const CaseSpec& spec, DatasetCache& cache, BenchDataset& d,
                        const Camera& camera) {
  std::string error;
  const std::uint64_t ref = cache.reference_hash(d, spec.size, spec.options, error);
  if (!error.empty()) return error;
  try {
    const std::uint64_t h = image_hash(render_frame(d.scene, *d.topo, camera, spec.options, d.octree.get()).image);
    if (h == ref) return {};
    return "image mismatch: hash " + hex(h) + " differs from the 1-thread original's " + hex(ref) +
           " for the same dataset, size and camera (every policy must give a bitwise-identical image); not timed";
  } catch (const std::exception& e) {
    return std::string("render failed: ") + e.what();
  }
}

void run_case(benchmark::State& state, CaseState& cs, DatasetCache& cache, Baselines& baselines) {
  const CaseSpec& spec = cs.spec;
  const RenderOptions& o = spec.options;
  const bool octree = o.algorithm == Algorithm::Tiled && o.culling == Culling::Octree;
  BenchDataset& d = cache.prepared(spec.dataset, octree);
  if (!d.error.empty()) {
    ++g_failed;
    state.SkipWithError(d.error.c_str());
    return;
  }
  const Camera camera = bench_camera(d.scene, spec.size);
  if (!cs.checked) {
    cs.checked = true;
    cs.error = check_image(spec, cache, d, camera);
    if (!cs.error.empty()) std::fprintf(stderr, "zsweep_bench: %s: %s\n", spec.name().c_str(), cs.error.c_str());
  }
  if (!cs.error.empty()) {
    ++g_failed;
    state.SkipWithError(cs.error.c_str());
    return;
  }

  // Hardware counters per frame where the machine has them (the context says why not).
  static RegionCounters counters{CounterSpec{}};
  const TileObserver observer{&RegionCounters::tile_begin_hook, &RegionCounters::tile_end_hook, &counters};
  RenderOptions timed = o;
  if (counters.active()) timed.tile_observer = &observer;
  CounterValues counted;

  double seconds = 0, imbalance = 0, entries = 0, passes = 0;
  std::uint32_t peak_length = 0;
  std::size_t peak_bytes = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    Frame frame;
    try {
      counters.begin_frame();
      frame = render_frame(d.scene, *d.topo, camera, timed, d.octree.get());
      accumulate_counter_values(counted, counters.end_frame().frame);
    } catch (const std::exception& e) {
      ++g_failed;
      state.SkipWithError((std::string("render failed: ") + e.what()).c_str());
      break;
    }
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(frame.image.rgba.data());
    imbalance += load_imbalance(frame.stats.worker_busy_s);
    entries += static_cast<double>(frame.stats.counts.entries_inserted);
    passes += static_cast<double>(frame.stats.counts.composite_passes);
    peak_length = std::max(peak_length, frame.stats.counts.peak_list_length);
    peak_bytes = std::max(peak_bytes, frame.stats.peak_list_bytes);
  }
  const auto iters = static_cast<std::int64_t>(state.iterations());
  if (state.error_occurred() || iters == 0) return;

  using benchmark::Counter;
  const double tets = static_cast<double>(d.data->mesh.cell_count());
  state.SetItemsProcessed(iters * static_cast<std::int64_t>(spec.size) * spec.size);
  state.counters["size"] = spec.size;
  state.counters["render_threads"] = o.threads;  // "threads" would clash with the JSON field
  state.counters["tiles_x"] = spec.tiles_x();
  state.counters["tiles_y"] = spec.tiles_y();
  state.counters["tets"] = tets;
  state.counters["tets/s"] = Counter(tets * static_cast<double>(iters), Counter::kIsRate);
  state.counters["entries/s"] = Counter(entries, Counter::kIsRate);
  state.counters["imbalance"] = Counter(imbalance, Counter::kAvgIterations);
  state.counters["composite_passes"] = Counter(passes, Counter::kAvgIterations);
  state.counters["peak_list_length"] = peak_length;
  state.counters["peak_list_bytes"] = static_cast<double>(peak_bytes);
  for (const auto& [event, value] : counted) state.counters[event] = Counter(static_cast<double>(value), Counter::kAvgIterations);

  const double frame_s = seconds / static_cast<double>(iters);
  auto& base = baselines.seconds_frames[spec.family()];
  if (o.threads == 1) {
    base.first += seconds;
    base.second += iters;
    state.counters["efficiency"] = 1.0;
  } else if (base.second > 0) {
    const double t1 = base.first / static_cast<double>(base.second);
    state.counters["efficiency"] = t1 / (o.threads * frame_s);
  }
}

double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

}  // namespace

int failed_cases() { return g_failed; }

void register_cases(const std::vector<CaseSpec>& cases, DatasetCache& cache) {
  static Baselines baselines;
  for (const CaseSpec& spec : cases) {
    auto cs = std::make_shared<CaseState>();
    cs->spec = spec;
    DatasetCache* c = &cache;
    benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(
        spec.name().c_str(), [cs, c](benchmark::State& state) { run_case(state, *cs, *c, baselines); });
    b->UseRealTime()->Unit(benchmark::kMillisecond)->ComputeStatistics("min", &min_of);
  }
}

}  // namespace zs::bench
