// The report schema: every kind's writer output validates, and hand-broken reports (a missing
// key, a wrong type, a wrong version or kind) fail with a message naming the key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <limits>

#include "reports/lib/frame_json.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_schema.hpp"
#include "test_support.hpp"

using namespace zs;
using namespace zs::reports;
using nlohmann::json;

namespace {

Frame small_frame() {
  Frame f;
  f.stats.threads = 2;
  f.stats.sweep_s = 0.5;
  f.stats.total_s = 0.75;
  f.stats.worker_busy_s = {0.5, 0.25};
  TileRecord a, b;
  a.rect = {0, 0, 2, 2};
  a.end_s = 0.5;
  b.rect = {2, 0, 4, 2};
  b.worker = 1;
  b.end_s = 0.25;
  f.tiles = {a, b};
  return f;
}

json frame_report() {
  ImageError err{"1-thread original", {}};
  err.diff.psnr = std::numeric_limits<double>::infinity();  // bitwise equal
  return make_report("frame", current_context("zsweep_tests"), inputs_json("cube:4", camera_json({}), {{"threads", 2}}),
                     frame_results(small_frame(), &err));
}

// True when some problem mentions `needle` (a key's path).
bool mentions(const std::vector<std::string>& problems, const std::string& needle) {
  return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(needle) != std::string::npos; });
}

}  // namespace

TEST_CASE("report schema: the envelope and context", "[reports]") {
  const json r = frame_report();
  REQUIRE(r["schema_version"] == kSchemaVersion);
  REQUIRE(r["kind"] == "frame");
  REQUIRE(r["context"]["machine"]["cores"].get<int>() >= 1);
  // Built in a git checkout: the binary knows its revision (40 hex digits) and its flags.
  REQUIRE(r["context"]["build"]["revision"].get<std::string>().size() == 40);
  REQUIRE_FALSE(r["context"]["build"]["flags"].get<std::string>().empty());
  REQUIRE(r["context"]["machine"]["counter_sources"].size() >= 1);
  REQUIRE(r["context"]["command"] == "zsweep_tests");
  REQUIRE(r["counters"]["available"] == false);
  REQUIRE_FALSE(r["counters"]["reason"].get<std::string>().empty());
  REQUIRE(r["results"]["totals"]["load_imbalance"] == Approx(1.0 - 0.375 / 0.5));
  REQUIRE(r["results"]["tiles"][1]["worker"] == 1);
  REQUIRE(r["results"]["error"]["psnr"] == "inf");
  REQUIRE(validate_report(r).empty());
  REQUIRE_THROWS_WITH(make_report("bogus", current_context(), {}, {}), Catch::Contains("frame") && Catch::Contains("bogus"));
}

TEST_CASE("report schema: tile records read back as they were written", "[reports]") {
  TileRecord a;
  a.rect = {16, 32, 48, 64};
  a.worker = 1;
  a.start_s = 0.25;
  a.end_s = 0.75;
  a.cpu_s = 0.5;
  a.composite_s = 0.125;
  a.candidate_faces = 12345;
  a.counts.faces_projected = 7;
  a.counts.entries_inserted = 99;
  a.counts.peak_list_length = 5;
  TileRecord b;
  b.rect = {0, 0, 16, 32};
  const std::vector<TileRecord> back = tiles_from_json(tiles_json({a, b}));
  REQUIRE(back.size() == 2);
  REQUIRE(back[0].rect == a.rect);
  REQUIRE(back[0].worker == 1);
  REQUIRE(back[0].start_s == 0.25);
  REQUIRE(back[0].end_s == 0.75);
  REQUIRE(back[0].cpu_s == 0.5);
  REQUIRE(back[0].composite_s == 0.125);
  REQUIRE(back[0].candidate_faces == 12345);
  REQUIRE(back[0].counts.faces_projected == 7);
  REQUIRE(back[0].counts.entries_inserted == 99);
  REQUIRE(back[0].counts.peak_list_length == 5);
  REQUIRE(back[1].rect == b.rect);
  REQUIRE(back[1].counts.entries_inserted == 0);
  // A record missing a key is refused, not read as zero.
  json broken = tiles_json({a});
  broken[0].erase("end_s");
  REQUIRE_THROWS(tiles_from_json(broken));
}

