// Every claim of every experiment: planted results that make it hold, then a planted number that
// falsifies it, which must turn it into "not reproduced here" — in its record's claims and in
// the summary, with the number that falsified it.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

#include "reports/repro/catalog.hpp"
#include "reports/repro/claim.hpp"
#include "reports/repro/experiments/fig3.hpp"
#include "reports/repro/summary.hpp"

namespace {

using namespace zs::reports;
using nlohmann::json;

const Claim& find(const std::vector<Claim>& claims, const std::string& id) {
  for (const Claim& c : claims)
    if (c.id == id) return c;
  FAIL("no claim " << id);
  static Claim none;
  return none;
}

// Runs experiment `experiment`'s claims on `holding`, then on `holding` edited by `falsify`:
// the claim `id` must hold, then fail, and the summary must list it as not reproduced with
// `number` (a piece of its statement) in it.
void check_claim(const std::string& experiment, const std::string& id, const json& holding,
                 const std::function<void(json&)>& falsify, const std::string& number) {
  INFO("claim " << id);
  const auto claims = find_experiment(experiment).claims;
  const Claim good = find(claims(holding), id);
  INFO("holding statement: " << good.statement);
  REQUIRE(good.status == ClaimStatus::Holds);
  json planted = holding;
  falsify(planted);
  const Claim bad = find(claims(planted), id);
  INFO("falsified statement: " << bad.statement);
  REQUIRE(bad.status == ClaimStatus::Fails);
  REQUIRE(bad.statement.find(number) != std::string::npos);
  ReproArtefact a = make_artefact(experiment, experiment, "", json{{"results", planted}});
  const std::string md = experiment_findings(a);
  const std::size_t listed = md.find("**Not reproduced here:**");
  REQUIRE(listed != std::string::npos);
  REQUIRE(md.find(bad.statement, listed) != std::string::npos);
  REQUIRE(claims_json({bad})[0]["status"] == "not reproduced here");
}

json point(int p, double time, double speedup, double efficiency, double imbalance, const char* source,
           json paper = nullptr) {
  return {{"processors", p},  {"time_s", time},       {"sweep_s", time * 0.9}, {"speedup", speedup},
          {"efficiency", efficiency}, {"imbalance", imbalance}, {"source", source}, {"paper_time_s", paper}};
}

// SPX3 at 1024² and 2048² and SPX at 512², each with p = 1, 2 measured and 16 simulated.
json table1_results() {
  auto series = [](const char* label, const char* role, int size, double cells, double t1, double t2, double t16,
                   double p1, double p2, double p16) {
    return json{{"label", label}, {"role", role}, {"size", size}, {"cells", cells},
                {"points",
                 {point(1, t1, 1, 1, 0, "measured", p1), point(2, t2, t1 / t2, t1 / t2 / 2, 0.01, "measured", p2),
                  point(16, t16, t1 / t16, t1 / t16 / 16, 0.05, "simulated", p16)}}};
  };
  return {{"series",
           {series("SPX 512²", "spx", 512, 12936, 0.1, 0.052, 0.0075, 4.51, 2.32, 1.38),
            series("SPX3 1024²", "spx3", 1024, 6623232, 3.0, 1.55, 0.21, 267.46, 135.13, 21.72),
            series("SPX3 2048²", "spx3", 2048, 6623232, 8.0, 4.1, 0.56, 731.99, 375.3, 56.27)}}};
}

}  // namespace

TEST_CASE("claim table2.counts-as-printed: our counts as the paper prints them", "[claims]") {
  const json r = {{"rows",
                   {{{"role", "spx"}, {"label", "SPX"}, {"stand_in", false}, {"vertices", 2896}, {"cells", 12936},
                     {"vertices_match", true}, {"cells_match", true}, {"vertices_as_printed_k", 2.9},
                     {"cells_as_printed_k", 13}, {"paper_vertices_printed", "2.9K"}, {"paper_cells_printed", "13K"},
                     {"cells_by_construction", false}}}}};
  check_claim("table2", "table2.counts-as-printed", r,
              [](json& x) {
                x["rows"][0]["vertices"] = 2700;
                x["rows"][0]["vertices_as_printed_k"] = 2.7;
                x["rows"][0]["vertices_match"] = false;
              },
              "2.7K against 2.9K");
}

