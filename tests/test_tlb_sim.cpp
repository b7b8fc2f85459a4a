// The TLB simulation of a program: zs-tlbgrind's output parsed and turned into the record's
// block, the tool run on synthetic patterns (the closed form plus the requests' own accesses),
// its trace checked against lackey's, and zsweep_cachesim --simulate tlb on a small render.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include "counters/lackey_trace.hpp"
#include "counters/tlb_profile.hpp"
#include "reports/lib/report_schema.hpp"
#include "test_support.hpp"

using namespace zs;

namespace {

// What the tool writes for two geometries (valgrind 3.19, a 4x4 render).
const char* const kOutput = R"({"tool": "zs-tlbgrind", "regions": 1, "geometries": [
  {"name": "r12000", "accesses": 1000, "translations": 1003, "levels": [{"lookups": 1003, "misses": 40}], "tiles": {"count": 16, "misses_sum": 32, "misses_min": 1, "misses_max": 4, "first_level_misses_sum": 32}},
  {"name": "skylake-4k", "accesses": 1000, "translations": 1003, "levels": [{"lookups": 1003, "misses": 90}, {"lookups": 90, "misses": 70}], "tiles": {"count": 16, "misses_sum": 60, "misses_min": 2, "misses_max": 9, "first_level_misses_sum": 80}}
]}
)";

std::vector<TlbGeometry> all_geometries() { return tlb_geometries(); }

}  // namespace

TEST_CASE("zs-tlbgrind output parses into counts per geometry", "[counters][tlb]") {
  const std::vector<TlbCounts> c = parse_tlbgrind_output(kOutput);
  REQUIRE(c.size() == 2);
  CHECK(c[0].geometry == "r12000");
  CHECK(c[0].misses() == 40);
  CHECK(c[1].levels.size() == 2);
  CHECK(c[1].levels[0].misses == 90);
  CHECK(c[1].misses() == 70);  // the last level: page walks
  CHECK(c[1].tiles == 16);
  CHECK(c[1].tile_misses_max == 9);
  CHECK_THROWS_WITH(parse_tlbgrind_output("{"), Catch::Contains("not JSON"));
  CHECK_THROWS_WITH(parse_tlbgrind_output(R"({"tool": "lackey"})"), Catch::Contains("not zs-tlbgrind"));
  CHECK_THROWS_WITH(parse_tlbgrind_output(R"({"tool": "zs-tlbgrind", "geometries": [{"name": "x", "accesses": 1}]})"),
                    Catch::Contains("translations"));
  CHECK_THROWS_WITH(
      parse_tlbgrind_output(R"({"tool": "zs-tlbgrind", "geometries": [{"name": "x", "accesses": 1, "translations": 1, "levels": []}]})"),
      Catch::Contains("no levels"));
}

TEST_CASE("TLB profile JSON: simulated, the geometry named, per-tile figures; a failure is a reason", "[counters][tlb]") {
  TlbProfile p;
  p.available = true;
  p.counts = parse_tlbgrind_output(kOutput);
  const nlohmann::json j = tlb_profile_json(p, tlb_geometry("skylake-4k"));
  CHECK(j["source"] == "tlb-sim");
  CHECK(j["label"] == "simulated");
  CHECK(j["geometry"]["name"] == "skylake-4k");
  CHECK(j["tlb_data_misses"] == 70);
  CHECK(j["first_level_misses"] == 90);
  CHECK(j["tiles"]["misses_mean"] == 60.0 / 16);
  CHECK(j["levels"][1]["lookups"] == 90);
  const nlohmann::json missing = tlb_profile_json(p, tlb_geometry("skylake-2m"));
  CHECK(missing["available"] == false);
  CHECK_THAT(missing["reason"].get<std::string>(), Catch::Contains("skylake-2m"));

  TlbProfileRequest req;
  req.tool_lib = "/nonexistent";
  req.program = "/bin/true";
  req.geometries = {tlb_geometry("r12000")};
  const TlbProfile none = run_tlb_profile(req);
  CHECK_FALSE(none.available);
  CHECK_THAT(none.reason, Catch::Contains("not built"));
  CHECK(tlb_profile_json(none, req.geometries[0])["available"] == false);
}

