// A distributed frame predicted from one process's 1-thread frame: every rank's own view
// set-up and culling (replicated: the mesh is on every rank), the tiles scheduled across the
// ranks' workers by simulate_schedule with the network's counter costs, and the finished tiles'
// way to rank 0 — one message each as it completes, queued on rank 0's link, or one gather
// after the sweep. Ranks sharing a node share its cores: with more workers than cores each runs
// at cores / workers of its speed (time slicing; the renderer's waits sleep rather than spin),
// and with two or more workers on a node each runs at the trace's co-run speed besides.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reports/lib/network_model.hpp"
#include "reports/lib/schedule_simulator.hpp"
#include "zsweep/render/frame.hpp"

namespace zs::reports {

enum class TransferModel { Isend, Gather };

// What the prediction needs of a 1-thread frame.
struct FrameTrace {
  std::vector<double> tile_s;      // tile costs in schedule order
  std::vector<double> tile_bytes;  // each tile's message: a 32-byte header and 16 bytes a pixel
  double setup_s = 0;              // view set-up and culling on one thread
  // Amdahl's serial fraction of set-up and culling (1: they do not speed up with threads).
  double setup_serial_fraction = 1;
  // A worker's speed while another shares its node (caches, memory bandwidth, a second vCPU of
  // one core), relative to alone: the 1-thread frame's summed tile times over the 2-thread
  // frame's; at most 1.
  double corun_speed = 1;
};

// From a 1-thread frame; with a 2-thread frame of the same view, the set-up's serial fraction
// is fitted (2·t₂/t₁ − 1, clamped to [0, 1]) and the co-run speed measured. Throws
// std::invalid_argument when `one_thread` is not a 1-thread frame.
FrameTrace frame_trace(const Frame& one_thread, const Frame* two_threads = nullptr);
// Each tile's median cost over several 1-thread frames of one view (a shared machine is noisy).
FrameTrace median_trace(const std::vector<FrameTrace>& traces);

struct DistributedShape {
  int ranks = 1;
  int threads = 1;          // per rank
  int ranks_per_node = 1;   // consecutive ranks share a node
  int cores_per_node = 1;   // the cores they share
};

struct DistributedPrediction {
  int ranks = 1, threads = 1;
  double frame_s = 0;        // from the starting barrier to the whole image at rank 0
  double setup_s = 0;        // each rank's set-up and culling
  double sweep_s = 0;        // the tile sweeps' makespan (grabs and the counter's queue included)
  double transfer_tail_s = 0;  // after the sweep: the last tiles reaching rank 0 (or the gather)
  double counter_wait_s = 0;   // Σ over grabs of the time queued at the counter
  double bytes_to_root = 0;
  double speed = 1;            // each worker's speed: its share of a core times the co-run speed
  std::vector<double> rank_busy_s;
  double rank_imbalance = 0;
  SimResult sweep;
};

// Throws std::invalid_argument for a shape with ranks, threads, ranks_per_node or
// cores_per_node below 1, or a trace whose tile_bytes do not match tile_s.
DistributedPrediction predict_distributed_frame(SchedulerKind rule, TransferModel transfer, const FrameTrace& trace,
                                                const DistributedShape& shape, const NetworkModel& network,
                                                std::uint64_t seed = 1);

}  // namespace zs::reports