TEST_CASE("claim table2.cells-by-construction: SPXk has 8^k x SPX's cells", "[claims]") {
  auto row = [](const char* role, long long cells) {
    return json{{"role", role}, {"label", role}, {"stand_in", false}, {"vertices", 1}, {"cells", cells},
                {"vertices_match", nullptr}, {"cells_match", true}, {"cells_as_printed_k", cells / 1000.0},
                {"paper_cells_printed", "1K"}, {"cells_by_construction", std::string(role) != "spx"}};
  };
  const json r = {{"rows", {row("spx", 12936), row("spx1", 103488), row("spx2", 827904)}}};
  const Claim c = find(find_experiment("table2").claims(r), "table2.cells-by-construction");
  REQUIRE(c.by_construction);
  check_claim("table2", "table2.cells-by-construction", r, [](json& x) { x["rows"][2]["cells"] = 827905; }, "1 of the 2");
}

TEST_CASE("claim table2.counting-rule: the 1:8 rule against a real subdivision", "[claims]") {
  const json r = {{"rows", {{{"role", "spx1"}, {"label", "SPX1"}, {"stand_in", false}, {"vertices", 1}, {"cells", 8},
                             {"vertices_match", nullptr}, {"cells_match", nullptr}, {"cells_by_construction", true},
                             {"counting_rule_agrees", true}}}}};
  check_claim("table2", "table2.counting-rule", r, [](json& x) { x["rows"][0]["counting_rule_agrees"] = false; },
              "0 of the 1");
}

TEST_CASE("claim table1.no-speedup-above-p: no measured speedup above the processor count", "[claims]") {
  check_claim("table1", "table1.no-speedup-above-p", table1_results(),
              [](json& x) { x["series"][1]["points"][1]["speedup"] = 2.4; }, "1.20 of p");
}

namespace {

// SPX 512²'s views with these 1- and 2-processor frame times and host probes.
void plant_views(json& r, const std::vector<std::pair<double, double>>& frames, double probe_one, double probe_two) {
  json views = json::array();
  for (std::size_t v = 0; v < frames.size(); ++v)
    views.push_back({{"view", v},
                     {"frame_s", {{"1", frames[v].first}, {"2", frames[v].second}}},
                     {"host_probe_s", {{"1", probe_one}, {"2", probe_two}}}});
  r["series"][0]["views"] = views;
}

}  // namespace

