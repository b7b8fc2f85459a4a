// `zsweep repro`'s logic: the plan and quick-mode selection, stand-in datasets, measure-then-
// simulate series on hand-made traces (equal tiles, one giant tile, p above the tile count,
// averaging over views, Amdahl's fit and contention), the 1:8 counting rule against a real
// subdivision, the paper's numbers, the ETA, machine load, and every experiment's report
// validating against the schema on tiny generated scenes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <memory>

#include "datasets/registry.hpp"
#include "reports/lib/dataset_sizes.hpp"
#include "reports/lib/machine_load.hpp"
#include "reports/lib/measured_scaling.hpp"
#include "reports/lib/paper_figures.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_schema.hpp"
#include "reports/repro/catalog.hpp"
#include "reports/repro/experiments/fig3.hpp"
#include "reports/repro/experiments/figs45.hpp"
#include "reports/repro/experiments/optics.hpp"
#include "reports/repro/experiments/policies.hpp"
#include "reports/repro/experiments/simcheck.hpp"
#include "reports/repro/experiments/table1.hpp"
#include "reports/repro/experiments/table2.hpp"
#include "reports/repro/plan.hpp"
#include "reports/repro/series.hpp"
#include "reports/repro/summary.hpp"
#include "zsweep/mesh/subdivide.hpp"

using namespace zs;
using namespace zs::reports;
using nlohmann::json;

namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// A 1-thread timing with the given tile costs and non-sweep time.
FrameTiming one_thread(std::vector<double> tiles, double non_sweep = 0) {
  FrameTiming t;
  t.tile_s = std::move(tiles);
  for (double c : t.tile_s) t.sweep_s += c;
  t.total_s = t.sweep_s + non_sweep;
  t.busy_s = {t.sweep_s};
  return t;
}

FrameTiming measured(int threads, double sweep, double non_sweep, std::vector<double> busy) {
  FrameTiming t;
  t.threads = threads;
  t.sweep_s = sweep;
  t.total_s = sweep + non_sweep;
  t.busy_s = std::move(busy);
  return t;
}

const SeriesPoint& at(const ScalingSeries& s, int p) {
  for (const SeriesPoint& pt : s.points)
    if (pt.processors == p) return pt;
  FAIL("no point at p = " << p);
  return s.points.front();
}

void require_valid(const json& report) {
  const std::vector<std::string> problems = validate_report(report);
  for (const std::string& p : problems) UNSCOPED_INFO(p);
  REQUIRE(problems.empty());
}

// A context for running experiments on tiny generated scenes, progress to /dev/null.
struct TinyRun {
  ReproPlan plan;
  DatasetCache data{false};
  std::FILE* null_out = std::fopen("/dev/null", "w");
  std::unique_ptr<ReproProgress> progress;
  // Never waits: the tests check what the experiments compute, not the machine's quiet.
  TimingGate gate{GateOptions{1e9, 0, 0, 0, 1e9}, 2};
  std::unique_ptr<ReproContext> ctx;

  TinyRun() {
    plan = make_repro_plan(ReproMode::Quick, false, 2);
    plan.table1_roles = {"spx"};
    plan.table1_sizes = {32};
    plan.table1_processors = {1, 2, 4};
    plan.views = 2;
    plan.tile_pixels = 8;
    plan.fig4_role = "spx";
    plan.fig4_size = 32;
    plan.fig4_tiling = "4x4";
    plan.fig4_processors = {1, 2, 3, 8};
    plan.fig5_tilings = {"2x2", "adaptive"};
    plan.fig5_processors = {1, 2, 16};
    plan.fig3_time_size = 32;
    plan.fig3_runs = {"original", "1x1", "4x4"};
    plan.fig3_repeat = 1;
    plan.fig3_simulate = false;
    plan.policy_roles = {"spx"};
    plan.policy_size = 32;
    plan.policy_schedulers = {"static", "work-stealing"};
    plan.policy_tilings = {"4x4"};
    plan.policy_allocators = {"heap", "arena"};
    plan.table2_roles = {"spx", "spx1", "spx2"};
    plan.table2_loaded = {"spx", "spx1"};
    progress = std::make_unique<ReproProgress>(plan.experiments, plan.estimate_s, null_out);
    ctx = std::make_unique<ReproContext>(ReproContext{plan, data, *progress, gate, current_context("zsweep_tests"), {}, ""});
  }
  ~TinyRun() { std::fclose(null_out); }
};

}  // namespace

