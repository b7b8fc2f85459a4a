#include "reports/lib/distributed_prediction.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "reports/lib/metrics.hpp"

namespace zs::reports {

FrameTrace frame_trace(const Frame& one_thread, const Frame* two_threads) {
  if (one_thread.stats.threads != 1)
    throw std::invalid_argument("frame_trace: needs a 1-thread frame, got " + std::to_string(one_thread.stats.threads) + " threads");
  FrameTrace t;
  const std::vector<TileRecord> order = in_schedule_order(one_thread.tiles);
  t.tile_s = tile_seconds(order);
  for (const TileRecord& r : order) t.tile_bytes.push_back(32.0 + 16.0 * static_cast<double>(r.rect.area()));
  t.setup_s = one_thread.stats.setup_s + one_thread.stats.cull_s;
  if (two_threads && t.setup_s > 0) {
    const double t2 = two_threads->stats.setup_s + two_threads->stats.cull_s;
    t.setup_serial_fraction = std::clamp(2 * t2 / t.setup_s - 1, 0.0, 1.0);
  }
  if (two_threads) {
    const std::vector<double> shared = tile_seconds(two_threads->tiles);
    const double alone = std::accumulate(t.tile_s.begin(), t.tile_s.end(), 0.0);
    const double together = std::accumulate(shared.begin(), shared.end(), 0.0);
    if (alone > 0 && together > 0) t.corun_speed = std::min(1.0, alone / together);
  }
  return t;
}

FrameTrace median_trace(const std::vector<FrameTrace>& traces) {
  if (traces.empty()) throw std::invalid_argument("median_trace: no traces");
  FrameTrace m = traces.front();
  std::vector<double> setups, fractions, coruns;
  for (const FrameTrace& t : traces) {
    if (t.tile_s.size() != m.tile_s.size()) throw std::invalid_argument("median_trace: traces of different tilings");
    setups.push_back(t.setup_s);
    fractions.push_back(t.setup_serial_fraction);
    coruns.push_back(t.corun_speed);
  }
  for (std::size_t i = 0; i < m.tile_s.size(); ++i) {
    std::vector<double> v;
    for (const FrameTrace& t : traces) v.push_back(t.tile_s[i]);
    m.tile_s[i] = median(v);
  }
  m.setup_s = median(setups);
  m.setup_serial_fraction = median(fractions);
  m.corun_speed = median(coruns);
  return m;
}

DistributedPrediction predict_distributed_frame(SchedulerKind rule, TransferModel transfer, const FrameTrace& trace,
                                                const DistributedShape& shape, const NetworkModel& network,
                                                std::uint64_t seed) {
  if (shape.ranks < 1 || shape.threads < 1 || shape.ranks_per_node < 1 || shape.cores_per_node < 1)
    throw std::invalid_argument("predict_distributed_frame: ranks, threads, ranks per node and cores per node must be >= 1");
  if (trace.tile_bytes.size() != trace.tile_s.size())
    throw std::invalid_argument("predict_distributed_frame: the trace has " + std::to_string(trace.tile_s.size()) +
                                " tile costs and " + std::to_string(trace.tile_bytes.size()) + " tile sizes");
  DistributedPrediction p;
  p.ranks = shape.ranks;
  p.threads = shape.threads;
  const int per_node = std::min(shape.ranks, shape.ranks_per_node) * shape.threads;
  p.speed = std::min(1.0, static_cast<double>(shape.cores_per_node) / per_node) * (per_node >= 2 ? trace.corun_speed : 1.0);
  const double f = trace.setup_serial_fraction;
  p.setup_s = trace.setup_s * (f + (1 - f) / shape.threads) / p.speed;

  SimParams params;
  params.seed = seed;
  params.speed.assign(static_cast<std::size_t>(shape.ranks) * shape.threads, p.speed);
  params.network.threads_per_rank = shape.threads;
  params.network.counter_local_s = network.counter_local_s;
  params.network.counter_remote_s = network.counter_remote_s;
  params.network.counter_service_s = network.counter_service_s;
  p.sweep = simulate_schedule(rule, trace.tile_s, shape.ranks * shape.threads, params);
  p.sweep_s = p.sweep.makespan_s;
  p.counter_wait_s = p.sweep.counter_wait_s;

  // Tiles of ranks other than 0 to rank 0, in the order they finish.
  std::vector<std::size_t> order(trace.tile_s.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.sweep.tiles[a].end_s < p.sweep.tiles[b].end_s; });
  p.rank_busy_s.assign(shape.ranks, 0.0);
  for (int w = 0; w < shape.ranks * shape.threads; ++w) p.rank_busy_s[w / shape.threads] += p.sweep.busy_s[w];
  p.rank_imbalance = load_imbalance(p.rank_busy_s);
  double done = p.sweep_s;
  if (transfer == TransferModel::Isend) {
    double link_free = 0;
    for (std::size_t t : order) {
      if (p.sweep.tiles[t].processor < shape.threads) continue;  // rank 0's own
      const double leaves = p.sweep.tiles[t].end_s;
      link_free = std::max(leaves + network.latency_s, link_free) + trace.tile_bytes[t] / network.bandwidth_Bps;
      p.bytes_to_root += trace.tile_bytes[t];
    }
    done = std::max(done, link_free);
  } else if (shape.ranks > 1) {
    for (std::size_t t = 0; t < trace.tile_s.size(); ++t)
      if (p.sweep.tiles[t].processor >= shape.threads) p.bytes_to_root += trace.tile_bytes[t];
    done += network.latency_s + p.bytes_to_root / network.bandwidth_Bps;
  }
  p.transfer_tail_s = done - p.sweep_s;
  p.frame_s = p.setup_s + done;
  return p;
}

}  // namespace zs::reports