TEST_CASE("claim table1.no-speedup-above-p: a speedup above p is explained only by its own measurements", "[claims]") {
  json r = table1_results();
  r["series"][0]["points"][1]["speedup"] = 2.1;
  // The views' speedups 1.8-2.4: 2 lies inside the 95% interval of their mean (2.1 ± 0.48).
  plant_views(r, {{1.8, 1.0}, {2.4, 1.0}, {2.0, 1.0}, {2.2, 1.0}}, 1e-3, 1e-3);
  const auto claims = find_experiment("table1").claims;
  const Claim noisy = find(claims(r), "table1.no-speedup-above-p");
  INFO(noisy.statement);
  CHECK(noisy.status == ClaimStatus::Holds);
  CHECK(noisy.statement.find("0 of them unexplained") != std::string::npos);
  CHECK(noisy.statement.find("views' speedups 1.80-2.40") != std::string::npos);
  // Tight views, and the host probe as fast around both: not explained.
  plant_views(r, {{2.1, 1.0}, {2.11, 1.0}, {2.09, 1.0}, {2.1, 1.0}}, 1e-3, 1e-3);
  const Claim tight = find(claims(r), "table1.no-speedup-above-p");
  INFO(tight.statement);
  CHECK(tight.status == ClaimStatus::Fails);
  CHECK(tight.statement.find("not explained") != std::string::npos);
  // The same tight views with the host 5% slower around the p = 1 frames: 2.1 / 1.05 = 2.0.
  plant_views(r, {{2.1, 1.0}, {2.11, 1.0}, {2.09, 1.0}, {2.1, 1.0}}, 1.05e-3, 1e-3);
  const Claim slow_host = find(claims(r), "table1.no-speedup-above-p");
  INFO(slow_host.statement);
  CHECK(slow_host.status == ClaimStatus::Holds);
  CHECK(slow_host.statement.find("1.050x as long around the p=1 frames, 2.00 corrected") != std::string::npos);
  // A steady probe, but the p = 1 frames of nine of ten views slowed by a spell the probe did
  // not see: their speedups (2.5) put the interval above 2; the fastest frames (1.0 s against
  // 0.5 s) give 2.00.
  std::vector<std::pair<double, double>> spelled(9, {1.3, 0.52});
  spelled.insert(spelled.begin(), {1.0, 0.5});
  plant_views(r, spelled, 1e-3, 1e-3);
  const Claim spell = find(claims(r), "table1.no-speedup-above-p");
  INFO(spell.statement);
  CHECK(spell.statement.find("95% interval 2.34-2.56") != std::string::npos);
  CHECK(spell.status == ClaimStatus::Holds);
  CHECK(spell.statement.find("fastest frames 1 s at p=1 and 0.5 s, a speedup of 2.00") != std::string::npos);
  // Tight views and a steady probe again, but uneven workers: the busiest swept 0.55 of the work,
  // so over the slower core alone the pair allows 1/0.45 = 2.22.
  plant_views(r, {{2.1, 1.0}, {2.11, 1.0}, {2.09, 1.0}, {2.1, 1.0}}, 1e-3, 1e-3);
  for (json& v : r["series"][0]["views"]) v["busiest_worker_share"] = {{"2", 0.55}};
  const Claim uneven = find(claims(r), "table1.no-speedup-above-p");
  INFO(uneven.statement);
  CHECK(uneven.status == ClaimStatus::Holds);
  CHECK(uneven.statement.find("the busiest worker at 0.550 of the work, 1/(1 - w) = 2.22)") != std::string::npos);
  // Nearly even workers (0.51: 2.04, 2.08 with the 2% allowance) do not cover 2.1.
  for (json& v : r["series"][0]["views"]) v["busiest_worker_share"] = {{"2", 0.51}};
  const Claim even = find(claims(r), "table1.no-speedup-above-p");
  INFO(even.statement);
  CHECK(even.status == ClaimStatus::Fails);
  CHECK(even.statement.find("1/(1 - w) = 2.04: not explained") != std::string::npos);
}

TEST_CASE("claim table1.two-processor-speedup: against the paper's cell by cell", "[claims]") {
  check_claim("table1", "table1.two-processor-speedup", table1_results(),
              [](json& x) { x["series"][0]["points"][1]["speedup"] = 1.2; }, "0.62");
}

namespace {

// Every series' four views with this busiest worker's share at p = 2.
json with_worker_shares(json r, double share) {
  for (json& s : r["series"]) {
    s["views"] = json::array();
    for (int v = 0; v < 4; ++v) s["views"].push_back({{"view", v}, {"busiest_worker_share", {{"2", share}}}});
  }
  return r;
}

}  // namespace

TEST_CASE("claim table1.two-processor-speedup-workers: speedups against the busiest worker's share", "[claims]") {
  // Even workers (0.5) and speedups 1.92-1.95: 0.96-0.98 of what they allow.
  check_claim("table1", "table1.two-processor-speedup-workers", with_worker_shares(table1_results(), 0.5),
              [](json& x) { x["series"][0]["points"][1]["speedup"] = 1.5; }, "SPX 512² 1.50, its busiest worker at 0.500");
  // A speedup under 1.8 from uneven workers: 1.62 with the busiest at 0.6 is 0.97 of 1/0.6.
  json uneven = with_worker_shares(table1_results(), 0.5);
  uneven["series"][0]["points"][1]["speedup"] = 1.62;
  for (json& v : uneven["series"][0]["views"]) v["busiest_worker_share"]["2"] = 0.6;
  const Claim c = find(find_experiment("table1").claims(uneven), "table1.two-processor-speedup-workers");
  INFO(c.statement);
  CHECK(c.status == ClaimStatus::Holds);
  CHECK(c.statement.find("0.97-0.98 on 3 cells, 0 under 0.90") != std::string::npos);
  CHECK(c.statement.find("under 1.8: SPX 512² 1.62, its busiest worker at 0.600 of the work (1/w = 1.67)") != std::string::npos);
  // The median over views: one odd view does not move it.
  uneven["series"][0]["views"][0]["busiest_worker_share"]["2"] = 0.9;
  CHECK(find(find_experiment("table1").claims(uneven), "table1.two-processor-speedup-workers").statement.find("at 0.600") !=
        std::string::npos);
  // No shares recorded (a record from before they were): not measured.
  CHECK(find(find_experiment("table1").claims(table1_results()), "table1.two-processor-speedup-workers").status ==
        ClaimStatus::NotMeasured);
}