TEST_CASE("report schema: every kind's writer output validates", "[reports]") {
  const ReportContext ctx = current_context();
  const json inputs = inputs_json("post", camera_json({}), json::object());
  const CounterStatus counters{true, "PAPI 7.0.0: PAPI_L2_DCM, PAPI_L2_DCA"};

  const std::vector<double> cost{0.5, 0.25, 0.25, 0.125};
  SimParams params;
  std::vector<SimResult> sims;
  for (SchedulerKind k : {SchedulerKind::Static, SchedulerKind::Dynamic, SchedulerKind::WorkStealing})
    for (int p : {1, 2, 64}) sims.push_back(simulate_schedule(k, cost, p, params));
  ScalingPoint simulated = scaling_point(1, 0.25, 4, {0.25, 0.25, 0.25, 0.25});
  simulated.simulated = true;
  SimulatorCheck check;
  check.simulation = sims[1];

  const json reports[] = {
      make_report("scaling", ctx, inputs, scaling_results(1.0, {scaling_point(1, 1, 1, {1}), scaling_point(1, 0.5, 2, {0.5, 0.4}), simulated})),
      make_report("simulation", ctx, inputs, simulation_results(sims, params), counters),
      make_report("simulator-check", ctx, inputs, simulator_check_results({check}, params)),
      make_report("optics", ctx, inputs,
                  {{"rows", {{{"integrator", "taylor:2"}, {"time_s", 0.1}, {"error", error_json({"quadrature:8", {}})}}}}}),
      make_report("cache-profile", ctx, inputs,
                  {{"rows", {{{"tiling", "16x16"}, {"time_s", 0.1}, {"l2_miss_rate", nullptr}},
                             {{"tiling", "8x8"}, {"time_s", 0.1}, {"l2_miss_rate", 0.02}}}}})};
  for (const json& r : reports) {
    INFO(r.dump(1));
    REQUIRE(validate_report(r).empty());
  }
  REQUIRE(reports[1]["results"]["points"].size() == 9);
  REQUIRE(reports[1]["results"]["tile_count"] == 4);
  REQUIRE(reports[0]["results"]["points"][2]["source"] == "simulated");
}

TEST_CASE("report schema: broken reports fail naming the key", "[reports]") {
  const json good = frame_report();
  auto broken = [&](auto edit) {
    json r = good;
    edit(r);
    return validate_report(r);
  };
  SECTION("missing keys") {
    REQUIRE(mentions(broken([](json& r) { r.erase("counters"); }), "counters: missing"));
    REQUIRE(mentions(broken([](json& r) { r["counters"].erase("reason"); }), "counters.reason: missing"));
    REQUIRE(mentions(broken([](json& r) { r["context"]["machine"].erase("cores"); }), "context.machine.cores: missing"));
    REQUIRE(mentions(broken([](json& r) { r["inputs"].erase("dataset"); }), "inputs.dataset"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["tiles"][1].erase("cpu_s"); }), "results.tiles[1].cpu_s: missing"));
    // Every field of SweepCounts' one list, per tile and in the totals.
    REQUIRE(mentions(broken([](json& r) { r["results"]["tiles"][0].erase("entries_clamped"); }),
                     "results.tiles[0].entries_clamped: missing"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["totals"].erase("peak_list_length"); }),
                     "results.totals.peak_list_length: missing"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["totals"].erase("sweep_s"); }), "results.totals.sweep_s"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["error"].erase("reference"); }), "results.error.reference"));
  }
  SECTION("wrong types") {
    REQUIRE(broken([](json& r) { r["context"]["machine"]["cores"] = "two"; }) ==
            std::vector<std::string>{"context.machine.cores: expected integer, got string"});
    REQUIRE(mentions(broken([](json& r) { r["counters"]["available"] = 1; }), "counters.available: expected boolean"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["totals"]["worker_busy_s"][0] = "x"; }),
                     "results.totals.worker_busy_s[0]: expected number"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["tiles"][0]["rect"] = {0, 0, 1}; }), "results.tiles[0].rect"));
    REQUIRE(mentions(broken([](json& r) { r["results"]["error"]["psnr"] = "big"; }), "results.error.psnr"));
    REQUIRE(mentions(broken([](json& r) { r["results"] = json::array(); }), "results: expected object"));
    REQUIRE(mentions(broken([](json& r) { r["context"]["build"]["dirty"] = "no"; }), "context.build.dirty: expected boolean"));
    REQUIRE(mentions(broken([](json& r) { r["context"]["load"] = 3; }), "context.load"));
  }
  SECTION("absolute paths") {
    for (const char* p : {"/work/main/x.json", "/tmp/out", "/home/u/data/spx.off", "/root/y"})
      REQUIRE(mentions(broken([&](json& r) { r["inputs"]["dataset"] = std::string("see ") + p; }), "is an absolute path"));
    // Not paths: ratios, units, and the kernel's interfaces named as sources.
    for (const char* s : {"1/255", "t_avg/t_max", "tets/s", "from /proc/stat and getrusage"})
      REQUIRE_FALSE(mentions(broken([&](json& r) { r["inputs"]["dataset"] = s; }), "is an absolute path"));
  }
  SECTION("version and kind") {
    REQUIRE(mentions(broken([](json& r) { r["schema_version"] = kSchemaVersion + 1; }), "schema_version: expected " + std::to_string(kSchemaVersion)));
    REQUIRE(mentions(broken([](json& r) { r["kind"] = "poster"; }), "kind: 'poster' is not one of"));
    // Same results under another kind: that kind's required keys are named.
    REQUIRE(mentions(broken([](json& r) { r["kind"] = "scaling"; }), "results.t1_s: missing"));
  }
  REQUIRE(validate_report(json::array()) == std::vector<std::string>{"(root): expected object, got array"});
}

