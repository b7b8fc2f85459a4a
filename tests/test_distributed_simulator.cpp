// The scheduling simulator's network extension (distributed frames): the counter at rank 0
// with round trips and contention, work stealing across ranks, the network model's fit, and the
// frame prediction's set-up, oversubscription and tile transfer — each against a hand-worked case.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "reports/lib/distributed_prediction.hpp"
#include "reports/lib/network_model.hpp"
#include "reports/lib/report_context.hpp"
#include "reports/lib/report_schema.hpp"
#include "reports/lib/schedule_simulator.hpp"

using namespace zs;
using namespace zs::reports;

namespace {

SimParams ranks_of(int threads, double local, double remote, double service) {
  SimParams p;
  p.network.threads_per_rank = threads;
  p.network.counter_local_s = local;
  p.network.counter_remote_s = remote;
  p.network.counter_service_s = service;
  return p;
}

}  // namespace

TEST_CASE("fit_line and the network model recover a latency and a bandwidth", "[report][simulator]") {
  const LineFit f = fit_line({0, 1, 2, 3}, {1, 3, 5, 7});
  REQUIRE(f.intercept == Approx(1));
  REQUIRE(f.slope == Approx(2));
  REQUIRE(f.max_relative_residual == Approx(0).margin(1e-12));
  REQUIRE_THROWS_AS(fit_line({1, 1}, {2, 3}), std::invalid_argument);
  // Relative weighting: on a line it is the same line; off it, the small values count as much.
  const LineFit r = fit_line({0, 1, 2, 3}, {1, 3, 5, 7}, true);
  REQUIRE(r.intercept == Approx(1));
  REQUIRE(r.slope == Approx(2));
  const LineFit skew = fit_line({1, 1000, 2000}, {1e-6, 1.0, 2.5}, true);
  const LineFit plain = fit_line({1, 1000, 2000}, {1e-6, 1.0, 2.5});
  REQUIRE(std::abs(skew.intercept) < std::abs(plain.intercept));
  std::vector<MessageTiming> m;
  for (double bytes : {32.0, 4096.0, 65536.0, 1048576.0}) m.push_back({bytes, 2e-6 + bytes / 5e9});
  const NetworkModel n = fit_network_model(1e-7, 4e-7, 5e-8, m, "synthetic");
  REQUIRE(n.bandwidth_Bps == Approx(5e9));
  REQUIRE(n.latency_s == Approx(2e-6));
  REQUIRE(n.transfer_s(5e9) == Approx(1 + 2e-6));
  const NetworkModel back = network_model_from_json(network_model_json(n));
  REQUIRE(back.counter_remote_s == n.counter_remote_s);
  REQUIRE(back.bandwidth_Bps == n.bandwidth_Bps);
  REQUIRE_THROWS_AS(network_model_from_json(nlohmann::json{{"latency_s", 1}}), std::invalid_argument);
}

TEST_CASE("the distributed counter: rank 1's grabs pay the round trip, rank 0's do not", "[report][simulator]") {
  // 2 ranks of 1 thread, tiles of 1 s, a 0.2 s round trip from rank 1 (worked by hand):
  // p0 runs tiles 0 [0, 1] and 2 [1, 2]; p1 tiles 1 [0.2, 1.2] and 3 [1.4, 2.4]; p1's last,
  // failing grab returns at 2.6.
  const SimResult r = simulate_schedule(SchedulerKind::Dynamic, {1, 1, 1, 1}, 2, ranks_of(1, 0, 0.2, 0));
  REQUIRE(r.makespan_s == Approx(2.6));
  REQUIRE(r.tiles[1].processor == 1);
  REQUIRE(r.tiles[1].start_s == Approx(0.2));
  REQUIRE(r.tiles[3].start_s == Approx(1.4));
  REQUIRE(r.tiles[2].processor == 0);
  REQUIRE(r.counter_wait_s == 0);
}

TEST_CASE("the distributed counter: grabs asked at once queue at the counter", "[report][simulator]") {
  // 4 ranks, no round trip, the counter serving one grab a second: the first grabs are served
  // at 1, 2, 3, 4 (waits 0 + 1 + 2 + 3), the tiles of 10 s end at 11..14, the failing grabs
  // after them are served at once; the last returns at 15.
  const SimResult r = simulate_schedule(SchedulerKind::Dynamic, {10, 10, 10, 10}, 4, ranks_of(1, 0, 0, 1));
  REQUIRE(r.makespan_s == Approx(15));
  REQUIRE(r.counter_wait_s == Approx(6));
  for (int t = 0; t < 4; ++t) REQUIRE(r.tiles[t].start_s == Approx(t + 1));
}