TEST_CASE("claim table1.tets-per-second: 1024² on 16 processors against 300 thousand", "[claims]") {
  check_claim("table1", "table1.tets-per-second", table1_results(),
              [](json& x) { x["series"][1]["points"][2]["time_s"] = 44.0; }, "1.51e+05 tets/s");
}

TEST_CASE("claim table1.efficiency-16: the largest workload on 16 processors against 83%", "[claims]") {
  check_claim("table1", "table1.efficiency-16", table1_results(),
              [](json& x) { x["series"][2]["points"][2]["efficiency"] = 0.61; }, "0.61");
}

TEST_CASE("claim table1.faster-than-paper: every cell beside the paper's", "[claims]") {
  check_claim("table1", "table1.faster-than-paper", table1_results(),
              [](json& x) { x["series"][0]["points"][0]["time_s"] = 9.02; }, "2");
}

namespace {

json fig3_results() {
  auto row = [](const char* tiling, double time, json rate, double l1, double l2) {
    json r = {{"tiling", tiling}, {"time_s", time}, {"l2_miss_rate", rate}};
    if (!rate.is_null()) r["simulated"] = {{"l1_data_misses", l1}, {"l2_data_misses", l2}};
    return r;
  };
  return {{"geometry", "r12000"},
          {"cache_sim_size", 512},
          {"rows", {row("original", 3.0, 0.5, 1e6, 5e4), row("1x1", 2.5, 0.2, 1e6, 2e3), row("16x16", 1.5, 0.05, 1e6, 1e3)}},
          {"tiling_gain", {{"original_s", 3.0}, {"best_tiling", "16x16"}, {"best_tiled_s", 1.5}, {"original_over_best", 2.0}}}};
}

}  // namespace

TEST_CASE("claim fig3.tiled-faster-on-one-processor: about 50% faster than the original", "[claims]") {
  check_claim("fig3", "fig3.tiled-faster-on-one-processor", fig3_results(),
              [](json& x) { x["tiling_gain"]["original_over_best"] = 1.2; }, "1.20x faster");
}

TEST_CASE("claim fig3.l2-hit-rate: over 99% with tiling", "[claims]") {
  check_claim("fig3", "fig3.l2-hit-rate", fig3_results(), [](json& x) { x["rows"][1]["simulated"]["l2_data_misses"] = 3e4; },
              "0.9700");
}

TEST_CASE("claim fig3.miss-rate-falls: finer tiles, fewer L2 misses", "[claims]") {
  check_claim("fig3", "fig3.miss-rate-falls", fig3_results(), [](json& x) { x["rows"][2]["l2_miss_rate"] = 0.3; }, "0.3000");
}

namespace {

// Fig. 3's TLB block as fig3_tlb.cpp makes it: R12000 the headline, a second geometry beside.
json fig3_tlb_results() {
  json r = fig3_results();
  auto ratio = [](double original, const char* tiling, double tiled) {
    return json{{"original", original}, {"max", {{"tiling", tiling}, {"tiled", tiled}, {"ratio", original / tiled}}}};
  };
  r["tlb"] = {{"available", true},
              {"label", "simulated"},
              {"geometry", "r12000"},
              {"size", 256},
              {"ratio", {{"r12000", ratio(36000, "16x16", 150)}, {"skylake-4k", ratio(5000, "8x8", 500)}}}};
  return r;
}

}  // namespace

