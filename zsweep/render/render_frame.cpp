#include "zsweep/render/render_frame.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <memory>
#include <type_traits>
#include <variant>

#include <tbb/parallel_sort.h>

#include "zsweep/core/radix_sort.hpp"
#include "zsweep/core/thread_cpu_clock.hpp"
#include "zsweep/optics/optics_spec.hpp"
#include "zsweep/policy/adaptive_tiling.hpp"
#include "zsweep/raster/view_setup.hpp"
#include "zsweep/sweep/face_bins.hpp"
#include "zsweep/sweep/sweep_key.hpp"
#include "zsweep/sweep/tile_sweeper.hpp"

namespace zs {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// A tile's thread CPU time, unlike its wall time, is what the schedule simulator should be fed.
double thread_cpu_seconds() { return 1e-9 * double(thread_cpu_ns()); }

constexpr std::size_t kFaceLookahead = 8;

// Everything one worker owns during a frame.
template <bool Ortho, class Blocks, class Integrator>
struct Worker {
  Blocks blocks;
  TileSweeper<Ortho, Blocks, Integrator> sweeper;
  std::vector<std::uint64_t> keys, scratch;
  std::vector<std::uint32_t> vertex_stamp;
  std::vector<std::uint32_t> face_stamp;  // octree culling: faces already taken for this tile
  std::vector<TileRecord> records;
  double busy_s = 0;

  Worker(const Integrator& integrator, const Camera& camera, const MeshTopology& topo, const ViewSetup& view,
         float opaque_below, std::size_t vertices, std::size_t faces)
      : sweeper(blocks, integrator, camera, topo.face_cells.data(), view.far_faces, opaque_below),
        vertex_stamp(vertices, ~0u),
        face_stamp(faces, ~0u) {}
};

template <bool Ortho, class Blocks, class Integrator>
struct FrameSweep {
  const Scene& scene;
  const MeshTopology& topo;
  const Camera& camera;
  const RenderOptions& options;
  const ViewSetup& view;
  const Integrator& integrator;
  const FaceOctree* octree;
  Frame& frame;

  float opaque_below() const { return static_cast<float>(options.early_termination); }
  void observe_begin(int worker) const {
    if (const TileObserver* o = options.tile_observer; o && o->begin_tile) o->begin_tile(o->context, worker);
  }
  void observe_end(int worker, const TileRecord& rec) const {
    if (const TileObserver* o = options.tile_observer; o && o->end_tile) o->end_tile(o->context, worker, rec);
  }

  // Paper's target-z rule, or the periodic / end-only ablations, applied before each step.
  template <class Sweeper>
  void maybe_composite(Sweeper& sweeper, float z, float& target, std::uint64_t step, double& composite_s,
                       float next_target) {
    bool now = false;
    switch (options.trigger.kind) {
      case CompositeTrigger::Kind::TargetZ:
        if (z > target) {
          now = target != -std::numeric_limits<float>::infinity();
          target = next_target;
        }
        break;
      case CompositeTrigger::Kind::Every: now = step > 0 && step % options.trigger.period == 0; break;
      case CompositeTrigger::Kind::End: break;
    }
    if (!now) return;
    const auto t0 = Clock::now();
    sweeper.composite_before(z);
    composite_s += seconds_between(t0, Clock::now());
  }