TEST_CASE("report schema: the writer refuses invalid reports and writes valid ones", "[reports]") {
  const auto dir = test::scratch_dir("report-schema");
  const std::string path = (dir / "sub" / "frame.json").string();
  write_report(path, frame_report());
  std::ifstream in(path);
  const json back = json::parse(in);
  REQUIRE(validate_report(back).empty());
  REQUIRE(back["kind"] == "frame");
  REQUIRE(back["results"]["tiles"].size() == 2);

  json bad = frame_report();
  bad["inputs"]["camera"] = 3;
  REQUIRE_THROWS_WITH(write_report((dir / "bad.json").string(), bad), Catch::Contains("inputs.camera: expected object"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("report schema: zsweep_cachesim's cache-simulation record, planted", "[reports]") {
  // The shape zsweep_cachesim writes: a run with a callgrind geometry and two TLB geometries,
  // one of them failed with a reason.
  const json run = {{"run", "4x4"},
                    {"algorithm", "tiled"},
                    {"tiling", "4x4"},
                    {"image_hash", 42},
                    {"tiles", 16},
                    {"native", {{"median_total_s", 0.01}}},
                    {"simulated", {{"r12000", {{"available", true}, {"source", "cachegrind-sim"}}}}},
                    {"simulated_tlb",
                     {{"r12000", {{"available", true}, {"source", "tlb-sim"}, {"tlb_data_misses", 7}, {"tiles", json::object()}}},
                      {"skylake-4k", {{"available", false}, {"source", "tlb-sim"}, {"reason", "zs-tlbgrind is not built"}}}}}};
  const json results = {{"tool", "zsweep_cachesim"},
                        {"simulated_region", "one render_frame"},
                        {"geometries", json::object()},
                        {"tlb_geometries", json::object()},
                        {"summary", json::array()},
                        {"runs", {run}}};
  const json good = make_report("cache-simulation", current_context("zsweep_cachesim cube:4"),
                                inputs_json("cube", camera_json({}), {{"threads", 1}}), results);
  INFO(good.dump(1));
  REQUIRE(validate_report(good).empty());
  auto broken = [&](auto edit) {
    json r = good;
    edit(r);
    return validate_report(r);
  };
  REQUIRE(mentions(broken([](json& r) { r["results"].erase("runs"); }), "results.runs: missing"));
  REQUIRE(mentions(broken([](json& r) { r["results"]["runs"][0]["native"].erase("median_total_s"); }),
                   "results.runs[0].native.median_total_s: missing"));
  REQUIRE(mentions(broken([](json& r) { r["results"]["runs"][0]["simulated_tlb"]["r12000"].erase("tlb_data_misses"); }),
                   "results.runs[0].simulated_tlb.r12000.tlb_data_misses: missing"));
  REQUIRE(mentions(broken([](json& r) { r["results"]["runs"][0]["simulated_tlb"]["skylake-4k"].erase("reason"); }),
                   "results.runs[0].simulated_tlb.skylake-4k.reason: missing"));
  REQUIRE(mentions(broken([](json& r) { r["results"]["runs"][0]["simulated"]["r12000"] = 3; }),
                   "results.runs[0].simulated.r12000: expected object"));
  REQUIRE(mentions(broken([](json& r) { r["results"]["runs"][0]["image_hash"] = "x"; }), "results.runs[0].image_hash"));
}

TEST_CASE("report schema: counters that ran need no reason, counters that did not do", "[reports]") {
  json ran = frame_report();
  ran["counters"]["available"] = true;
  ran["counters"].erase("reason");
  REQUIRE(validate_report(ran).empty());
  json off = frame_report();
  off["counters"]["available"] = false;
  off["counters"].erase("reason");
  REQUIRE(mentions(validate_report(off), "counters.reason: missing"));
}