TEST_CASE("claim fig3.tlb-ratio: original/tiled TLB misses of the order of the paper's 300", "[claims]") {
  // 36000 / 150 = 240: within a factor of 3 of 300. Falsified both ways: 36000 / 2000 = 18 is
  // far below, 36000 / 4 = 9000 far above.
  check_claim("fig3", "fig3.tlb-ratio", fig3_tlb_results(),
              [](json& x) { x["tlb"]["ratio"]["r12000"]["max"] = {{"tiling", "16x16"}, {"tiled", 2000}, {"ratio", 18.0}}; },
              "a ratio of 18.0");
  check_claim("fig3", "fig3.tlb-ratio", fig3_tlb_results(),
              [](json& x) { x["tlb"]["ratio"]["r12000"]["max"] = {{"tiling", "32x32"}, {"tiled", 4}, {"ratio", 9000.0}}; },
              "a ratio of 9000.0");
  const Claim held = fig3_tlb_claim(fig3_tlb_results());
  CHECK_THAT(held.statement, Catch::Contains("r12000 geometry") && Catch::Contains("36000 for the original") &&
                                 Catch::Contains("150 at 16x16") && Catch::Contains("skylake-4k 10.0 at 8x8"));
  CHECK(held.evidence["ratio"] == 240.0);
  // Measured on a PMU machine: labelled so, no geometry named as if simulated.
  json measured = fig3_tlb_results();
  measured["tlb"]["label"] = "measured";
  measured["tlb"]["geometry"] = "measured";
  measured["tlb"]["ratio"] = {{"measured", measured["tlb"]["ratio"]["r12000"]}};
  const Claim m = fig3_tlb_claim(measured);
  CHECK(m.status == ClaimStatus::Holds);
  CHECK_THAT(m.statement, Catch::StartsWith("measured data-TLB misses") && !Catch::Contains("geometry"));
  // No TLB column, or no ratio: not measured, with the reason.
  json off = fig3_results();
  off["tlb"] = {{"available", false}, {"reason", "TLB column skipped (--no-tlb-sim)"}};
  CHECK(fig3_tlb_claim(off).status == ClaimStatus::NotMeasured);
  CHECK_THAT(fig3_tlb_claim(off).statement, Catch::Contains("--no-tlb-sim"));
  json no_ratio = fig3_tlb_results();
  no_ratio["tlb"]["ratio"]["r12000"] = nullptr;
  CHECK(fig3_tlb_claim(no_ratio).status == ClaimStatus::NotMeasured);
}

namespace {

json scheduler_series(const char* label, double s12, double s16) {
  return {{"label", label}, {"role", "post"}, {"size", 512}, {"tiling", "16x16"}, {"stand_in", false},
          {"points", {point(1, 1, 1, 1, 0, "measured"), point(12, 1 / s12, s12, s12 / 12, 0.02, "simulated"),
                      point(16, 1 / s16, s16, s16 / 16, 0.03, "simulated")}}};
}

json fig4_results() {
  return {{"series", {scheduler_series("static", 11.5, 13.0), scheduler_series("dynamic", 11.8, 15.2),
                      scheduler_series("work-stealing", 11.7, 15.0)}}};
}

json tiling_series(const char* label, double imbalance16, int tiles) {
  return {{"label", label}, {"tiles", tiles}, {"stand_in", false},
          {"points", {point(1, 1, 1, 1, 0, "measured"), point(16, 0.07, 14, 0.9, imbalance16, "simulated")}}};
}

json fig5_results() {
  return {{"series", {tiling_series("8x8", 0.2, 64), tiling_series("16x16", 0.04, 256), tiling_series("32x32", 0.01, 1024),
                      tiling_series("adaptive", 0.008, 300)}}};
}

}  // namespace

TEST_CASE("claim fig4.speedup-12: Post 512² 16x16 against the paper's 11.2", "[claims]") {
  check_claim("fig4", "fig4.speedup-12", fig4_results(), [](json& x) { x["series"][1]["points"][1]["speedup"] = 9.5; }, "9.5");
}

TEST_CASE("claim fig4.speedup-16: against the paper's 12.3", "[claims]") {
  check_claim("fig4", "fig4.speedup-16", fig4_results(), [](json& x) { x["series"][1]["points"][2]["speedup"] = 10.1; },
              "10.1");
}

TEST_CASE("claim fig4.dynamic-not-worse-than-static: the shared counter rebalances", "[claims]") {
  check_claim("fig4", "fig4.dynamic-not-worse-than-static", fig4_results(),
              [](json& x) { x["series"][0]["points"][2]["speedup"] = 15.9; }, "static round-robin 15.9");
}

TEST_CASE("claim fig5.16x16-below-5pct: imbalance with 16x16 on 16 processors", "[claims]") {
  check_claim("fig5", "fig5.16x16-below-5pct", fig5_results(), [](json& x) { x["series"][1]["points"][1]["imbalance"] = 0.08; },
              "0.080");
}

