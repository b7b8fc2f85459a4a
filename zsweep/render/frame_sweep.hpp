// FrameSweep: the sweep of one frame with every policy a type — projection, list allocator,
// integrator and compositing rule as template arguments, tiling, culling and scheduler chosen
// once in run_tiled — so the per-face and per-pixel code has no branch on a policy. Included
// only by the per-integrator translation units (sweep_frame_*.cpp) that instantiate it.
#pragma once

#include <algorithm>
#include <cassert>
#include <chrono>
#include <limits>
#include <memory>
#include <variant>
#include <vector>

#include "zsweep/core/thread_cpu_clock.hpp"
#include "zsweep/policy/composite_rule.hpp"
#include "zsweep/policy/culling.hpp"
#include "zsweep/policy/list_allocator.hpp"
#include "zsweep/policy/scheduler.hpp"
#include "zsweep/policy/tiling.hpp"
#include "zsweep/raster/face_setup.hpp"
#include "zsweep/render/sweep_frame.hpp"
#include "zsweep/sweep/sweep_key.hpp"
#include "zsweep/sweep/tile_sweeper.hpp"

namespace zs {

namespace frame_clock {
using Clock = std::chrono::steady_clock;
inline double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
// A tile's thread CPU time, unlike its wall time, is what the schedule simulator should be fed.
inline double thread_cpu_seconds() { return 1e-9 * double(thread_cpu_ns()); }
}  // namespace frame_clock

// Everything one worker owns during a frame.
template <bool Ortho, ListAllocator Blocks, SegmentIntegrator Integrator>
struct SweepWorker {
  Blocks blocks;
  TileSweeper<Ortho, Blocks, Integrator> sweeper;
  std::vector<std::uint64_t>& keys;           // the Renderer's, kept across frames
  std::vector<std::uint32_t>& vertex_stamp;   // the tile each vertex was last counted in
  std::vector<TileRecord> records;
  double busy_s = 0;

  SweepWorker(const Integrator& integrator, const FrameInputs& in, float opaque_below, std::size_t vertices,
              WorkerScratch& scratch)
      : sweeper(blocks, integrator, in.camera, in.view.face_cells, opaque_below),
        keys(scratch.keys), vertex_stamp(scratch.vertex_stamp) {
    // Stamps are tile indices, which repeat from frame to frame: every one is reset.
    vertex_stamp.assign(vertices, ~0u);
  }
};

// The wall and thread-CPU span of one tile, from the start of the sweep phase.
class TileTimer {
 public:
  TileTimer(frame_clock::Clock::time_point sweep_start, TileRecord& rec)
      : sweep_start_(sweep_start), rec_(rec), t0_(frame_clock::Clock::now()), cpu0_(frame_clock::thread_cpu_seconds()) {
    rec_.start_s = frame_clock::seconds_between(sweep_start_, t0_);
  }
  // Fills the record's end and CPU time; returns the tile's wall time.
  double stop() {
    rec_.cpu_s = frame_clock::thread_cpu_seconds() - cpu0_;
    const auto t1 = frame_clock::Clock::now();
    rec_.end_s = frame_clock::seconds_between(sweep_start_, t1);
    return frame_clock::seconds_between(t0_, t1);
  }

 private:
  frame_clock::Clock::time_point sweep_start_;
  TileRecord& rec_;
  frame_clock::Clock::time_point t0_;
  double cpu0_;
};

template <bool Ortho, ListAllocator Blocks, SegmentIntegrator Integrator, CompositeRule Rule>
class FrameSweep {
 public:
  using Worker = SweepWorker<Ortho, Blocks, Integrator>;

  FrameSweep(const FrameInputs& in, const Integrator& integrator, Rule rule, Frame& frame)
      : in_(in), integrator_(integrator), rule_(rule), frame_(frame) {}

  void run() {
    if (in_.options.algorithm == Algorithm::Original) run_original();
    else std::visit([&](const auto& tiling) { run_tiled(tiling.tiles(in_.view, width(), height())); },
                    make_tiling(in_.options.tiling, in_.options.tile_cost));
  }

 private:
  using Clock = frame_clock::Clock;
  static constexpr std::size_t kFaceLookahead = 8;

  int width() const { return in_.camera.width(); }
  int height() const { return in_.camera.height(); }
  float opaque_below() const { return static_cast<float>(in_.options.early_termination); }
  std::unique_ptr<Worker> make_worker(int w, std::size_t vertices) const {
    return std::make_unique<Worker>(integrator_, in_, opaque_below(), vertices, in_.buffers.worker(w));
  }
  void observe_begin(int worker) const {
    if (const TileObserver* o = in_.options.tile_observer; o && o->begin_tile) o->begin_tile(o->context, worker);
  }
  void observe_end(int worker, const TileRecord& rec) const {
    if (const TileObserver* o = in_.options.tile_observer; o && o->end_tile) o->end_tile(o->context, worker, rec);
  }