  void run_tiled() {
    const int W = camera.width(), H = camera.height();
    const auto t_cull = Clock::now();
    const std::vector<PixelRect> tiles =
        options.tiling.kind == TilingSpec::Kind::Adaptive
            ? adaptive_tiles(view, W, H, options.tiling.max_share, options.tile_cost).tiles
            : uniform_tiles(W, H, options.tiling.nx, options.tiling.ny);
    const bool use_octree = options.culling == Culling::Octree;
    const FaceBins bins = use_octree ? FaceBins{} : bin_faces(view, tiles, W, H);
    const std::vector<PixelRect> leaf_rects = use_octree ? project_leaves(*octree, camera) : std::vector<PixelRect>{};
    frame.stats.cull_s = seconds_between(t_cull, Clock::now());

    const int threads = std::max(1, options.threads);
    std::vector<std::unique_ptr<Worker<Ortho, Blocks, Integrator>>> workers;
    for (int w = 0; w < threads; ++w)
      workers.push_back(std::make_unique<Worker<Ortho, Blocks, Integrator>>(integrator, camera, topo, view, opaque_below(), scene.mesh->vertex_count(),
                                                               use_octree ? topo.face_count() : 0));

    const auto t_sweep = Clock::now();
    run_tiles(options.scheduler, threads, tiles.size(), [&](int w, std::size_t t) {
      Worker<Ortho, Blocks, Integrator>& me = *workers[w];
      TileRecord rec;
      rec.rect = tiles[t];
      rec.worker = w;
      observe_begin(w);
      const auto t0 = Clock::now();
      const double cpu0 = thread_cpu_seconds();
      rec.start_s = seconds_between(t_sweep, t0);
      me.keys.clear();
      if (use_octree) {
        // The leaves whose projection meets the tile's shaft, then each of their faces once,
        // kept when its own snapped bounds meet the tile.
        const PixelRect& tile = tiles[t];
        for (std::size_t l = 0; l < leaf_rects.size(); ++l) {
          const PixelRect& r = leaf_rects[l];
          if (r.x1 <= tile.x0 || r.x0 >= tile.x1 || r.y1 <= tile.y0 || r.y0 >= tile.y1) continue;
          for (std::uint32_t f : octree->leaf_faces.row(l)) {
            if (me.face_stamp[f] == t) continue;
            me.face_stamp[f] = static_cast<std::uint32_t>(t);
            if (!view.faces[f].empty() && !face_pixel_bounds(view.faces[f], tile).empty())
              me.keys.push_back(depth_key(view.face_near[f], f));
          }
        }
        std::sort(me.keys.begin(), me.keys.end());
      } else {
        const std::span<const std::uint64_t> row = bins.row(t);
        me.keys.assign(row.begin(), row.end());
        radix_sort_by_high_word(me.keys, me.scratch);  // a bin lists its faces in id order
      }
      rec.candidate_faces = me.keys.size();
      me.sweeper.begin(tiles[t]);
      float target = -std::numeric_limits<float>::infinity();
      std::uint64_t vertices = 0, step = 0;
      const std::size_t n_keys = me.keys.size();
      for (std::size_t k = 0; k < n_keys; ++k) {
        // A tile's faces in depth order are scattered through the frame's arrays (hundreds of
        // MB on SPX3): fetch the set-up of a face a few steps ahead.
        if (k + kFaceLookahead < n_keys) {
          const std::uint32_t ahead = key_id(me.keys[k + kFaceLookahead]);
          __builtin_prefetch(&view.faces[ahead]);
          __builtin_prefetch(&view.face_target[ahead]);
          __builtin_prefetch(&topo.faces[ahead]);
        }
        const std::uint64_t key = me.keys[k];
        const std::uint32_t f = key_id(key);
        const float near = key_depth(key);  // = view.face_near[f], which is never negative
        maybe_composite(me.sweeper, near, target, step++, rec.composite_s, view.face_target[f]);
        for (VertexId v : topo.faces[f])
          if (me.vertex_stamp[v] != t) {
            me.vertex_stamp[v] = static_cast<std::uint32_t>(t);
            ++vertices;
          }
        me.sweeper.project(view.faces[f], near);
      }
      const auto tc = Clock::now();
      me.sweeper.finish(frame.image);
      rec.composite_s += seconds_between(tc, Clock::now());
      rec.counts = me.sweeper.counts();
      rec.counts.vertices_swept = vertices;
      rec.cpu_s = thread_cpu_seconds() - cpu0;
      const auto t1 = Clock::now();
      rec.end_s = seconds_between(t_sweep, t1);
      me.busy_s += seconds_between(t0, t1);
      observe_end(w, rec);
      me.records.push_back(rec);
    });
    frame.stats.sweep_s = seconds_between(t_sweep, Clock::now());
    merge(workers);
  }