TEST_CASE("lackey lines: loads, stores and modifies are accesses; the rest is skipped", "[counters][tlb]") {
  TlbModel t(tlb_geometry("r12000"));
  LackeyReplay tally;
  const std::vector<zs_tlb*> models{&*t};
  CHECK(feed_lackey_line("I  0400d7d4,8", models, tally));
  CHECK(feed_lackey_line(" L 1ffefffd28,8", models, tally));
  CHECK(feed_lackey_line(" S 1ffefffd30,8", models, tally));
  CHECK(feed_lackey_line(" M 04f6b868,4", models, tally));
  CHECK(feed_lackey_line("==4242== Counted 1 call to main()", models, tally));
  CHECK_FALSE(feed_lackey_line(" L zz,8", models, tally));
  CHECK(tally.data_lines == 3);
  CHECK(tally.instruction_lines == 1);
  CHECK(tally.other_lines == 1);
  CHECK(zs_tlb_misses(&*t) == 2);  // the stack pair and the heap pair
}

#ifdef ZS_TLBGRIND_LIB
#ifdef ZS_TLB_PATTERN_EXE
TEST_CASE("zs-tlbgrind: a program's page-strided and sequential reads give the closed form", "[counters][tlb]") {
  const auto dir = test::scratch_dir("tlbgrind-pattern");
  auto run = [&](const std::vector<std::string>& args, const std::string& tag) {
    TlbProfileRequest req;
    req.tool_lib = default_tlbgrind_lib();
    req.program = ZS_TLB_PATTERN_EXE;
    req.program_args = args;
    req.geometries = all_geometries();
    req.work_dir = dir.string();
    req.tag = tag;
    const TlbProfile p = run_tlb_profile(req);
    INFO("reason: " << p.reason);
    REQUIRE(p.available);
    return p;
  };
  // Besides the pattern's reads the region holds the requests' own accesses to one stack page:
  // one just after START (before the pattern) and a few in STOP's argument block (after it), 8
  // in all. So the stack's entry is filled first; it is evicted, and misses once more at STOP,
  // exactly when the pattern overflows the TLB (LRU), and it never shares an entry with it.
  const std::uint64_t requests = 8;
  const int passes = 5;
  // 130 pages 16 KiB apart: 65 R12000 pairs, one more than its 64 entries, so every pass misses
  // on each; 130 distinct 4 KiB pages, at most 5 per STLB set (the stride sends them to 32 of its
  // 128 sets): compulsory walks only; 2.03 MiB from a 2 MiB boundary: 2 huge pages.
  const TlbProfile over = run({"strided", "130", "16384", std::to_string(passes)}, "over");
  CHECK(over.find("r12000")->accesses == 130 * passes + requests);
  CHECK(over.find("r12000")->misses() == 1 + 65 * passes + 1);
  CHECK(over.find("skylake-4k")->misses() == 1 + 130);
  CHECK(over.find("skylake-4k")->levels[0].misses >= 130 * passes);  // 4 L1 sets of 4 ways for 130 pages
  CHECK(over.find("skylake-2m")->misses() == 1 + 2);
  // 126 pages: 63 pairs and the stack's entry fill the 64 entries exactly: compulsory misses only.
  const TlbProfile fit = run({"strided", "126", "16384", std::to_string(passes)}, "fit");
  CHECK(fit.find("r12000")->misses() == 1 + 63);
  // 128 pages: 64 pairs, and the stack's entry makes 65: the first pass evicts the stack's entry
  // (LRU) and the pairs then fit for the remaining passes; STOP misses on the stack once more.
  const TlbProfile full = run({"strided", "128", "16384", std::to_string(passes)}, "full");
  CHECK(full.find("r12000")->misses() == 1 + 64 + 1);
  // 3 MiB read sequentially: 96 pairs (the stack's entry evicted), 768 pages (at most 7 entries
  // per STLB set with the stack's), 2 huge pages.
  const TlbProfile seq = run({"sequential", std::to_string(3 << 20)}, "sequential");
  CHECK(seq.find("r12000")->misses() == 1 + (3 << 20) / 32768 + 1);
  CHECK(seq.find("skylake-4k")->misses() == 1 + (3 << 20) / 4096);
  CHECK(seq.find("skylake-2m")->misses() == 1 + 2);
  CHECK(seq.find("r12000")->accesses == (3 << 20) / 8 + requests);
}
#endif