  template <class Sweeper>
  static void composite_before(Sweeper& sweeper, float depth, double& composite_s) {
    const auto t0 = Clock::now();
    sweeper.composite_before(depth);
    composite_s += frame_clock::seconds_between(t0, Clock::now());
  }

  void run_tiled(const std::vector<PixelRect>& tiles) {
    const int threads = std::max(1, in_.options.threads);
    const auto t_cull = Clock::now();
    if (in_.options.culling == Culling::Octree) {
      OctreeCulling culling(in_.buffers.culling, *in_.octree, in_.camera, in_.view, tiles, threads);
      sweep_tiles(tiles, culling, threads, t_cull);
    } else {
      BinCulling culling(in_.buffers.culling, in_.view, tiles, width(), height(), threads);
      frame_.stats.empty_faces = culling.undrawn_faces();  // the other paths: Renderer::render
      sweep_tiles(tiles, culling, threads, t_cull);
    }
  }

  template <TileCulling Culler>
  void sweep_tiles(const std::vector<PixelRect>& tiles, Culler& culling, int threads, Clock::time_point t_cull) {
    frame_.stats.cull_s = frame_clock::seconds_between(t_cull, Clock::now());
    std::vector<std::unique_ptr<Worker>> workers;
    in_.buffers.ensure_workers(threads);
    for (int w = 0; w < threads; ++w) workers.push_back(make_worker(w, in_.scene.mesh->vertex_count()));
    const TileSource* source = in_.options.tile_source;  // set when the frame is split across processes
    if (source) source->begin(source->context, tiles.size(), threads, frame_.image);
    const auto t_sweep = Clock::now();
    run_tiles(in_.options.scheduler, threads, tiles.size(),
              [&](int w, std::size_t t) { sweep_tile(*workers[w], culling, tiles[t], w, t, t_sweep); }, source);
    frame_.stats.sweep_s = frame_clock::seconds_between(t_sweep, Clock::now());
    merge(workers);
  }

  template <TileCulling Culler>
  void sweep_tile(Worker& me, Culler& culling, const PixelRect& rect, int w, std::size_t t, Clock::time_point t_sweep) {
    TileRecord rec;
    rec.rect = rect;
    rec.worker = w;
    observe_begin(w);
    TileTimer timer(t_sweep, rec);
    culling.collect(w, t, me.keys);
    rec.candidate_faces = me.keys.size();
    const std::uint64_t peak_bytes_before = me.sweeper.peak_list_bytes();
    me.sweeper.begin(rect);
    const std::uint64_t vertices = sweep_faces(me, static_cast<std::uint32_t>(t), rec.composite_s);
    const auto tc = Clock::now();
    me.sweeper.finish(frame_.image);
    rec.composite_s += frame_clock::seconds_between(tc, Clock::now());
    rec.counts = me.sweeper.counts();
    rec.counts.vertices_swept = vertices;
    rec.peak_list_bytes_added = me.sweeper.peak_list_bytes() - peak_bytes_before;
    me.busy_s += timer.stop();
    observe_end(w, rec);
    me.records.push_back(rec);
  }

  // Projects the tile's faces (me.keys, in sweep order), compositing when the rule says so;
  // returns how many distinct vertices the faces have (the vertices the tile swept).
  std::uint64_t sweep_faces(Worker& me, std::uint32_t tile, double& composite_s) {
    const ViewSetup& view = in_.view;
    const MeshTopology& topo = in_.topo;
    Rule rule = rule_;
    std::uint64_t vertices = 0;
    FaceSetup face;
    FarFaceEdges far;
    const std::size_t n_keys = me.keys.size();
    for (std::size_t k = 0; k < n_keys; ++k) {
      // A tile's faces in depth order are scattered through the mesh's arrays, far larger than
      // the caches on a large mesh: fetch a face's vertex ids well ahead, and its vertices once
      // those have arrived.
      if (k + 2 * kFaceLookahead < n_keys) {
        const std::uint32_t ahead = key_id(me.keys[k + 2 * kFaceLookahead]);
        __builtin_prefetch(&topo.faces[ahead]);
        __builtin_prefetch(&view.face_cells[ahead]);
      }
      if (k + kFaceLookahead < n_keys) {
        const std::uint32_t ahead = key_id(me.keys[k + kFaceLookahead]);
        for (VertexId v : topo.faces[ahead]) {
          __builtin_prefetch(&view.screen[v]);
          __builtin_prefetch(&view.vertex_target[v]);
        }
      }
      const std::uint64_t key = me.keys[k];
      const std::uint32_t f = key_id(key);
      const float near = key_depth(key);  // = face_near(view, f), which is never negative
      if (rule.due(near, k, face_target(view, f))) composite_before(me.sweeper, near, composite_s);
      for (VertexId v : topo.faces[f])
        if (me.vertex_stamp[v] != tile) {
          me.vertex_stamp[v] = tile;
          ++vertices;
        }
      if (set_up_face(view, f, face, far)) me.sweeper.project(face, near, far);
    }
    return vertices;
  }