TEST_CASE("repro plan: full mode is the paper's configuration", "[repro]") {
  const ReproPlan p = make_repro_plan(ReproMode::Full, true, 2);
  REQUIRE(p.experiments == repro_experiment_ids());
  REQUIRE(p.table1_roles == std::vector<std::string>{"spx", "spx1", "spx2", "spx3"});
  REQUIRE(p.table1_sizes == std::vector<int>{512, 1024, 2048});
  REQUIRE(p.table1_processors == std::vector<int>{1, 2, 4, 8, 16});
  REQUIRE(p.views == 10);
  REQUIRE(p.table2_loaded == p.table2_roles);
  REQUIRE(p.fig4_size == 512);
  REQUIRE(p.fig4_tiling == "16x16");
  REQUIRE(p.fig4_processors.front() == 1);
  REQUIRE(p.fig4_processors.back() == 16);
  REQUIRE(p.fig5_tilings == std::vector<std::string>{"8x8", "16x16", "32x32", "adaptive"});
  REQUIRE(p.fig5_processors.back() == 64);
  REQUIRE(p.policy_roles == std::vector<std::string>{"post", "spx2"});
  REQUIRE(p.estimate_s.size() == p.experiments.size());
}

TEST_CASE("repro plan: quick mode keeps every artefact and shrinks the work", "[repro]") {
  const ReproPlan q = make_repro_plan(ReproMode::Quick, true, 2);
  const ReproPlan f = make_repro_plan(ReproMode::Full, true, 2);
  REQUIRE(q.experiments == f.experiments);
  REQUIRE_FALSE(contains(q.table1_roles, "spx3"));
  REQUIRE_FALSE(contains(q.table2_loaded, "spx3"));
  REQUIRE(contains(q.table2_roles, "spx3"));  // still in Table 2, by the counting rule
  REQUIRE(q.views < f.views);
  REQUIRE(q.table1_sizes.back() < f.table1_sizes.back());
  REQUIRE(q.fig3_sim_size < f.fig3_sim_size);
  // Fig. 3's TLB column: the L2 column's renders, smaller in quick mode, the R12000 the headline.
  REQUIRE(q.fig3_tlb_size == q.fig3_sim_size);
  REQUIRE(f.fig3_tlb_size == f.fig3_sim_size);
  REQUIRE(q.fig3_tlb_runs == q.fig3_sim_runs);
  REQUIRE(f.fig3_tlb_geometries.front() == "r12000");
  REQUIRE(q.fig3_sim_runs.size() < f.fig3_sim_runs.size());
  // The same tile count per side at the largest size in both modes.
  REQUIRE(tiling_for_size(q.table1_sizes.back(), q.tile_pixels) ==
          tiling_for_size(f.table1_sizes.back(), f.tile_pixels));
  double qs = 0, fs = 0;
  for (double s : q.estimate_s) qs += s;
  for (double s : f.estimate_s) fs += s;
  REQUIRE(qs < 300);   // the 5-minute bound for --quick
  REQUIRE(fs < 3600);  // and 60 minutes for the full run
}

TEST_CASE("repro plan: --only narrows the run and brings what derived experiments need", "[repro]") {
  REQUIRE(make_repro_plan(ReproMode::Quick, true, 2, {"fig3"}).experiments == std::vector<std::string>{"fig3"});
  REQUIRE(make_repro_plan(ReproMode::Quick, true, 2, {"fig6"}).experiments ==
          std::vector<std::string>{"table1", "fig6"});
  REQUIRE(make_repro_plan(ReproMode::Quick, true, 2, {"simcheck", "table2"}).experiments ==
          std::vector<std::string>{"table2", "fig4", "fig5", "simcheck"});
  REQUIRE_THROWS_WITH(make_repro_plan(ReproMode::Quick, true, 2, {"fig7"}),
                      Catch::Contains("fig7") && Catch::Contains("policies"));
}

TEST_CASE("repro plan: stand-ins without the data directory, built like the paper's", "[repro]") {
  const DatasetRole real = dataset_role("spx2", true);
  REQUIRE(real.spec == "spx2");
  REQUIRE(real.subdivide == 0);
  REQUIRE_FALSE(real.stand_in);
  REQUIRE(real.describe() == "spx2");
  const DatasetRole s = dataset_role("spx2", false);
  REQUIRE(s.stand_in);
  REQUIRE(s.spec == dataset_role("spx", false).spec);  // SPXk = the SPX stand-in subdivided k times
  REQUIRE(s.subdivide == 2);
  REQUIRE(s.label.find("stand-in") != std::string::npos);
  REQUIRE(s.describe().find("stand-in for SPX2") != std::string::npos);
  for (const char* role : {"spx", "spx1", "spx2", "spx3", "post", "bluntfin"}) {
    const DatasetRole r = dataset_role(role, false);
    REQUIRE(is_registry_name(r.spec));
    REQUIRE_FALSE(dataset_registry()[0].name.empty());
    for (const DatasetEntry& e : dataset_registry())
      if (e.name == r.spec.substr(0, r.spec.find(':'))) REQUIRE_FALSE(e.needs_data_dir);
  }
  REQUIRE_THROWS_WITH(dataset_role("delta", true), Catch::Contains("delta"));
}

