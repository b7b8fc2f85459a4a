// `zsweep-mpi predict`: the scheduling simulator with a network model (reports/lib/
// distributed_prediction.hpp) fed with this machine's 1-thread frames of a view — Table 1-style
// predictions for many ranks, and, given measured distributed-frame records of the same view,
// the prediction against each of them. Runs in one process, without mpirun.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/common/render_option_args.hpp"
#include "cli/common/scene_args.hpp"
#include "cli/zsweep_mpi/commands.hpp"
#include "reports/lib/distributed_prediction.hpp"
#include "reports/lib/frame_json.hpp"
#include "reports/lib/machine_load.hpp"
#include "reports/lib/metrics.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_context.hpp"
#include "reports/lib/report_schema.hpp"
#include "zsweep/core/worker_pool.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/render/render_frame.hpp"

namespace zs::cli {

using nlohmann::json;

namespace {

json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
}

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, by);)
    if (!item.empty()) out.push_back(item);
  return out;
}

reports::TransferModel transfer_model(const std::string& name) {
  if (name == "isend") return reports::TransferModel::Isend;
  if (name == "gather") return reports::TransferModel::Gather;
  throw UsageError("zsweep-mpi predict: --transfer must be isend or gather, got '" + name + "'");
}

json prediction_json(const reports::DistributedPrediction& p, const reports::DistributedShape& shape, double t1_s) {
  const double s = reports::speedup(t1_s, p.frame_s);
  return {{"ranks", p.ranks},
          {"threads", p.threads},
          {"ranks_per_node", shape.ranks_per_node},
          {"cores_per_node", shape.cores_per_node},
          {"frame_s", p.frame_s},
          {"setup_s", p.setup_s},
          {"sweep_s", p.sweep_s},
          {"transfer_tail_s", p.transfer_tail_s},
          {"counter_wait_s", p.counter_wait_s},
          {"bytes_to_root", p.bytes_to_root},
          {"worker_speed", p.speed},
          {"rank_imbalance", p.rank_imbalance},
          {"speedup", s},
          {"efficiency", s / (static_cast<double>(p.ranks) * p.threads)}};
}

// As much of a Frame as a trace needs, from a frame record written with `zsweep render --stats`
// of the view predicted here (dataset, camera, tiling): the thread count, set-up and culling
// times, and the tile records; `cores`: the machine's.
Frame frame_from_record(const std::string& path, const SceneSetup& view, const std::string& tiling, int& cores) {
  const json rec = read_json_file(path);
  if (rec.value("kind", "") != "frame") throw std::runtime_error(path + ": not a frame record");
  const json& inputs = rec.at("inputs");
  if (inputs.value("dataset", "") != view.dataset->name || inputs.at("camera") != view.camera_json())
    throw std::runtime_error(path + ": a frame of another view (dataset " + inputs.value("dataset", "") + ", camera " +
                             inputs.at("camera").dump() + ")");
  const std::string theirs = inputs.at("options").value("tiling", "");
  if (theirs != tiling) throw std::runtime_error(path + ": rendered with tiling " + theirs + ", the view here has " + tiling);
  cores = rec.at("context").at("machine").at("cores").get<int>();
  const json& r = rec.at("results");
  if (!r.contains("tiles")) throw std::runtime_error(path + ": no per-tile records (render it with --stats FILE)");
  Frame f;
  f.stats.threads = r.at("totals").at("threads").get<int>();
  f.stats.setup_s = r.at("totals").at("setup_s").get<double>();
  f.stats.cull_s = r.at("totals").at("cull_s").get<double>();
  f.tiles = reports::tiles_from_json(r.at("tiles"));
  return f;
}

}  // namespace

