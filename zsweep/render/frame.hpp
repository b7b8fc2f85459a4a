// Frame: one rendered view — the image, one record per tile (where, who, when, how much)
// and the frame totals. Collected per worker during the sweep and merged after it.
#pragma once

#include <cstdint>
#include <vector>

#include "zsweep/image/image.hpp"
#include "zsweep/optics/optics_choice.hpp"
#include "zsweep/raster/pixel_rect.hpp"
#include "zsweep/sweep/sweep_counts.hpp"

namespace zs {

struct TileRecord {
  PixelRect rect;
  int worker = 0;
  double start_s = 0, end_s = 0;  // from the start of the sweep phase
  double cpu_s = 0;               // the worker thread's CPU time in the tile (not descheduled time)
  double composite_s = 0;         // inside compositing passes
  std::uint64_t candidate_faces = 0;  // after culling
  SweepCounts counts;
  // How far this tile raised its worker's peak list bytes. A worker's peak is a maximum over
  // its tiles, so a tile alone cannot say it; the rises of a frame's tiles sum to exactly
  // FrameStats::peak_list_bytes, which is what per-tile counters need to add up to the frame.
  std::uint64_t peak_list_bytes_added = 0;
};

struct FrameStats {
  double setup_s = 0;      // everything before culling: optics, empty space, view set-up
  double empty_space_s = 0;  // inside setup_s: finding invisible cells (a Renderer's first frame only)
  double view_setup_s = 0;   // inside setup_s: vertices and faces to screen
  double cull_s = 0;       // binning / octree queries done before the sweep
  double sweep_s = 0;      // the scheduled tile sweeps, wall clock
  double composite_s = 0;  // summed over tiles (inside sweep_s)
  double total_s = 0;
  SweepCounts counts;              // summed over tiles; peak_list_length is the max
  std::size_t peak_live_entries = 0;  // summed over workers' peaks
  std::size_t peak_list_bytes = 0;
  std::size_t empty_faces = 0;     // zero snapped area or off screen
  std::size_t cells_skipped = 0;   // empty space: invisible under the transfer function
  std::size_t cells_merged = 0;    // uniform-emission regions: cells whose shared faces are skipped
  std::size_t faces_skipped = 0;   // no visible side (empty space, inside a region): never set up or projected
  OpticsChoice optics;             // the integrator that ran and what its transfer function became
  std::vector<double> worker_busy_s;
  int threads = 1;
};

struct Frame {
  Image image;
  FrameStats stats;
  std::vector<TileRecord> tiles;
};

// Ma's load imbalance 1 − t_avg / t_max over per-worker busy times (0 when perfectly even).
double load_imbalance(const std::vector<double>& busy);

}  // namespace zs