TEST_CASE("repro plan: tilings per size, the view rotation, measured processor counts", "[repro]") {
  REQUIRE(tiling_for_size(512, 32) == "16x16");
  REQUIRE(tiling_for_size(1024, 32) == "32x32");
  REQUIRE(tiling_for_size(2048, 32) == "64x64");
  REQUIRE(tiling_for_size(8, 32) == "1x1");
  const std::vector<double> ten = uniform_y_rotation(10);
  REQUIRE(ten.size() == 10);
  for (int i = 0; i < 10; ++i) REQUIRE(ten[i] == Approx(36.0 * i));
  REQUIRE(uniform_y_rotation(4) == std::vector<double>{0, 90, 180, 270});
  REQUIRE(measured_processors({1, 2, 4, 8, 16}, 2) == std::vector<int>{1, 2});
  REQUIRE(measured_processors({1, 2, 4, 8, 16}, 16) == std::vector<int>{1, 2, 4, 8, 16});
  REQUIRE(measured_processors({1, 2, 4}, 0) == std::vector<int>{1});
}

TEST_CASE("measure then simulate: Amdahl's extrapolation of the non-sweep part", "[repro]") {
  REQUIRE(amdahl_extrapolate(1.0, 0.5, 8) == Approx(0.125));           // halved at 2: fully parallel
  REQUIRE(amdahl_extrapolate(1.0, 1.0, 8) == Approx(1.0));             // unchanged at 2: serial
  REQUIRE(amdahl_extrapolate(1.0, 0.75, 4) == Approx(0.5 + 0.5 / 4));  // f = 0.5
  REQUIRE(amdahl_extrapolate(1.0, 2.0, 4) == Approx(1.0));             // slower at 2: clamped to serial
  REQUIRE(amdahl_extrapolate(1.0, 0.1, 4) == Approx(0.25));            // superlinear at 2: clamped to parallel
  REQUIRE(amdahl_extrapolate(1.0, -1, 4) == Approx(0.25));             // no 2-processor run: assumed parallel
  REQUIRE(amdahl_extrapolate(0.0, 0.0, 4) == 0);
}

TEST_CASE("measure then simulate: equal tiles, p above the tile count", "[repro]") {
  const std::vector<FrameTiming> one{one_thread({1, 1, 1, 1})};
  const std::map<int, std::vector<FrameTiming>> m{{2, {measured(2, 2.0, 0, {2, 2})}}};
  const ScalingSeries s = measure_then_simulate(one, m, {1, 2, 4, 8}, SchedulerKind::Dynamic);
  REQUIRE(s.points.size() == 4);
  REQUIRE_FALSE(at(s, 1).simulated);
  REQUIRE_FALSE(at(s, 2).simulated);
  REQUIRE(at(s, 2).time_s == Approx(2.0));
  REQUIRE(at(s, 4).simulated);
  REQUIRE(at(s, 4).time_s == Approx(1.0));
  REQUIRE(at(s, 4).speedup == Approx(4.0));
  REQUIRE(at(s, 4).imbalance == Approx(0.0));
  // Eight processors, four tiles: no faster, half of them idle.
  REQUIRE(at(s, 8).time_s == Approx(1.0));
  REQUIRE(at(s, 8).efficiency == Approx(0.5));
  REQUIRE(at(s, 8).imbalance == Approx(0.5));
  REQUIRE(s.contention == Approx(1.0));
}

TEST_CASE("measure then simulate: one giant tile bounds every scheduler", "[repro]") {
  const std::vector<FrameTiming> one{one_thread({10, 0.5, 0.5, 0.5, 0.5})};
  for (SchedulerKind k : {SchedulerKind::Static, SchedulerKind::Dynamic, SchedulerKind::WorkStealing}) {
    const ScalingSeries s = measure_then_simulate(one, {}, {1, 16}, k);
    REQUIRE(at(s, 16).time_s == Approx(10.0));
    REQUIRE(at(s, 16).speedup == Approx(12.0 / 10.0));
    REQUIRE(s.serial_fraction == -1);  // no 2-processor run
  }
}