int cmd_mpi_predict(int argc, char** argv) {
  Args args("predict",
            "Predict distributed frames of one view with the scheduling simulator and a fitted network model: "
            "1-thread frames of the view are rendered here for the tile costs. --measured sets each prediction "
            "beside a measured distributed-frame record of the same view.",
            "zsweep-mpi");
  declare_scene_args(args);
  declare_render_option_args(args, "the rule across ranks: static|dynamic|work-stealing");
  args.option("network", "FILE", "the network-model record (zsweep-mpi calibrate --out)")
      .option("ranks", "LIST", "rank counts to predict, comma-separated", "16,32,64,128,256,512,1024")
      .option("ranks-per-node", "N", "predictions: consecutive ranks sharing a node", "1")
      .option("cores-per-node", "N", "predictions: the cores a node's ranks share (default: --threads)")
      .option("transfer", "HOW", "predictions: isend|gather", "isend")
      .option("measured", "FILES", "distributed-frame records (zsweep-mpi render --record) to check, comma-separated")
      .option("trace-frames", "N", "1-thread frames for the tile costs (each tile's median)", "3")
      .option("trace-records", "FILES",
              "instead of rendering the trace here: frame records of the view (zsweep render --stats FILE), "
              "comma-separated; each 1-thread frame starts a trace, and the frames of k >= 2 threads after it "
              "measure how k workers share a node of this machine (e.g. 1,2,3,4 threads taken between the "
              "measured runs)")
      .option("out", "FILE", "write the distributed-check record");
  if (!args.parse(argc, argv)) return 0;
  if (!args.has("network")) throw UsageError("zsweep-mpi predict: --network FILE is required (zsweep-mpi calibrate --out FILE)");
  RenderOptions o = render_options_from_args(args);
  const reports::TransferModel transfer = transfer_model(args.str("transfer"));
  std::vector<int> ranks;
  for (const std::string& r : split(args.str("ranks"), ',')) {
    const int v = std::atoi(r.c_str());
    if (v < 1) throw UsageError("zsweep-mpi predict: --ranks must list positive integers, got '" + r + "'");
    ranks.push_back(v);
  }
  const int per_node = static_cast<int>(args.integer("ranks-per-node", 1, 1 << 20));
  const int cores = args.has("cores-per-node") ? static_cast<int>(args.integer("cores-per-node", 1, 1 << 20)) : o.threads;
  const int trace_frames = static_cast<int>(args.integer("trace-frames", 1, 100));
  std::string command = "zsweep-mpi predict";
  for (int i = 0; i < argc; ++i) command += std::string(" ") + argv[i];

  const json network_record = read_json_file(args.str("network"));
  if (network_record.value("kind", "") != "network-model")
    throw std::runtime_error(args.str("network") + ": not a network-model record");
  const reports::NetworkModel network = reports::network_model_from_json(network_record.at("results").at("model"));

  const ConcurrencyScope concurrency(std::max(2, o.threads));
  const SceneSetup s = load_scene(args);
  // The tile costs: 1-thread frames (each tile's median), and frames of more threads for how much
  // the set-up speeds up with threads and how fast k workers sharing a node run.
  std::vector<reports::FrameTrace> traces;
  const reports::LoadSnapshot before = reports::load_snapshot();
  if (args.has("trace-records")) {
    std::vector<Frame> frames;
    const std::vector<std::string> paths = split(args.str("trace-records"), ',');
    std::vector<int> cores_of(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i) frames.push_back(frame_from_record(paths[i], s, o.tiling.name(), cores_of[i]));
    for (std::size_t i = 0; i < frames.size();) {
      if (frames[i].stats.threads != 1)
        throw UsageError("zsweep-mpi predict: --trace-records: " + paths[i] + " is a " +
                         std::to_string(frames[i].stats.threads) + "-thread frame where a trace starts (a 1-thread frame)");
      std::vector<const Frame*> shared;
      std::size_t j = i + 1;
      for (; j < frames.size() && frames[j].stats.threads != 1; ++j) {
        if (cores_of[j] != cores_of[i]) throw std::runtime_error(paths[j] + ": of a machine with other cores than " + paths[i]);
        shared.push_back(&frames[j]);
      }
      traces.push_back(reports::frame_trace(frames[i], shared, cores_of[i]));
      i = j;
    }
  } else {
    const MeshTopology topo = build_topology(s.dataset->mesh);
    RenderOptions two = o;
    two.threads = 2;
    const Frame two_frame = render_frame(s.scene, topo, s.camera, two);
    for (int i = 0; i < trace_frames; ++i) {
      RenderOptions one = o;
      one.threads = 1;
      const Frame f = render_frame(s.scene, topo, s.camera, one);
      traces.push_back(reports::frame_trace(f, {&two_frame}, static_cast<int>(std::thread::hardware_concurrency())));
    }
  }
  const reports::LoadSnapshot after = reports::load_snapshot();
  const reports::FrameTrace trace = reports::median_trace(traces);
  double work = 0;
  for (double c : trace.tile_s) work += c;
  const double t1 = trace.setup_s + work;

  json checks = json::array();
  bool all_within = true;
  if (args.has("measured"))
    for (const std::string& path : split(args.str("measured"), ',')) {
      const json rec = read_json_file(path);
      if (rec.value("kind", "") != "distributed-frame") throw std::runtime_error(path + ": not a distributed-frame record");
      const json& r = rec.at("results");
      const std::string tiling = rec.at("inputs").at("options").value("tiling", "");
      if (tiling != o.tiling.name())
        throw std::runtime_error(path + ": measured with tiling " + tiling + ", the trace has " + o.tiling.name());
      reports::DistributedShape shape;
      shape.ranks = r.at("ranks").get<int>();
      shape.threads = r.at("threads_per_rank").at(0).get<int>();
      shape.ranks_per_node = r.at("hosts").at(0).at("ranks").get<int>();
      shape.cores_per_node = rec.at("context").at("machine").at("cores").get<int>();
      const SchedulerKind rule = parse_scheduler(r.at("scheduler").get<std::string>());
      const reports::DistributedPrediction p =
          reports::predict_distributed_frame(rule, transfer_model(r.at("transfer").get<std::string>()), trace, shape, network);
      const double measured = r.at("frame_s").get<double>();
      const double error = (p.frame_s - measured) / measured;
      all_within &= std::abs(error) <= 0.15;
      checks.push_back({{"record", path},
                        {"ranks", shape.ranks},
                        {"threads", shape.threads},
                        {"scheduler", scheduler_name(rule)},
                        {"transfer", r.at("transfer")},
                        {"measured_s", measured},
                        {"predicted_s", p.frame_s},
                        {"relative_error", error},
                        {"predicted_setup_s", p.setup_s},
                        {"predicted_sweep_s", p.sweep_s},
                        {"predicted_transfer_tail_s", p.transfer_tail_s},
                        {"measured_communication_share", r.at("balance").at("communication_share")},
                        {"others_cores", r.at("hosts").at(0).at("others_cores")}});
    }
  json predictions = json::array();
  for (int n : ranks) {
    reports::DistributedShape shape{n, o.threads, per_node, cores};
    predictions.push_back(prediction_json(
        reports::predict_distributed_frame(o.scheduler, transfer, trace, shape, network), shape, t1));
  }
  json results = {{"model", reports::network_model_json(network)},
                  {"trace",
                   {{"tiles", trace.tile_s.size()},
                    {"work_s", work},
                    {"setup_s", trace.setup_s},
                    {"setup_serial_fraction", trace.setup_serial_fraction},
                    {"shared_speed", trace.shared_speed},
                    {"cores", trace.cores},
                    {"one_thread_frame_s", t1},
                    {"frames", traces.size()},
                    {"records", args.has("trace-records") ? json(split(args.str("trace-records"), ',')) : json()}}},
                  {"scheduler", scheduler_name(o.scheduler)},
                  {"transfer", args.str("transfer")},
                  {"checks", checks},
                  {"checks_within_15_percent", checks.empty() ? json(nullptr) : json(all_within)},  // null: nothing checked
                  {"predictions", predictions}};
  std::printf("%s\n", results.dump(2).c_str());
  if (args.has("out")) {
    reports::ReportContext context = reports::current_context(command);
    context.load = {{"before", nullptr},
                    {"during", reports::machine_load_json(reports::machine_load(before, after), std::thread::hardware_concurrency())}};
    json inputs = reports::inputs_json(s.dataset->name, s.camera_json(), reports::options_json(o));
    reports::write_report(args.str("out"), reports::make_report("distributed-check", context, inputs, results));
  }
  return 0;
}

}  // namespace zs::cli