TEST_CASE("claim fig5.8x8-worst: the coarsest uniform tiling balances worst", "[claims]") {
  check_claim("fig5", "fig5.8x8-worst", fig5_results(), [](json& x) { x["series"][2]["points"][1]["imbalance"] = 0.3; },
              "32x32 0.300");
}

TEST_CASE("claim fig5.finer-balances-better: 8x8 > 16x16 > 32x32", "[claims]") {
  check_claim("fig5", "fig5.finer-balances-better", fig5_results(),
              [](json& x) { x["series"][1]["points"][1]["imbalance"] = 0.005; }, "0.005");
}

TEST_CASE("claim fig5.adaptive-against-32x32: adaptive balances as well with its tiles", "[claims]") {
  check_claim("fig5", "fig5.adaptive-against-32x32", fig5_results(),
              [](json& x) { x["series"][3]["points"][1]["imbalance"] = 0.02; }, "0.020 with 300 tiles");
}

TEST_CASE("claim simcheck.within-10pct-at-2: the simulator against 2-processor runs", "[claims]") {
  const json r = {{"checks",
                   {{{"tiling", "16x16"}, {"scheduler", "dynamic"}, {"processors", 2}, {"relative_error", -0.04},
                     {"measured_tile_cpu_s", 0.98}, {"measured_tile_wall_s", 1.0}}}}};
  check_claim("simcheck", "simcheck.within-10pct-at-2", r, [](json& x) { x["checks"][0]["relative_error"] = -0.23; },
              "within 23.0%");
}

TEST_CASE("claim simcheck.schedule-within-10pct-at-2: the schedule with the tiles' measured work rate", "[claims]") {
  const json r = {{"checks",
                   {{{"tiling", "16x16"}, {"scheduler", "dynamic"}, {"processors", 2}, {"relative_error", -0.2},
                     {"rate_corrected_error", 0.03}, {"work_rate_ratio", 1.24}, {"host_probe_ratio", 1.0},
                     {"measured_tile_cpu_s", 0.98}, {"measured_tile_wall_s", 1.0}}}}};
  // The raw check misses by 20% and says why: the tiles' own CPU time changed by 1.24x.
  const Claim raw = find(find_experiment("simcheck").claims(r), "simcheck.within-10pct-at-2");
  CHECK(raw.status == ClaimStatus::Fails);
  CHECK(raw.statement.find("took 1.24-1.24x their 1-thread CPU time") != std::string::npos);
  check_claim("simcheck", "simcheck.schedule-within-10pct-at-2", r,
              [](json& x) { x["checks"][0]["rate_corrected_error"] = 0.14; }, "within 14.0%");
}

TEST_CASE("claim adaptive.at-or-below-best-uniform: at every processor count", "[claims]") {
  const json r = {{"tolerance", 1e-3},
                  {"cases", {{{"label", "Post"}, {"size", 512}, {"wins", 63}, {"count", 63}, {"strict_wins", 60}}}}};
  check_claim("adaptive", "adaptive.at-or-below-best-uniform", r, [](json& x) { x["cases"][0]["wins"] = 61; }, "61 of 63");
}

namespace {

json policies_results() {
  auto row = [](const char* sched, double t) {
    return json{{"dataset", "post"}, {"tiling", "16x16"}, {"allocator", "pool"}, {"scheduler", sched}, {"time_s", t},
                {"image_identical", true}};
  };
  return {{"rows", {row("static", 0.40), row("dynamic", 0.39), row("work-stealing", 0.395)}}, {"images_identical", true}};
}

}  // namespace

TEST_CASE("claim policies.images-identical: every policy gives the same image", "[claims]") {
  check_claim("policies", "policies.images-identical", policies_results(),
              [](json& x) {
                x["rows"][1]["image_identical"] = false;
                x["images_identical"] = false;
              },
              "2 of 3");
}

TEST_CASE("claim policies.schedulers-close: one runtime, close frame times", "[claims]") {
  check_claim("policies", "policies.schedulers-close", policies_results(), [](json& x) { x["rows"][0]["time_s"] = 0.5; },
              "28.2%");
}