TEST_CASE("measure then simulate: averages per view, not over averaged traces", "[repro]") {
  // View A: two tiles of 2 s; view B: four of 1 s. At p = 4, A takes 2 and B 1: mean 1.5 (the
  // makespan of an averaged trace would say otherwise).
  const std::vector<FrameTiming> one{one_thread({2, 2}), one_thread({1, 1, 1, 1})};
  const ScalingSeries s = measure_then_simulate(one, {}, {1, 2, 4}, SchedulerKind::Dynamic);
  REQUIRE(at(s, 1).time_s == Approx(4.0));
  REQUIRE(at(s, 1).samples == 2);
  REQUIRE(at(s, 2).time_s == Approx(2.0));
  REQUIRE(at(s, 4).time_s == Approx(1.5));
  REQUIRE(at(s, 4).speedup == Approx(4.0 / 1.5));
  REQUIRE(at(s, 4).imbalance == Approx(0.5 * (0.5 + 0.0)));  // A: two of four busy; B: even
  REQUIRE_THROWS_AS(measure_then_simulate(one, {{2, {measured(2, 2, 0, {1, 1})}}}, {1, 2}, SchedulerKind::Dynamic),
                    std::invalid_argument);
  REQUIRE_THROWS_AS(measure_then_simulate({}, {}, {1}, SchedulerKind::Dynamic), std::invalid_argument);
}

TEST_CASE("measure then simulate: non-sweep time by Amdahl, corrected for contention", "[repro]") {
  // Sweep 4 s in 4 equal tiles plus 1 s of set-up on one thread.
  const std::vector<FrameTiming> one{one_thread({1, 1, 1, 1}, 1.0)};
  SECTION("two free processors: set-up halves, so it is parallel") {
    const ScalingSeries s =
        measure_then_simulate(one, {{2, {measured(2, 2.0, 0.5, {2, 2})}}}, {1, 2, 4}, SchedulerKind::Dynamic);
    REQUIRE(s.contention == Approx(1.0));
    REQUIRE(s.serial_fraction == Approx(0.0));
    REQUIRE(at(s, 4).time_s == Approx(1.0 + 0.25));
  }
  SECTION("a shared machine: both phases ran at half speed, and the fit divides that out") {
    const ScalingSeries s =
        measure_then_simulate(one, {{2, {measured(2, 4.0, 1.0, {4, 4})}}}, {1, 2, 4}, SchedulerKind::Dynamic);
    REQUIRE(s.contention == Approx(2.0));
    REQUIRE(s.serial_fraction == Approx(0.0));
    REQUIRE(at(s, 2).time_s == Approx(5.0));  // measured stays measured
    REQUIRE(at(s, 4).time_s == Approx(1.25));
  }
  SECTION("serial set-up") {
    const ScalingSeries s =
        measure_then_simulate(one, {{2, {measured(2, 2.0, 1.0, {2, 2})}}}, {1, 2, 4}, SchedulerKind::Dynamic);
    REQUIRE(s.serial_fraction == Approx(1.0));
    REQUIRE(at(s, 4).time_s == Approx(1.0 + 1.0));
  }
}

TEST_CASE("dataset sizes: the 1:8 counting rule is exact for zs::subdivide", "[repro]") {
  const Dataset d = load_dataset("gaussians:3");
  const MeshCounts base = mesh_counts(d.mesh, build_topology(d.mesh));
  REQUIRE(base.cells == 5 * 27);
  REQUIRE(base.vertices == 64);
  for (int levels : {1, 2}) {
    const TetMesh fine = subdivide(d.mesh, levels);
    const MeshCounts real = mesh_counts(fine, build_topology(fine));
    const MeshCounts rule = subdivided_counts(base, levels);
    REQUIRE(rule.vertices == real.vertices);
    REQUIRE(rule.edges == real.edges);
    REQUIRE(rule.faces == real.faces);
    REQUIRE(rule.boundary_faces == real.boundary_faces);
    REQUIRE(rule.cells == real.cells);
  }
  REQUIRE(spx_level("spx") == 0);
  REQUIRE(spx_level("spx3") == 3);
  REQUIRE(spx_level("post") == -1);
}