TEST_CASE("the distributed counter without costs is the one-process dynamic rule", "[report][simulator]") {
  std::mt19937_64 rng(5);
  std::vector<double> cost(300);
  for (double& c : cost) c = std::uniform_real_distribution<double>(0.001, 0.02)(rng);
  for (int threads : {1, 2, 3}) {
    const SimResult plain = simulate_schedule(SchedulerKind::Dynamic, cost, 3 * threads);
    const SimResult ranks = simulate_schedule(SchedulerKind::Dynamic, cost, 3 * threads, ranks_of(threads, 0, 0, 0));
    REQUIRE(ranks.makespan_s == Approx(plain.makespan_s));
    for (std::size_t t = 0; t < cost.size(); ++t) REQUIRE(ranks.tiles[t].processor == plain.tiles[t].processor);
  }
  REQUIRE_THROWS_AS(simulate_schedule(SchedulerKind::Dynamic, cost, 5, ranks_of(2, 0, 0, 0)), std::invalid_argument);
}

TEST_CASE("work stealing across ranks: own range first, then half of a victim's", "[report][simulator]") {
  // Even: each rank sweeps its own half, and each worker's last look finds the other empty.
  const SimResult even = simulate_schedule(SchedulerKind::WorkStealing, std::vector<double>(8, 1.0), 2, ranks_of(1, 0, 0, 0));
  REQUIRE(even.makespan_s == Approx(4));
  REQUIRE(even.steals == 0);
  REQUIRE(even.failed_steals == 2);
  // Uneven: rank 0 holds tiles 0 (5 s) and 1, rank 1 tiles 2 and 3; rank 1 is idle at 2 and
  // steals tile 1 (the back half of [1, 2)).
  const SimResult uneven = simulate_schedule(SchedulerKind::WorkStealing, {5, 1, 1, 1}, 2, ranks_of(1, 0, 0, 0));
  REQUIRE(uneven.makespan_s == Approx(5));
  REQUIRE(uneven.tiles[1].processor == 1);
  REQUIRE(uneven.tiles[1].start_s == Approx(2));
  REQUIRE(uneven.steals == 1);
  REQUIRE(uneven.failed_steals == 2);
  // Any shape: every tile is run exactly once, within the work-conserving bounds' upper side.
  std::mt19937_64 rng(9);
  std::vector<double> cost(200);
  for (double& c : cost) c = std::uniform_real_distribution<double>(0.001, 0.03)(rng);
  const double work = std::accumulate(cost.begin(), cost.end(), 0.0);
  for (int ranks : {1, 2, 3, 5})
    for (int threads : {1, 2}) {
      const SimResult r = simulate_schedule(SchedulerKind::WorkStealing, cost, ranks * threads, ranks_of(threads, 0, 0, 0));
      double busy = 0;
      for (double b : r.busy_s) busy += b;
      REQUIRE(busy == Approx(work));
      for (const SimTile& t : r.tiles) REQUIRE(t.end_s > t.start_s);
      REQUIRE(r.makespan_s >= work / (ranks * threads) - 1e-12);
      REQUIRE(r.makespan_s <= work + 1e-12);
    }
}

