// A distributed frame predicted from one process's 1-thread frame: every rank's own view
// set-up and culling (replicated: the mesh is on every rank), the tiles scheduled across the
// ranks' workers by simulate_schedule with the network's counter costs, and the finished tiles'
// way to rank 0 — one message each as it completes, queued on rank 0's link, or one gather
// after the sweep. Ranks sharing a node share its cores: with more workers than cores each runs
// at the speed the trace measured for that many workers on this machine (a frame with as many
// threads), else at cores / workers of its speed (time slicing; the renderer's waits sleep
// rather than spin) times the measured co-run speed of two.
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
  // shared_speed[k - 2]: a worker's speed relative to alone while k workers share a node of
  // `cores` (k = 2, 3, ...): the 1-thread frame's summed tile times over a k-thread frame's, so
  // it holds the time slicing beyond the cores, what caches, memory bandwidth and a second vCPU
  // of one core cost, and the machine's drift between the two frames — a ratio above 1 is that
  // drift, kept: the k-thread frame is the nearer measurement of how the node runs k workers.
  std::vector<double> shared_speed;
  int cores = 0;  // of the machine the frames ran on (0: unknown)
};

// From a 1-thread frame and frames of the same view with more threads on the same machine
// (`cores`): a 2-thread frame fits the set-up's serial fraction (2·t₂/t₁ − 1, clamped to
// [0, 1]); each measures shared_speed for its thread count. Throws std::invalid_argument when
// `one_thread` is not a 1-thread frame, or another is not of 2 or more threads or repeats a count.
FrameTrace frame_trace(const Frame& one_thread, const std::vector<const Frame*>& shared = {}, int cores = 0);
// A worker's speed relative to alone with `workers` sharing a node of `cores`: the trace's measure
// where it has one for that many workers on a machine of as many cores, otherwise
// min(1, cores / workers) times the co-run speed of two (where measured; two or more workers).
double worker_speed(const FrameTrace& trace, int workers, int cores);
// Each tile's median cost over several 1-thread frames of one view (a shared machine is noisy),
// and each shared speed's median over the traces that measured it.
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
  double speed = 1;            // each worker's speed (worker_speed)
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