TEST_CASE("paper figures: Table 1 and Table 2 as the paper prints them", "[repro]") {
  REQUIRE(*paper_table1_seconds("spx", 512, 1) == 4.51);
  REQUIRE(*paper_table1_seconds("spx3", 1024, 16) == 21.72);
  REQUIRE(*paper_table1_seconds("spx3", 2048, 2) == 375.3);
  REQUIRE(*paper_table1_seconds("spx1", 2048, 8) == 19.07);
  REQUIRE_FALSE(paper_table1_seconds("spx", 512, 3).has_value());
  REQUIRE_FALSE(paper_table1_seconds("post", 512, 1).has_value());
  int cells = 0;
  for (const char* role : {"spx", "spx1", "spx2", "spx3"})
    for (int size : {512, 1024, 2048})
      for (int p : paper_table1_processors()) cells += paper_table1_seconds(role, size, p).has_value();
  REQUIRE(cells == 60);
  REQUIRE(paper_dataset_size("spx")->printed_vertices == "2.9K");
  REQUIRE(*paper_dataset_size("spx3")->cells_k == 6620);
  REQUIRE_FALSE(paper_dataset_size("bluntfin")->cells_k.has_value());  // not in the paper's table
  REQUIRE(paper_dataset_size("delta") == nullptr);
  // Ours rounded to the digits the paper prints.
  REQUIRE(as_printed_k(2896, "2.9K") == Approx(2.9));
  REQUIRE(as_printed_k(12936, "13K") == Approx(13));
  REQUIRE(as_printed_k(827904, "830K") == Approx(830));
  REQUIRE(as_printed_k(6623232, "6620K") == Approx(6620));
  REQUIRE(as_printed_k(1150000 + 499, "1150K") == Approx(1150));
  REQUIRE(as_printed_k(1156000, "1150K") == Approx(1160));
  REQUIRE(as_printed_k(109744, "109K") == Approx(110));  // 109.744 to three digits, yet the paper
  REQUIRE(matches_printed(109744, "109K"));              // truncates here and rounds elsewhere:
  REQUIRE(matches_printed(2896, "2.9K"));                // within one unit of the last digit
  REQUIRE_FALSE(matches_printed(2700, "2.9K"));
  REQUIRE_FALSE(matches_printed(111000, "109K"));
}

TEST_CASE("repro progress: ETA and durations", "[repro]") {
  // Nothing finished, nothing done in this experiment: its estimate left, then the rest.
  REQUIRE(eta_seconds(0, 0, 10, 100, 0, 5, 50) == Approx(90 + 50));
  // Finished experiments took twice their estimates: the rest is scaled alike.
  REQUIRE(eta_seconds(200, 100, 10, 100, 0, 5, 50) == Approx(190 + 100));
  // Two of five steps in 20 s: three more at that rate.
  REQUIRE(eta_seconds(0, 0, 20, 100, 2, 5, 0) == Approx(30));
  REQUIRE(eta_seconds(0, 0, 500, 100, 0, 5, 0) == 0);  // overran its estimate: never negative
  REQUIRE(duration_text(42) == "42s");
  REQUIRE(duration_text(185) == "3m05s");
  REQUIRE(duration_text(3720) == "1h02m");
}

TEST_CASE("machine load: other processes' share of the CPUs", "[repro]") {
  const MachineLoad m = machine_load(3.0, 1.0, 2.0);
  REQUIRE(m.self_cores == Approx(0.5));
  REQUIRE(m.others_cores == Approx(1.0));
  REQUIRE(machine_load(-1, 1.0, 2.0).others_cores == -1);
  REQUIRE(machine_load(0.5, 1.0, 2.0).others_cores == 0);  // clock granularity: never negative
  const json j = machine_load_json(machine_load(-1, 1, 2), 2);
  REQUIRE(j["others_cores"].is_null());
  const LoadSnapshot a = load_snapshot();
  REQUIRE(a.self_cpu_s >= 0);
}

TEST_CASE("repro reports: the new kinds validate, and broken ones name the key", "[repro]") {
  const std::vector<FrameTiming> one{one_thread({1, 1, 1, 1})};
  const ScalingSeries s = measure_then_simulate(one, {}, {1, 2, 4}, SchedulerKind::Dynamic);
  SeriesInfo info{"SPX 512²", "spx", "spx", false, 512, "16x16", "dynamic"};
  const json series = series_json(info, s, [](int p) { return p == 1 ? std::optional<double>(3.5) : std::nullopt; });
  REQUIRE(series["points"][0]["paper_time_s"] == 3.5);
  REQUIRE(series["points"][1]["paper_time_s"].is_null());
  REQUIRE(series["points"][1]["source"] == "simulated");
  const json inputs = inputs_json("spx", {{"views", 1}}, json::object());
  json r = make_report("scaling-series", current_context(), inputs, {{"figure", "table1"}, {"series", {series}}});
  require_valid(r);
  r["results"]["series"][0]["points"][2].erase("source");
  REQUIRE(validate_report(r).front().find("results.series[0].points[2].source: missing") != std::string::npos);
  r["results"]["series"][0]["scheduler"] = "lottery";
  REQUIRE(validate_report(r).size() == 2);

  json sizes = make_report("dataset-sizes", current_context(), inputs,
                           {{"rows",
                             {{{"role", "spx"},
                               {"dataset", "spx"},
                               {"how", "loaded"},
                               {"stand_in", false},
                               {"vertices", 2896},
                               {"cells", 12936},
                               {"paper_vertices_k", 2.9},
                               {"paper_cells_k", 13},
                               {"paper_vertices_printed", "2.9K"},
                               {"paper_cells_printed", "13K"}}}}});
  require_valid(sizes);
  sizes["results"]["rows"][0]["paper_cells_k"] = "13K";
  REQUIRE(validate_report(sizes).front().find("paper_cells_k: expected number or null") != std::string::npos);

  json policies = make_report("policy-comparison", current_context(), inputs,
                              {{"rows",
                                {{{"dataset", "post"},
                                  {"scheduler", "dynamic"},
                                  {"tiling", "16x16"},
                                  {"allocator", "pool"},
                                  {"threads", 2},
                                  {"time_s", 0.5},
                                  {"imbalance", 0.01},
                                  {"image_identical", true}}}}});
  require_valid(policies);
  policies["results"]["rows"][0].erase("image_identical");
  REQUIRE_FALSE(validate_report(policies).empty());
}

