#include "reports/lib/distributed_prediction.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "reports/lib/metrics.hpp"

namespace zs::reports {

FrameTrace frame_trace(const Frame& one_thread, const std::vector<const Frame*>& shared, int cores) {
  if (one_thread.stats.threads != 1)
    throw std::invalid_argument("frame_trace: needs a 1-thread frame, got " + std::to_string(one_thread.stats.threads) + " threads");
  FrameTrace t;
  t.cores = cores;
  const std::vector<TileRecord> order = in_schedule_order(one_thread.tiles);
  t.tile_s = tile_seconds(order);
  for (const TileRecord& r : order) t.tile_bytes.push_back(32.0 + 16.0 * static_cast<double>(r.rect.area()));
  t.setup_s = one_thread.stats.setup_s + one_thread.stats.cull_s;
  const double alone = std::accumulate(t.tile_s.begin(), t.tile_s.end(), 0.0);
  for (const Frame* f : shared) {
    const int k = f->stats.threads;
    if (k < 2) throw std::invalid_argument("frame_trace: a shared frame needs 2 or more threads, got " + std::to_string(k));
    const std::size_t at = static_cast<std::size_t>(k - 2);
    if (t.shared_speed.size() <= at) t.shared_speed.resize(at + 1, 0.0);
    if (t.shared_speed[at] != 0) throw std::invalid_argument("frame_trace: two shared frames of " + std::to_string(k) + " threads");
    const std::vector<double> s = tile_seconds(f->tiles);
    const double together = std::accumulate(s.begin(), s.end(), 0.0);
    if (!(alone > 0 && together > 0)) throw std::invalid_argument("frame_trace: a frame without tile time");
    t.shared_speed[at] = alone / together;
    if (k == 2 && t.setup_s > 0) {
      const double t2 = f->stats.setup_s + f->stats.cull_s;
      t.setup_serial_fraction = std::clamp(2 * t2 / t.setup_s - 1, 0.0, 1.0);
    }
  }
  return t;
}

double worker_speed(const FrameTrace& trace, int workers, int cores) {
  if (workers < 2) return 1;
  const auto measured = [&](int k) {
    const std::size_t at = static_cast<std::size_t>(k - 2);
    return at < trace.shared_speed.size() ? trace.shared_speed[at] : 0.0;
  };
  if (cores == trace.cores && measured(workers) > 0) return measured(workers);
  const double corun = measured(2) > 0 ? measured(2) : 1.0;
  return std::min(1.0, static_cast<double>(cores) / workers) * corun;
}

FrameTrace median_trace(const std::vector<FrameTrace>& traces) {
  if (traces.empty()) throw std::invalid_argument("median_trace: no traces");
  FrameTrace m = traces.front();
  std::vector<double> setups, fractions;
  std::size_t speeds = 0;
  for (const FrameTrace& t : traces) {
    if (t.tile_s.size() != m.tile_s.size()) throw std::invalid_argument("median_trace: traces of different tilings");
    if (t.cores != m.cores) throw std::invalid_argument("median_trace: traces of machines with different cores");
    setups.push_back(t.setup_s);
    fractions.push_back(t.setup_serial_fraction);
    speeds = std::max(speeds, t.shared_speed.size());
  }
  for (std::size_t i = 0; i < m.tile_s.size(); ++i) {
    std::vector<double> v;
    for (const FrameTrace& t : traces) v.push_back(t.tile_s[i]);
    m.tile_s[i] = median(v);
  }
  m.shared_speed.assign(speeds, 0.0);
  for (std::size_t k = 0; k < speeds; ++k) {
    std::vector<double> v;
    for (const FrameTrace& t : traces)
      if (k < t.shared_speed.size() && t.shared_speed[k] > 0) v.push_back(t.shared_speed[k]);
    if (!v.empty()) m.shared_speed[k] = median(v);
  }
  m.setup_s = median(setups);
  m.setup_serial_fraction = median(fractions);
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
  p.speed = worker_speed(trace, per_node, shape.cores_per_node);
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