  // The sequential ZSWEEP: all vertices in depth order over the whole screen; at each, the
  // not-yet-projected faces of its not-yet-visited cells (its cell use set).
  void run_original() {
    const TetMesh& mesh = *in_.scene.mesh;
    const MeshTopology& topo = in_.topo;
    const ViewSetup& view = in_.view;
    in_.buffers.ensure_workers(1);
    auto worker = make_worker(0, 0);
    observe_begin(0);
    const auto t_sweep = Clock::now();
    TileRecord rec;
    rec.rect = {0, 0, width(), height()};
    TileTimer timer(t_sweep, rec);
    std::vector<std::uint64_t>& order = worker->keys;
    order.resize(mesh.vertex_count());
    for (std::uint32_t v = 0; v < order.size(); ++v) order[v] = depth_key(static_cast<float>(view.screen[v].z), v);
    std::sort(order.begin(), order.end());
    std::vector<bool> cell_done(mesh.cell_count(), false), face_done(topo.face_count(), false);
    auto& sweeper = worker->sweeper;
    FaceSetup face;
    FarFaceEdges exact;
    sweeper.begin(rec.rect);
    Rule rule = rule_;
    std::uint64_t step = 0;
    for (std::uint64_t key : order) {
      const auto v = static_cast<VertexId>(key);
      const float z = static_cast<float>(view.screen[v].z);
      // The use set's farthest vertex: the target z if this vertex starts a new one.
      float far = z;
      for (std::uint32_t c : topo.vertex_cells.row(v))
        for (VertexId u : mesh.tets[c]) far = std::max(far, static_cast<float>(view.screen[u].z));
      if (rule.due(z, step++, far)) composite_before(sweeper, z, rec.composite_s);
      for (std::uint32_t c : topo.vertex_cells.row(v)) {
        if (cell_done[c]) continue;
        cell_done[c] = true;
        for (FaceId f : topo.cell_faces[c]) {
          if (face_done[f]) continue;
          face_done[f] = true;
          if (view.face_cells[f][0] == kNoCell) continue;  // empty space: not projected at all
          if (set_up_face(view, f, face, exact)) sweeper.project(face, face_near(view, f), exact);
          else ++sweeper.counts().faces_projected;
        }
      }
    }
    const auto tc = Clock::now();
    sweeper.finish(frame_.image);
    rec.composite_s += frame_clock::seconds_between(tc, Clock::now());
    rec.counts = sweeper.counts();
    rec.counts.vertices_swept = order.size();
    rec.candidate_faces = topo.face_count();
    rec.peak_list_bytes_added = sweeper.peak_list_bytes();  // a fresh worker: its whole peak
    worker->busy_s = timer.stop();
    observe_end(0, rec);
    worker->records.push_back(rec);
    frame_.stats.sweep_s = rec.end_s;
    std::vector<std::unique_ptr<Worker>> workers;
    workers.push_back(std::move(worker));
    merge(workers);
  }

  // After the timed region: the workers' records and peaks into the frame.
  void merge(std::vector<std::unique_ptr<Worker>>& workers) {
    FrameStats& s = frame_.stats;
    s.threads = static_cast<int>(workers.size());
    for (auto& w : workers) {
      s.worker_busy_s.push_back(w->busy_s);
      s.peak_live_entries += w->sweeper.peak_live_entries();
      s.peak_list_bytes += w->sweeper.peak_list_bytes();
      for (TileRecord& r : w->records) {
        merge_into(s.counts, r.counts);
        s.composite_s += r.composite_s;
        frame_.tiles.push_back(r);
      }
#ifdef ZS_COUNT_INVARIANTS
      assert(w->blocks.count.live == 0 && "every pixel-list block is freed by the end of the frame");
#endif
    }
    std::sort(frame_.tiles.begin(), frame_.tiles.end(), [](const TileRecord& a, const TileRecord& b) {
      return a.rect.y0 != b.rect.y0 ? a.rect.y0 < b.rect.y0 : a.rect.x0 < b.rect.x0;
    });
#ifdef ZS_COUNT_INVARIANTS
    assert(s.counts.entries_inserted == s.counts.entries_composited && "every entry composited exactly once");
#endif
  }

  const FrameInputs& in_;
  const Integrator& integrator_;
  Rule rule_;
  Frame& frame_;
};

// One dispatch per frame into the typed sweep: projection × allocator × compositing rule (the
// integrator is the caller's, one translation unit each).
template <SegmentIntegrator Integrator>
void sweep_frame(const FrameInputs& in, const Integrator& integrator, Frame& frame) {
  std::visit(
      [&](auto blocks_prototype, auto rule) {
        using Blocks = decltype(blocks_prototype);
        if (in.camera.orthographic())
          FrameSweep<true, Blocks, Integrator, decltype(rule)>(in, integrator, rule, frame).run();
        else
          FrameSweep<false, Blocks, Integrator, decltype(rule)>(in, integrator, rule, frame).run();
      },
      make_list_allocator(in.options.allocator), make_composite_rule(in.options.trigger));
}

}  // namespace zs