TEST_CASE("repro summary: tables, claims from the numbers, the index", "[repro]") {
  REQUIRE(first_markdown_table("# T\n\ntext\n| a | b |\n|---|---|\n| 1 | 2 |\n\nmore\n| c |\n") ==
          "| a | b |\n|---|---|\n| 1 | 2 |\n");
  REQUIRE(first_markdown_table("no table").empty());
  ReproArtefact a;
  a.id = "fig3";
  a.stem = "fig3";
  a.title = "Fig. 3";
  json rows = json::array({{{"tiling", "original"}, {"time_s", 3.0}, {"l2_miss_rate", nullptr}},
                           {{"tiling", "16x16"}, {"time_s", 1.0}, {"l2_miss_rate", nullptr}}});
  a.report = {
      {"results",
       {{"rows", rows},
        {"geometry", "r12000"},
        {"cache_sim_size", 128},
        {"tiling_gain",
         {{"original_s", 3.0}, {"best_tiling", "16x16"}, {"best_tiled_s", 1.0}, {"original_over_best", 3.0}}}}}};
  // 3x faster holds; the summary prints it and counts it.
  REQUIRE(experiment_findings(a).find("3.00x faster") != std::string::npos);
  REQUIRE(experiment_findings(a).find("Not reproduced here") == std::string::npos);
  a.report["context"]["load"] = {{"before", nullptr}, {"during", machine_load_json(machine_load(4.0, 1.0, 2.0), 2)}};
  REQUIRE(experiment_findings(a).find("1.50 of the 2 cores") != std::string::npos);
  a.plot_command = "python3 plot";
  const ReproPlan plan = make_repro_plan(ReproMode::Quick, false, 2, {"fig3"});
  std::string md = repro_summary_markdown(plan, {a}, 12, current_context("zsweep repro"), nullptr);
  REQUIRE(md.find("1 of the 1 claims measured in this run hold") != std::string::npos);
  // Falsified by the planted number: listed as not reproduced, at the top and in its section.
  a.report["results"]["tiling_gain"]["original_over_best"] = 0.8;
  md = repro_summary_markdown(plan, {a}, 12, current_context("zsweep repro"), nullptr);
  REQUIRE(md.find("0 of the 1 claims measured in this run hold. **Not reproduced here:**") != std::string::npos);
  REQUIRE(md.find("0.80x faster") != std::string::npos);
  REQUIRE(md.find("generated stand-ins") != std::string::npos);
  REQUIRE(md.find("![Fig. 3](fig3.png)") != std::string::npos);
  REQUIRE(md.find("Quick mode") != std::string::npos);
  a.report = make_report("cache-profile", current_context(), inputs_json("spx", json::object(), json::object()),
                         {{"rows", json::array()}});
  const json index = repro_index_report(plan, {a}, 12, current_context(), nullptr);
  require_valid(index);
  REQUIRE(index["results"]["artefacts"][0]["png"] == "fig3.png");
  REQUIRE(index["results"]["stand_ins"] == true);
}

TEST_CASE("repro fig3: zsweep_cachesim output to rows", "[repro]") {
  const json out = {{"kind", "cache-simulation"},
                    {"results",
                     {{"runs",
                       {{{"run", "16x16"},
                         {"native", {{"median_total_s", 0.5}}},
                         {"simulated", {{"r12000", {{"available", true}, {"l2_data_miss_rate", 0.01}, {"instructions", 7}}}}}},
                        {{"run", "1x1"}, {"simulated", {{"r12000", {{"available", false}}}}}}}}}}};
  const json rows = cachesim_rows(out, "r12000");
  REQUIRE(rows.size() == 1);
  REQUIRE(rows["16x16"]["l2_data_miss_rate"] == 0.01);
  REQUIRE(rows["16x16"]["native_total_s"] == 0.5);
  REQUIRE(cachesim_rows(out, "modern").empty());
  REQUIRE(cachesim_rows(json::object(), "r12000").empty());
}