TEST_CASE("a distributed frame prediction adds the set-up, shares cores and moves the tiles", "[report][simulator]") {
  FrameTrace trace;
  trace.tile_s = {1, 1, 1, 1};
  trace.tile_bytes = {1000, 1000, 1000, 1000};
  trace.setup_s = 0.5;
  trace.setup_serial_fraction = 1;
  NetworkModel net;
  net.latency_s = 0.01;
  net.bandwidth_Bps = 1000;  // a tile's message takes 1 s
  // One rank: set-up plus the tiles, nothing moves.
  const DistributedPrediction one = predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {1, 1, 1, 1}, net);
  REQUIRE(one.frame_s == Approx(4.5));
  REQUIRE(one.bytes_to_root == 0);
  // Two ranks on two nodes, gathered: rank 1's two tiles after the sweep, 0.01 + 2 s.
  const DistributedPrediction two = predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {2, 1, 1, 1}, net);
  REQUIRE(two.sweep_s == Approx(2));
  REQUIRE(two.bytes_to_root == 2000);
  REQUIRE(two.frame_s == Approx(0.5 + 2 + 2.01));
  // … sent as they finish: tile 1 leaves at 1 and is in at 2.01, tile 3 leaves at 2, in at 3.01.
  const DistributedPrediction sent = predict_distributed_frame(SchedulerKind::Static, TransferModel::Isend, trace, {2, 1, 1, 1}, net);
  REQUIRE(sent.frame_s == Approx(0.5 + 3.01));
  // Four ranks on one 2-core node: each runs at half speed, set-up included.
  const DistributedPrediction shared = predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {4, 1, 4, 2},
                                                                  NetworkModel{});
  REQUIRE(shared.speed == Approx(0.5));
  REQUIRE(shared.setup_s == Approx(1));
  REQUIRE(shared.sweep_s == Approx(2));
  // Workers that slow each other down when they share a node: the co-run speed of two applies to
  // two workers on one node, not to one rank per node.
  trace.shared_speed = {0.8};
  trace.cores = 2;
  const DistributedPrediction corun = predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {2, 1, 2, 2},
                                                                 NetworkModel{});
  REQUIRE(corun.speed == Approx(0.8));
  REQUIRE(corun.sweep_s == Approx(2 / 0.8));
  REQUIRE(corun.setup_s == Approx(0.5 / 0.8));
  const DistributedPrediction apart = predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {2, 1, 1, 2},
                                                                 NetworkModel{});
  REQUIRE(apart.speed == Approx(1));
  REQUIRE(apart.sweep_s == Approx(2));
  // Four on two cores, not measured: time slicing times the co-run speed of two; measured (a
  // 4-thread frame on a machine of as many cores), the measure; on other cores, not that one.
  REQUIRE(predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {4, 1, 4, 2}, NetworkModel{}).speed ==
          Approx(0.5 * 0.8));
  trace.shared_speed = {0.8, 0.6, 0.35};
  REQUIRE(predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {4, 1, 4, 2}, NetworkModel{}).speed ==
          Approx(0.35));
  REQUIRE(predict_distributed_frame(SchedulerKind::Static, TransferModel::Gather, trace, {4, 1, 4, 4}, NetworkModel{}).speed ==
          Approx(0.8));
  REQUIRE(worker_speed(trace, 3, 2) == Approx(0.6));
  REQUIRE(worker_speed(trace, 1, 2) == 1);
  REQUIRE(worker_speed(trace, 8, 2) == Approx(0.25 * 0.8));
}

TEST_CASE("a frame trace measures how fast workers sharing a node run from frames of more threads", "[report][simulator]") {
  auto frame = [](int threads, std::vector<double> seconds) {
    Frame f;
    f.stats.threads = threads;
    double at = 0;
    for (double s : seconds) {
      TileRecord r;
      r.start_s = at;
      r.end_s = at + s;
      at += s;
      f.tiles.push_back(r);
    }
    return f;
  };
  const Frame one = frame(1, {1, 2, 1});
  REQUIRE(frame_trace(one).shared_speed.empty());
  const Frame slower = frame(2, {1.25, 2.5, 1.25}), faster = frame(2, {0.5, 1, 0.5}), four = frame(4, {2, 4, 2});
  const FrameTrace t = frame_trace(one, {&slower, &four}, 2);
  REQUIRE(t.cores == 2);
  REQUIRE(t.shared_speed.size() == 3);
  REQUIRE(t.shared_speed[0] == Approx(0.8));
  REQUIRE(t.shared_speed[1] == 0);  // no 3-thread frame
  REQUIRE(t.shared_speed[2] == Approx(0.5));
  // Faster together is the machine's drift between the frames: kept, not capped.
  REQUIRE(frame_trace(one, {&faster}, 2).shared_speed[0] == Approx(2));
  REQUIRE_THROWS_AS(frame_trace(one, {&slower, &slower}, 2), std::invalid_argument);
  REQUIRE_THROWS_AS(frame_trace(one, {&one}, 2), std::invalid_argument);
  REQUIRE_THROWS_AS(frame_trace(slower), std::invalid_argument);
  // The median over traces of each measured speed, over those that measured it.
  const FrameTrace m = median_trace({t, frame_trace(one, {&faster}, 2), frame_trace(one, {&slower}, 2)});
  REQUIRE(m.shared_speed.size() == 3);
  REQUIRE(m.shared_speed[0] == Approx(0.8));
  REQUIRE(m.shared_speed[2] == Approx(0.5));
  REQUIRE_THROWS_AS(median_trace({t, frame_trace(one, {}, 4)}), std::invalid_argument);
}