  void run_original() {
    const TetMesh& mesh = *scene.mesh;
    auto worker = std::make_unique<Worker<Ortho, Blocks, Integrator>>(integrator, camera, topo, view, opaque_below(), 0, 0);
    observe_begin(0);
    const auto t_sweep = Clock::now();
    const double cpu0 = thread_cpu_seconds();  // the parallel sort's helpers not counted
    TileRecord rec;
    rec.rect = {0, 0, camera.width(), camera.height()};
    std::vector<std::uint64_t>& order = worker->keys;
    order.resize(mesh.vertex_count());
    for (std::uint32_t v = 0; v < order.size(); ++v) order[v] = depth_key(static_cast<float>(view.screen[v].z), v);
    tbb::parallel_sort(order.begin(), order.end());
    std::vector<bool> cell_done(mesh.cell_count(), false), face_done(topo.face_count(), false);
    auto& sweeper = worker->sweeper;
    sweeper.begin(rec.rect);
    float target = -std::numeric_limits<float>::infinity();
    std::uint64_t step = 0;
    for (std::uint64_t key : order) {
      const auto v = static_cast<VertexId>(key);
      const float z = static_cast<float>(view.screen[v].z);
      // The use set's farthest vertex: the target z if this vertex starts a new one.
      float far = z;
      for (std::uint32_t c : topo.vertex_cells.row(v))
        for (VertexId u : mesh.tets[c]) far = std::max(far, static_cast<float>(view.screen[u].z));
      maybe_composite(sweeper, z, target, step++, rec.composite_s, far);
      for (std::uint32_t c : topo.vertex_cells.row(v)) {
        if (cell_done[c]) continue;
        cell_done[c] = true;
        for (FaceId f : topo.cell_faces[c]) {
          if (face_done[f]) continue;
          face_done[f] = true;
          if (!view.faces[f].empty()) sweeper.project(view.faces[f], view.face_near[f]);
          else ++sweeper.counts().faces_projected;
        }
      }
    }
    const auto tc = Clock::now();
    sweeper.finish(frame.image);
    rec.composite_s += seconds_between(tc, Clock::now());
    rec.counts = sweeper.counts();
    rec.counts.vertices_swept = order.size();
    rec.candidate_faces = topo.face_count();
    rec.cpu_s = thread_cpu_seconds() - cpu0;
    rec.end_s = seconds_between(t_sweep, Clock::now());
    worker->busy_s = rec.end_s;
    observe_end(0, rec);
    worker->records.push_back(rec);
    frame.stats.sweep_s = rec.end_s;
    std::vector<std::unique_ptr<Worker<Ortho, Blocks, Integrator>>> workers;
    workers.push_back(std::move(worker));
    merge(workers);
  }