TEST_CASE("zs-tlbgrind sees the data accesses lackey prints: the same misses, level by level", "[counters][tlb]") {
  const auto dir = test::scratch_dir("tlbgrind-lackey");
  // A whole small program from its first instruction (lackey cannot start later): the dynamic
  // loader and the C library's start-up, some 10^5 accesses.
  TlbProfileRequest req;
  req.tool_lib = default_tlbgrind_lib();
  req.program = "/bin/true";
  req.geometries = all_geometries();
  req.tool_args = {"--zs-from-start=yes"};
  req.work_dir = dir.string();
  req.tag = "true";
  const TlbProfile tool = run_tlb_profile(req);
  INFO("reason: " << tool.reason);
  REQUIRE(tool.available);

  std::vector<TlbModel> models;
  std::vector<zs_tlb*> ptrs;
  for (const TlbGeometry& g : all_geometries()) models.emplace_back(g);
  for (TlbModel& m : models) ptrs.push_back(&*m);
  const LackeyReplay lackey = replay_lackey_trace({"/bin/true"}, ptrs);
  INFO("lackey: " << lackey.reason);
  REQUIRE(lackey.ok);
  REQUIRE(lackey.data_lines > 10000);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const TlbCounts& c = *tool.find(all_geometries()[i].name);
    INFO(c.geometry);
    REQUIRE(c.levels.size() == models[i]->levels);
    for (std::size_t l = 0; l < c.levels.size(); ++l) CHECK(c.levels[l].misses == models[i]->level[l].misses);
    // Lackey prints a load and a store of one address as one M line; the tool counts both.
    CHECK(c.accesses >= lackey.data_lines);
  }
}

#ifdef ZS_CACHESIM_EXE
TEST_CASE("zsweep_cachesim --simulate tlb: a small render's misses per frame and per tile", "[counters][tlb][valgrind]") {
  const auto dir = test::scratch_dir("cachesim-tlb");
  const std::string out = (dir / "tlb.json").string();
  const int rc = std::system((std::string(ZS_CACHESIM_EXE) + " gaussians:8 --size 32 --runs original,4x4 --simulate tlb "
                              "--repeat 1 --out " + out + " > /dev/null 2>&1")
                                 .c_str());
  REQUIRE(rc == 0);
  std::ifstream in(out);
  const nlohmann::json record = nlohmann::json::parse(in);
  // A record through the project's writer: its kind, provenance, no absolute path, valid.
  CHECK(record["kind"] == "cache-simulation");
  CHECK(record["context"]["build"]["revision"].get<std::string>().size() == 40);
  CHECK(reports::validate_report(record).empty());
  const nlohmann::json& j = record["results"];
  REQUIRE(j["tlb_geometries"].contains("r12000"));
  REQUIRE(j["runs"].size() == 2);
  for (const nlohmann::json& r : j["runs"]) {
    INFO(r["run"]);
    CHECK_FALSE(r.contains("simulated"));  // no callgrind run was asked for
    for (const char* g : {"r12000", "skylake-4k", "skylake-2m"}) {
      const nlohmann::json& t = r["simulated_tlb"][g];
      REQUIRE(t["available"] == true);
      CHECK(t["image_hash_matches"] == true);
      CHECK(t["tlb_data_misses"].get<std::uint64_t>() > 0);
      CHECK(t["first_level_misses"].get<std::uint64_t>() >= t["tlb_data_misses"].get<std::uint64_t>());
      CHECK(t["tiles"]["count"] == r["tiles"]);
      CHECK(t["tiles"]["misses_sum"].get<std::uint64_t>() <= t["tlb_data_misses"].get<std::uint64_t>());
    }
  }
  CHECK(j["runs"][0]["tiles"] == 1);  // the original's one "tile" is the screen
  CHECK(j["runs"][1]["tiles"] == 16);
}
#endif
#endif