namespace {

json optics_results() {
  auto s = [](const char* name, double ns, double err, bool front) {
    return json{{"optics", name}, {"ns_per_segment", ns}, {"image_max_abs", err}, {"pareto", front}};
  };
  auto row = [](const char* dataset, const char* tf, double frame_s, double err) {
    return json{{"dataset", dataset}, {"stand_in", false}, {"transfer_function", tf}, {"frame_s", frame_s}, {"max_abs", err}};
  };
  return {{"default_optics", "linear-exact"},
          {"settings", {s("constant", 5, 0.03, true), s("linear-exact", 12, 4e-4, true), s("quadrature:4", 40, 4e-4, false)}},
          {"tf_rows",
           {row("spx", "default", 0.010, 3e-4), row("spx", "SPX.TF", 0.011, 2e-4), row("post", "default", 0.040, 5e-4),
            row("post", "upper40", 0.015, 1e-3)}}};
}

}  // namespace

TEST_CASE("claim optics.default-under-1-255: the default integrator's image error", "[claims]") {
  check_claim("optics", "optics.default-under-1-255", optics_results(),
              [](json& x) { x["settings"][1]["image_max_abs"] = 0.01; }, "1.00e-02");
}

TEST_CASE("claim optics.default-on-front: the default on the speed-error Pareto front", "[claims]") {
  check_claim("optics", "optics.default-on-front", optics_results(), [](json& x) { x["settings"][1]["pareto"] = false; },
              "12.0 ns");
}

TEST_CASE("claim optics.tf-rows-within-1-255: the default renderer on every transfer function", "[claims]") {
  check_claim("optics", "optics.tf-rows-within-1-255", optics_results(),
              [](json& x) { x["tf_rows"][3]["max_abs"] = 0.02; }, "post with upper40");
}

TEST_CASE("claim optics.many-knots-cost-little: SPX.TF within 1.2x of the default TF", "[claims]") {
  check_claim("optics", "optics.many-knots-cost-little", optics_results(),
              [](json& x) { x["tf_rows"][1]["frame_s"] = 0.05; }, "5.00x");
}

TEST_CASE("claim optics.empty-space-halves: upper40 at most half the default TF's frame", "[claims]") {
  check_claim("optics", "optics.empty-space-halves", optics_results(),
              [](json& x) { x["tf_rows"][3]["frame_s"] = 0.03; }, "0.75x");
}

TEST_CASE("every experiment's claims are tested here", "[claims]") {
  // The ids above; a claim added to an experiment without a test here fails this.
  const std::vector<std::string> tested{
      "table2.counts-as-printed", "table2.cells-by-construction", "table2.counting-rule",
      "table1.no-speedup-above-p", "table1.two-processor-speedup", "table1.two-processor-speedup-workers",
      "table1.tets-per-second", "table1.efficiency-16",
      "table1.faster-than-paper", "fig3.tiled-faster-on-one-processor", "fig3.l2-hit-rate", "fig3.miss-rate-falls", "fig3.tlb-ratio",
      "fig4.speedup-12", "fig4.speedup-16", "fig4.dynamic-not-worse-than-static", "fig5.16x16-below-5pct",
      "fig5.8x8-worst", "fig5.finer-balances-better", "fig5.adaptive-against-32x32", "simcheck.within-10pct-at-2", "simcheck.schedule-within-10pct-at-2",
      "adaptive.at-or-below-best-uniform", "policies.images-identical", "policies.schedulers-close",
      "optics.default-under-1-255", "optics.default-on-front", "optics.tf-rows-within-1-255",
      "optics.many-knots-cost-little", "optics.empty-space-halves"};
  // Each experiment's claims on empty results: every claim it can make appears, measured or not.
  for (const Experiment& e : experiment_catalog()) {
    json empty = {{"rows", json::array()}, {"series", json::array()}, {"checks", json::array()},
                  {"cases", json::array()}, {"settings", json::array()}, {"images_identical", true},
                  {"default_optics", "linear-exact"}, {"tolerance", 0.0}, {"geometry", "r12000"},
                  {"cache_sim_size", 0},
                  {"tiling_gain", {{"original_s", 1.0}, {"best_tiling", "1x1"}, {"best_tiled_s", 1.0}, {"original_over_best", 1.0}}}};
    for (const Claim& c : e.claims(empty)) {
      INFO(e.id << ": " << c.id);
      if (c.id.find(".results") != std::string::npos) continue;
      CHECK(std::find(tested.begin(), tested.end(), c.id) != tested.end());
    }
  }
}