  void merge(std::vector<std::unique_ptr<Worker<Ortho, Blocks, Integrator>>>& workers) {
    FrameStats& s = frame.stats;
    s.threads = static_cast<int>(workers.size());
    for (auto& w : workers) {
      s.worker_busy_s.push_back(w->busy_s);
      s.peak_live_nodes += w->sweeper.peak_live_entries();
      s.peak_list_bytes += w->sweeper.peak_list_bytes();
      for (TileRecord& r : w->records) {
        SweepCounts& c = s.counts;
        c.faces_projected += r.counts.faces_projected;
        c.vertices_swept += r.counts.vertices_swept;
        c.entries_inserted += r.counts.entries_inserted;
        c.entries_composited += r.counts.entries_composited;
        c.entries_clamped += r.counts.entries_clamped;
        c.entries_terminated += r.counts.entries_terminated;
        c.segments_integrated += r.counts.segments_integrated;
        c.composite_passes += r.counts.composite_passes;
        c.peak_list_length = std::max(c.peak_list_length, r.counts.peak_list_length);
        s.composite_s += r.composite_s;
        frame.tiles.push_back(r);
      }
#ifdef ZS_COUNT_INVARIANTS
      assert(w->blocks.count.live == 0 && "every pixel-list block is freed by the end of the frame");
#endif
    }
    std::sort(frame.tiles.begin(), frame.tiles.end(), [](const TileRecord& a, const TileRecord& b) {
      return a.rect.y0 != b.rect.y0 ? a.rect.y0 < b.rect.y0 : a.rect.x0 < b.rect.x0;
    });
#ifdef ZS_COUNT_INVARIANTS
    assert(s.counts.entries_inserted == s.counts.entries_composited && "every entry composited exactly once");
#endif
  }
};

template <bool Ortho>
void sweep_with_policies(const Scene& scene, const MeshTopology& topo, const Camera& camera,
                         const RenderOptions& options, const ViewSetup& view, const FaceOctree* octree, Frame& frame) {
  // One dispatch per frame: each allocator × integrator pair gets its own instantiation of
  // the sweep, so the per-pixel and per-segment code calls both directly.
  const AnyIntegrator integrator = make_integrator(scene.tf, options.optics);
  std::visit(
      [&](auto proto, const auto& integ) {
        using Blocks = decltype(proto);
        using Integrator = std::decay_t<decltype(integ)>;
        FrameSweep<Ortho, Blocks, Integrator> sweep{scene, topo, camera, options, view, integ, octree, frame};
        if (options.algorithm == Algorithm::Original) sweep.run_original();
        else sweep.run_tiled();
      },
      make_list_allocator(options.allocator), integrator);
}

Frame render_frame_in_arena(const Scene& scene, const MeshTopology& topo, const Camera& camera,
                            const RenderOptions& options, const FaceOctree* octree) {
  const auto t0 = Clock::now();
  Frame frame;
  frame.image = Image::for_overwrite(camera.width(), camera.height());  // the tiles cover the screen
#ifdef ZS_COUNT_INVARIANTS
  // A pixel no tile wrote stays NaN, which every image check in the tests rejects.
  std::fill(frame.image.rgba.begin(), frame.image.rgba.end(), std::numeric_limits<float>::quiet_NaN());
#endif
  const ViewSetup view = make_view_setup(scene, topo, camera);
  frame.stats.setup_s = seconds_between(t0, Clock::now());
  frame.stats.empty_faces = view.empty_faces;
  if (camera.orthographic()) sweep_with_policies<true>(scene, topo, camera, options, view, octree, frame);
  else sweep_with_policies<false>(scene, topo, camera, options, view, octree, frame);
  frame.stats.total_s = seconds_between(t0, Clock::now());
  return frame;
}

}  // namespace

double load_imbalance(const std::vector<double>& busy) {
  if (busy.empty()) return 0;
  double sum = 0, most = 0;
  for (double b : busy) {
    sum += b;
    most = std::max(most, b);
  }
  return most > 0 ? 1.0 - (sum / busy.size()) / most : 0.0;
}

Frame render_frame(const Scene& scene, const MeshTopology& topo, const Camera& camera, const RenderOptions& options,
                   const FaceOctree* octree) {
  if (options.algorithm == Algorithm::Tiled && options.culling == Culling::Octree && !octree)
    throw std::invalid_argument("octree culling needs the mesh's FaceOctree (build_face_octree)");
  // The whole frame, set-up included, runs on exactly `threads` threads, so a 1-thread frame
  // is a 1-thread measurement.
  const int threads = options.algorithm == Algorithm::Original ? 1 : std::max(1, options.threads);
  const ThreadBudget budget(threads);
  tbb::task_arena arena(threads);
  Frame frame;
  arena.execute([&] { frame = render_frame_in_arena(scene, topo, camera, options, octree); });
  return frame;
}

}  // namespace zs