TEST_CASE("repro experiments: every report validates on tiny generated scenes", "[repro]") {
  TinyRun run;
  ReproContext& ctx = *run.ctx;

  const ReproArtefact t2 = run_table2(ctx);
  require_valid(t2.report);
  const json& rows = t2.report["results"]["rows"];
  REQUIRE(rows.size() == 3);
  REQUIRE(rows[0]["stand_in"] == true);
  REQUIRE(rows[0]["vertices_match"].is_null());  // stand-ins are never compared with the paper
  REQUIRE(rows[1]["how"] == "loaded");
  REQUIRE(rows[1]["counting_rule_agrees"] == true);
  REQUIRE(rows[2]["how"].get<std::string>().find("counting rule") != std::string::npos);
  REQUIRE(rows[2]["cells"] == 64 * rows[0]["cells"].get<long long>());

  const ReproArtefact t1 = run_table1(ctx);
  require_valid(t1.report);
  const json& series = t1.report["results"]["series"][0];
  REQUIRE(series["samples"] == 2);  // two views averaged
  REQUIRE(series["points"][0]["source"] == "measured");
  REQUIRE(series["points"][1]["source"] == "measured");
  REQUIRE(series["points"][2]["source"] == "simulated");
  REQUIRE(series["images_identical_across_processors"] == true);
  REQUIRE(t1.markdown.find("*") != std::string::npos);
  const ReproArtefact f6 = fig6_from_table1(ctx, t1);
  require_valid(f6.report);
  REQUIRE(f6.report["results"]["series"].size() == 1);

  const ReproArtefact f3 = run_fig3(ctx);
  require_valid(f3.report);
  REQUIRE(f3.report["counters"]["available"] == false);
  REQUIRE(f3.report["results"]["rows"].size() == 3);
  REQUIRE(f3.report["results"]["rows"][0]["l2_miss_rate"].is_null());
  // No zsweep_cachesim in this run: where PAPI_TLB_DM is counted the column is measured and
  // says so; elsewhere (a PMU-less machine) it is empty, saying why, and its claim is not measured.
  const json& tlb = f3.report["results"]["tlb"];
  std::string tlb_claim;
  for (const json& c : f3.report["results"]["claims"])
    if (c["id"] == "fig3.tlb-ratio") tlb_claim = c["status"];
  if (tlb["available"] == true) {
    REQUIRE(tlb["label"] == "measured");
    REQUIRE(tlb["source"] == "papi hardware");
    REQUIRE(f3.report["results"]["rows"][0]["tlb_misses"].is_number());
  } else {
    REQUIRE_THAT(tlb["reason"].get<std::string>(),
                 Catch::Contains("zsweep_cachesim is not built") && Catch::Contains("PAPI_TLB_DM"));
    REQUIRE(f3.report["results"]["rows"][0]["tlb_misses"].is_null());
    REQUIRE(tlb_claim == "not measured");
  }

  const SeriesFigure f4 = run_fig4(ctx);
  require_valid(f4.artefact.report);
  REQUIRE(f4.artefact.report["results"]["series"].size() == 3);  // one per scheduler
  for (const json& s : f4.artefact.report["results"]["series"]) REQUIRE(s["images_identical"] == true);
  const SeriesFigure f5 = run_fig5(ctx);
  require_valid(f5.artefact.report);
  const ReproArtefact check = simulator_check_artefact(ctx, f4.frames, f5.frames);
  require_valid(check.report);
  REQUIRE(check.report["results"]["checks"].size() == 5);  // 3 schedulers + 2 tilings, at p = 2

  const ReproArtefact pol = run_policies(ctx);
  require_valid(pol.report);
  REQUIRE(pol.report["results"]["rows"].size() == 4);
  REQUIRE(pol.report["results"]["images_identical"] == true);  // DESIGN: same tiling, same image
  REQUIRE(fastest_policy_rows(pol.report["results"]["rows"]).size() == 1);

  const std::vector<ReproArtefact> all{t2, t1, f6, f3, f4.artefact, f5.artefact, check, pol};
  const std::string md = repro_summary_markdown(run.plan, all, 1, ctx.context, nullptr);
  for (const ReproArtefact& a : all) REQUIRE(md.find("## " + a.title) != std::string::npos);
  require_valid(repro_index_report(run.plan, all, 1, ctx.context, nullptr));
}

