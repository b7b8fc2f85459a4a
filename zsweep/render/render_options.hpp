// RenderOptions: every run-time choice of a sweep render, by family, as names and small specs
// (each family's parser's error lists the valid names); the policies themselves are in
// zsweep/policy/ and zsweep/optics/any_integrator.hpp, which report code need not include.
#pragma once

#include <string>

#include "zsweep/optics/optics_spec.hpp"
#include "zsweep/policy/allocator_kind.hpp"
#include "zsweep/policy/composite_trigger.hpp"
#include "zsweep/policy/culling_kind.hpp"
#include "zsweep/policy/scheduler_kind.hpp"
#include "zsweep/policy/tile_cost.hpp"
#include "zsweep/policy/tile_source.hpp"
#include "zsweep/policy/tiling_spec.hpp"

namespace zs {

struct TileRecord;

// Called once per tile on the worker that sweeps it, outside every per-pixel loop: how
// per-thread hardware counters (counters/, which the core must not depend on) see the tiles.
struct TileObserver {
  void (*begin_tile)(void* context, int worker) = nullptr;
  void (*end_tile)(void* context, int worker, const TileRecord& record) = nullptr;
  void* context = nullptr;
};

enum class Algorithm { Original, Tiled };

Algorithm parse_algorithm(const std::string& name);  // "original", "tiled"
std::string algorithm_name(Algorithm);

struct RenderOptions {
  Algorithm algorithm = Algorithm::Tiled;
  Culling culling = Culling::Bins;
  TilingSpec tiling;  // ignored by `original`, which sweeps the whole screen
  TileCost tile_cost;  // the adaptive tiling's cost model
  SchedulerKind scheduler = SchedulerKind::Dynamic;
  int threads = 1;
  AllocatorKind allocator = AllocatorKind::Pool;
  CompositeTrigger trigger;
  OpticsSpec optics;
  // Early ray termination: stop once accumulated opacity ≥ 1 − ε (ε = 0: never).
  double early_termination = 0;
  // Empty-space skipping: cells the transfer function makes invisible are not rendered, their
  // faces not projected, and the faces shared by cells of one constant-emission, non-absorbing
  // piece are not projected either (empty_space.hpp); false renders every face (the same image
  // up to float rounding: of scalars within a cell of an invisible range's end, of summed lengths).
  bool skip_empty_space = true;
  const TileObserver* tile_observer = nullptr;
  // Tiled frames only: who sweeps which tile when a frame is split across processes (the MPI
  // layer's counter, distributed/); replaces `scheduler`. Null: this process sweeps every tile.
  const TileSource* tile_source = nullptr;
};

}  // namespace zs
