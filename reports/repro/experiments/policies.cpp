#include "reports/repro/experiments/policies.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "reports/lib/frame_disturbance.hpp"
#include "reports/lib/measured_scaling.hpp"
#include "reports/lib/metrics.hpp"
#include "reports/lib/paper_figures.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_schema.hpp"
#include "zsweep/render/render_frame.hpp"

namespace zs::reports {

using nlohmann::json;

namespace {

std::string hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

json fastest_policy_rows(const json& rows) {
  std::map<std::string, json> best;
  for (const json& r : rows) {
    const std::string d = r["dataset"];
    if (!best.count(d) || r["time_s"].get<double>() < best[d]["time_s"].get<double>()) best[d] = r;
  }
  json out = json::array();
  for (auto& [d, r] : best) out.push_back(r);
  return out;
}

std::vector<Claim> policies_claims(const json& r) {
  std::vector<Claim> out;
  int rows = 0, differ = 0;
  for (const json& x : r["rows"]) ++rows, differ += !x["image_identical"].get<bool>();
  out.push_back(measured_claim("policies.images-identical", r["images_identical"].get<bool>(),
                               "within each tiling, every scheduler x allocator x thread count gives the 1-thread image bit for "
                               "bit (" + std::to_string(rows - differ) + " of " + std::to_string(rows) + " configurations)",
                               {{"configurations", rows}, {"differing", differ}}));
  // One runtime for all schedulers: at equal tiles they should cost alike; the spread per
  // (dataset, tiling, allocator) is the evidence.
  std::map<std::string, std::pair<double, double>> spread;  // key → (fastest, slowest)
  for (const json& x : r["rows"]) {
    const std::string key = x["dataset"].get<std::string>() + " " + x["tiling"].get<std::string>() + " " +
                            x["allocator"].get<std::string>();
    auto [it, fresh] = spread.try_emplace(key, x["time_s"].get<double>(), x["time_s"].get<double>());
    if (!fresh) it->second = {std::min(it->second.first, x["time_s"].get<double>()), std::max(it->second.second, x["time_s"].get<double>())};
  }
  double worst = 0;
  std::string worst_key;
  for (const auto& [key, fs] : spread)
    if (fs.first > 0 && fs.second / fs.first - 1 > worst) worst = fs.second / fs.first - 1, worst_key = key;
  if (spread.empty())
    out.push_back(unmeasured_claim("policies.schedulers-close", "no configuration was measured"));
  else
    out.push_back(measured_claim("policies.schedulers-close", worst <= 0.10,
                                 "on the one worker pool the three schedulers' measured frame times differ by at most " +
                                     fmt("%.1f", 100 * worst) + "% for the same dataset, tiling and allocator (widest: " +
                                     worst_key + ")",
                                 {{"widest_spread", worst}, {"widest", worst_key}}));
  return out;
}

ReproArtefact run_policies(ReproContext& ctx) {
  const ReproPlan& plan = ctx.plan;
  const int threads = static_cast<int>(std::min(plan.cores, 16u));
  const std::size_t combos = plan.policy_schedulers.size() * plan.policy_tilings.size() * plan.policy_allocators.size();
  ctx.progress.begin(
      "policies", "policy comparison (schedulers x tilings x allocators)",
      static_cast<int>(plan.policy_roles.size() * (plan.policy_tilings.size() + combos * plan.policy_repeats)));
  json rows = json::array();
  bool all_identical = true;
  std::string names;
  for (const std::string& role : plan.policy_roles) {
    const DatasetRole r = dataset_role(role, ctx.data.have_data());
    names += (names.empty() ? "" : ",") + r.spec;
    const LoadedDataset& d = ctx.data.get(role);
    const Camera cam = repro_camera(d, single_view_spec(plan.policy_size));
    for (const std::string& tiling : plan.policy_tilings) {
      // A 1-thread trace per tiling: every scheduler's makespan on more processors.
      ctx.progress.step(r.label + " " + size_text(plan.policy_size) + " " + tiling + " 1-thread trace");
      const Frame trace =
          ctx.gate.run([&] { return render_frame(d.scene, d.topo, cam, repro_options(tiling, SchedulerKind::Dynamic, 1)); });
      const std::uint64_t reference_hash = image_hash(trace.image);
      const FrameTiming t = frame_timing(trace);
      for (const std::string& sched_name : plan.policy_schedulers) {
        const SchedulerKind sched = parse_scheduler(sched_name);
        const SimResult sim = simulate_schedule(sched, t.tile_s, plan.policy_sim_processors, ctx.sim);
        for (const std::string& alloc : plan.policy_allocators) {
          RenderOptions o = repro_options(tiling, sched, threads);
          o.allocator = parse_allocator(alloc);
          std::vector<double> total, sweep, imbalance;
          bool identical = true;
          for (int rep = 0; rep < plan.policy_repeats; ++rep) {
            ctx.progress.step(r.label + " " + size_text(plan.policy_size) + " " + tiling + " " + sched_name + " " +
                              alloc + " p=" + std::to_string(threads));
            const Frame f = ctx.gate.run([&] { return render_frame(d.scene, d.topo, cam, o); }, OffCoreJudge{});
            total.push_back(f.stats.total_s);
            sweep.push_back(f.stats.sweep_s);
            imbalance.push_back(load_imbalance(f.stats.worker_busy_s));
            identical &= image_hash(f.image) == reference_hash;
          }
          all_identical &= identical;
          rows.push_back({{"dataset", r.spec},
                          {"label", r.label},
                          {"stand_in", r.stand_in},
                          {"size", plan.policy_size},
                          {"scheduler", sched_name},
                          {"tiling", tiling},
                          {"tiles", trace.tiles.size()},
                          {"allocator", alloc},
                          {"threads", threads},
                          {"time_s", median(total)},
                          {"sweep_s", median(sweep)},
                          {"imbalance", median(imbalance)},
                          {"image_identical", identical},
                          {"simulated_processors", plan.policy_sim_processors},
                          {"simulated_sweep_s", sim.makespan_s},
                          {"simulated_imbalance", sim.imbalance},
                          {"one_thread_sweep_s", trace.stats.sweep_s},
                          {"image_hash", hex(reference_hash)}});
        }
      }
    }
  }
  ctx.progress.end();

  json results = {{"figure", "policies"},
                  {"title", "Policy comparison: schedulers x tilings x allocators"},
                  {"rows", rows},
                  {"fastest", fastest_policy_rows(rows)},
                  {"images_identical", all_identical},
                  {"repeats", plan.policy_repeats}};
  results["claims"] = claims_json(policies_claims(results));
  ReproArtefact a = make_artefact("policies", "Policy comparison: schedulers x tilings x allocators", "plot_repro.py",
                                  make_report("policy-comparison", ctx.context,
                                              inputs_json(names, camera_json(single_view_spec(plan.policy_size)),
                                                          {{"threads", threads},
                                                           {"schedulers", plan.policy_schedulers},
                                                           {"tilings", plan.policy_tilings},
                                                           {"allocators", plan.policy_allocators},
                                                           {"culling", "bins"},
                                                           {"optics", RenderOptions{}.optics.name()}}),
                                              results));
  a.markdown =
      "# Policy comparison: schedulers x tilings x allocators\n\nFrame time in seconds (median of " +
      std::to_string(plan.policy_repeats) + ") on " + std::to_string(threads) + " threads at " +
      size_text(plan.policy_size) + ", view rot-y 30, rot-x 20; last column: the simulated sweep makespan on " +
      std::to_string(plan.policy_sim_processors) + " processors from a 1-thread trace (allocator-independent).\n\n";
  for (const std::string& role : plan.policy_roles) {
    const DatasetRole r = dataset_role(role, ctx.data.have_data());
    std::vector<std::string> header{"tiling", "scheduler"};
    for (const std::string& al : plan.policy_allocators) header.push_back(al);
    header.push_back("sim. p=" + std::to_string(plan.policy_sim_processors) + " sweep");
    std::vector<std::vector<std::string>> md;
    for (const std::string& tiling : plan.policy_tilings)
      for (const std::string& s : plan.policy_schedulers) {
        std::vector<std::string> row{tiling, s};
        double sim = 0;
        for (const std::string& al : plan.policy_allocators)
          for (const json& x : rows)
            if (x["dataset"] == r.spec && x["tiling"] == tiling && x["scheduler"] == s && x["allocator"] == al) {
              row.push_back(fmt("%.4f", x["time_s"].get<double>()) +
                            (x["image_identical"].get<bool>() ? "" : " (image differs!)"));
              sim = x["simulated_sweep_s"].get<double>();
            }
        row.push_back(fmt("%.4f", sim));
        md.push_back(std::move(row));
      }
    a.markdown += "## " + r.label + " (" + r.describe() + ")\n\n" + markdown_table(header, md) + "\n";
  }
  a.markdown += "Fastest: ";
  for (const json& f : results["fastest"])
    a.markdown += f["label"].get<std::string>() + " " + f["tiling"].get<std::string>() + " / " +
                  f["scheduler"].get<std::string>() + " / " + f["allocator"].get<std::string>() + " (" +
                  fmt("%.4f", f["time_s"].get<double>()) + " s); ";
  a.markdown += "\n\n" + claims_markdown(policies_claims(results));
  return a;
}


const Experiment& policies_experiment() {
  static const Experiment e{"policies", "every scheduler x tiling x allocator on Post and SPX2", {}, 25, 200,
                            [](ReproContext& ctx, const FinishedExperiments&) -> ExperimentOutput {
                              return {run_policies(ctx), {}};
                            },
                            policies_claims};
  return e;
}

}  // namespace zs::reports