#ifdef ZS_CACHESIM_EXE
#ifdef ZS_TLBGRIND_LIB
TEST_CASE("repro fig3: the TLB column simulated by zs-tlbgrind on a tiny scene", "[repro][tlb][valgrind]") {
  TinyRun run;
  run.plan.fig3_runs = {"original", "4x4"};
  run.plan.fig3_tlb_runs = {"original", "4x4"};
  run.plan.fig3_tlb_size = 24;
  run.plan.fig3_tlb_geometries = {"r12000", "skylake-4k"};
  run.plan.fig3_tlb_measure = false;  // the simulation even on a machine that counts PAPI_TLB_DM
  run.ctx->cachesim_exe = ZS_CACHESIM_EXE;
  const ReproArtefact f3 = run_fig3(*run.ctx);
  require_valid(f3.report);
  const json& r = f3.report["results"];
  const json& tlb = r["tlb"];
  INFO(tlb.dump(1));
  REQUIRE(tlb["available"] == true);
  REQUIRE(tlb["label"] == "simulated");
  REQUIRE(tlb["geometry"] == "r12000");
  REQUIRE(tlb["size"] == 24);
  REQUIRE(tlb["geometries"].contains("skylake-4k"));
  for (const char* run_name : {"original", "4x4"}) {
    INFO(run_name);
    REQUIRE(tlb["runs"][run_name]["image_hash_matches"] == true);
    REQUIRE(tlb["runs"][run_name]["geometries"]["r12000"]["misses"].get<double>() > 0);
  }
  REQUIRE(tlb["runs"]["4x4"]["tiles"] == 16);
  // The rows carry the headline geometry's figures, and the ratio is theirs.
  const json& original = r["rows"][0];
  const json& tiled = r["rows"][1];
  REQUIRE(original["tlb_misses"] == tlb["runs"]["original"]["geometries"]["r12000"]["misses"]);
  REQUIRE(tiled["tlb_misses_per_tile"] == tlb["runs"]["4x4"]["geometries"]["r12000"]["misses_per_tile"]);
  REQUIRE(tlb["ratio"]["r12000"]["max"]["ratio"].get<double>() ==
          Approx(original["tlb_misses"].get<double>() / tiled["tlb_misses"].get<double>()));
  bool measured_claim = false;
  for (const json& c : r["claims"])
    if (c["id"] == "fig3.tlb-ratio") measured_claim = c["status"] != "not measured";
  REQUIRE(measured_claim);
  REQUIRE(f3.markdown.find("simulated TLB misses (r12000)") != std::string::npos);
}
#endif
#endif

TEST_CASE("optics experiment: the shared speed-against-error run makes a valid report", "[repro]") {
  const Dataset d = load_dataset("cube:2");
  const MeshTopology topo = build_topology(d.mesh);
  OpticsExperimentConfig cfg;
  cfg.size = 8;
  cfg.segments = 200;
  cfg.rounds = 1;
  cfg.image_repeats = 1;
  cfg.datasets = {{"cube:2", true, &d.mesh, &topo}};
  cfg.tf_cases = {{"upper40", builtin_transfer_function("upper40"), LengthUnit::Diagonal, {}}};
  int calls = 0;
  cfg.progress = [&](const std::string&) { ++calls; };
  const json results = run_optics_experiment(cfg);
  // The corpus (2), a reference, the settings, the dense TF, then the default TF and upper40.
  REQUIRE(calls == 2 + 1 + static_cast<int>(optics_settings().size()) + 1 + 2);
  REQUIRE(results["tf_rows"].size() == 2);
  REQUIRE(results["tf_rows"][0]["transfer_function"] == "default");
  REQUIRE(results["tf_rows"][1]["transfer_function"] == "upper40");
  for (const json& row : results["tf_rows"]) {
    CHECK(row["max_abs"].get<double>() <= 1.0 / 255);
    CHECK(row["exact_every_cell_max_abs"].get<double>() <= 1.0 / 255);
  }
  REQUIRE(results["rows"].size() == optics_settings().size());
  REQUIRE(results["settings"].size() == optics_settings().size());
  const json report =
      make_report("optics", current_context(), inputs_json("cube:2", json::object(), json::object()), results);
  require_valid(report);
  REQUIRE(optics_markdown(report, "cmd").find("Plot made by: `cmd`") != std::string::npos);
}

TEST_CASE("repro summary: the context reads back", "[repro]") {
  const ReportContext c = current_context("zsweep repro --quick");
  const ReportContext back = context_from_json(context_json(c));
  REQUIRE(back.command == c.command);
  REQUIRE(back.build.revision == c.build.revision);
  REQUIRE(back.build.dirty == c.build.dirty);
  REQUIRE(back.build.flags == c.build.flags);
  REQUIRE(back.machine.pmu == c.machine.pmu);
  REQUIRE(back.machine.counter_sources == c.machine.counter_sources);
  REQUIRE(back.machine.cores == c.machine.cores);
  REQUIRE(back.machine.cpu_model == c.machine.cpu_model);

}