TEST_CASE("the distributed records' kinds are known to the schema", "[report]") {
  for (const char* k : {"distributed-frame", "network-model", "distributed-check"}) {
    const auto& kinds = report_kinds();
    REQUIRE(std::find(kinds.begin(), kinds.end(), k) != kinds.end());
  }
  // A distributed-frame record missing its per-rank block is refused, naming the key.
  nlohmann::json results = {{"ranks", 2}, {"threads_per_rank", {1, 1}}, {"scheduler", "dynamic"}, {"transfer", "isend"},
                            {"mesh_from", "each"}, {"mesh_s", 0.1}, {"scene_setup_s", 0.2}, {"frame_s", 1.0},
                            {"frames", 1}, {"tiles", 256}, {"frame_s_all", {1.0}}, {"hosts", nlohmann::json::array()},
                            {"balance", {{"rank_imbalance", 0}, {"thread_imbalance", 0}, {"max_rank_thread_imbalance", 0},
                                         {"communication_s", 0}, {"communication_share", 0}, {"waiting_s", 0},
                                         {"waiting_share", 0}}}};
  const nlohmann::json report =
      make_report("distributed-frame", current_context("test"),
                  {{"dataset", "x"}, {"camera", nlohmann::json::object()}, {"options", nlohmann::json::object()}}, results);
  const std::vector<std::string> problems = validate_report(report);
  REQUIRE(problems.size() == 1);
  REQUIRE(problems[0] == "results.per_rank: missing (expected array)");
}

TEST_CASE("a distributed-check record claims its checks only when it made some", "[report]") {
  const nlohmann::json model = {{"latency_s", 1e-6}, {"bandwidth_bytes_per_s", 1e10}, {"counter_local_s", 1e-7},
                                {"counter_remote_s", 1e-7}, {"counter_service_s", 1e-7}, {"source", "test"}};
  const nlohmann::json check = {{"record", "r.json"}, {"ranks", 2}, {"threads", 1}, {"scheduler", "dynamic"},
                                {"transfer", "isend"}, {"measured_s", 1.0}, {"predicted_s", 1.1},
                                {"relative_error", 0.1}, {"measured_communication_share", 0.01}, {"others_cores", 0.0}};
  auto problems_with = [&](nlohmann::json checks, nlohmann::json within) {
    const nlohmann::json results = {
        {"model", model},
        {"trace", {{"tiles", 4}, {"frames", 1}, {"work_s", 1.0}, {"setup_s", 0.1}, {"setup_serial_fraction", 0.5},
                   {"one_thread_frame_s", 1.1}}},
        {"scheduler", "dynamic"}, {"transfer", "isend"}, {"checks", checks},
        {"checks_within_15_percent", within}, {"predictions", nlohmann::json::array()}};
    const nlohmann::json report = make_report("distributed-check", current_context("test"),
                                              {{"dataset", "x"}, {"camera", nlohmann::json::object()},
                                               {"options", nlohmann::json::object()}},
                                              results);
    std::vector<std::string> found;
    for (const std::string& p : validate_report(report))
      if (p.find("checks_within_15_percent") != std::string::npos) found.push_back(p);
    return found;
  };
  const nlohmann::json none = nlohmann::json::array(), one = nlohmann::json::array({check});
  REQUIRE(problems_with(none, nullptr).empty());
  REQUIRE(problems_with(one, true).empty());
  REQUIRE(problems_with(one, false).empty());
  const auto vacuous = problems_with(none, true);
  REQUIRE(vacuous.size() == 1);
  REQUIRE(vacuous[0] == "results.checks_within_15_percent: a boolean with no checks (null expected)");
  const auto unjudged = problems_with(one, nullptr);
  REQUIRE(unjudged.size() == 1);
  REQUIRE(unjudged[0] == "results.checks_within_15_percent: null with checks made");
}
