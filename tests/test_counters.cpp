// Counters: the PAPI backend tells a missing PMU apart from real counts, the null and clock
// backends, merging, region bookkeeping across threads, derived metrics and the JSON shape.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#if ZS_HAVE_PAPI
#include <papi.h>
#endif

#include "counters/counters_json.hpp"
#include "counters/derived_metrics.hpp"
#include "counters/region_counters.hpp"
#include "counters/thread_counters.hpp"

using namespace zs;

namespace {

// Work the compiler cannot drop, so an instruction counter must move.
std::uint64_t busy_loop(int n) {
  volatile std::uint64_t sum = 0;
  for (int i = 0; i < n; ++i) sum = sum + static_cast<std::uint64_t>(i) * 2654435761u;
  return sum;
}

#if ZS_HAVE_PAPI
// Every text PAPI itself can give: its error strings and its components' disabled reasons.
std::vector<std::string> papi_texts() {
  std::vector<std::string> t;
  for (int code = -1; code > -PAPI_NUM_ERRORS; --code)
    if (const char* s = PAPI_strerror(code)) t.emplace_back(s);
  for (int c = 0; c < PAPI_num_components(); ++c)
    if (const PAPI_component_info_t* info = PAPI_get_component_info(c); info && info->disabled_reason[0])
      t.emplace_back(info->disabled_reason);
  return t;
}

bool contains_papi_text(const std::string& s) {
  for (const std::string& t : papi_texts())
    if (!t.empty() && s.find(t) != std::string::npos) return true;
  return false;
}
#endif

}  // namespace

TEST_CASE("PAPI backend: real counts where a PMU exists, PAPI's reason where none does", "[counters]") {
  const CounterSpec spec;  // the default five events
  REQUIRE(spec.events == std::vector<std::string>{"PAPI_L1_DCM", "PAPI_L2_DCM", "PAPI_TLB_DM", "PAPI_TOT_CYC", "PAPI_TOT_INS"});
  const CounterAvailability a = probe_counters(spec);
  CHECK(a.source == "papi");
  // Every requested event is either active or listed missing, once.
  CHECK(a.active_events.size() + a.missing_events.size() == spec.events.size());
  for (const std::string& e : spec.events) {
    const auto active = std::count(a.active_events.begin(), a.active_events.end(), e);
    const auto missing = std::count_if(a.missing_events.begin(), a.missing_events.end(), [&](auto& m) { return m.first == e; });
    CHECK(active + missing == 1);
  }

  ThreadCounters tc(spec);
  REQUIRE(tc.availability().available == a.available);
  // Long enough (tens of ms) that even a multiplexed set gives every event a time slice.
  const int iterations = a.available ? 20'000'000 : 1000;
  tc.start();
  const std::uint64_t work = busy_loop(iterations);
  const CounterValues v = tc.stop();
  CHECK(work != 1);  // keeps the loop's result alive
  const nlohmann::json j = counters_json(a, v);
  CHECK(j["available"] == a.available);
  CHECK(j["source"] == "papi");

  if (a.available) {
    INFO("counters available: " << j.dump());
    CHECK(a.reason.empty());
    REQUIRE(v.size() == a.active_events.size());
    for (std::size_t i = 0; i < v.size(); ++i) CHECK(v[i].first == a.active_events[i]);
    if (const auto ins = find_counter(v, "PAPI_TOT_INS")) {
      CHECK(*ins > static_cast<std::uint64_t>(iterations));  // at least one instruction per iteration
      CHECK(j["instructions"] == *ins);
    } else {
      CHECK(std::count_if(a.missing_events.begin(), a.missing_events.end(), [](auto& m) { return m.first == "PAPI_TOT_INS"; }) == 1);
    }
    CHECK(tc.read() == v);
  } else {
    INFO("counters unavailable: " << j.dump());
    REQUIRE_FALSE(a.reason.empty());
    CHECK(a.active_events.empty());
    REQUIRE(a.missing_events.size() == spec.events.size());
    for (std::size_t i = 0; i < spec.events.size(); ++i) {
      CHECK(a.missing_events[i].first == spec.events[i]);
      CHECK_FALSE(a.missing_events[i].second.empty());
    }
#if ZS_HAVE_PAPI
    CHECK(contains_papi_text(a.reason));
    if (a.hardware_counters) CHECK(j["hardware_counters"] == *a.hardware_counters);
    for (const auto& [name, why] : a.missing_events) CHECK(contains_papi_text(why));
#endif
    CHECK(v.empty());  // no sentinel values, just nothing
    CHECK(tc.read().empty());
    CHECK_FALSE(j.contains("values"));
    CHECK_FALSE(j.contains("l2_data_hit_rate"));
    CHECK(j["reason"] == a.reason);
    REQUIRE(j["missing_events"].size() == spec.events.size());
    for (const std::string& e : spec.events) CHECK(j["missing_events"].contains(e));
  }
}

TEST_CASE("PAPI backend: an unknown event name is listed missing on any machine", "[counters]") {
  const CounterSpec spec = CounterSpec::parse_events("PAPI_TOT_INS,ZS_NO_SUCH_EVENT");
  REQUIRE(spec.events == std::vector<std::string>{"PAPI_TOT_INS", "ZS_NO_SUCH_EVENT"});
  const CounterAvailability a = probe_counters(spec);
  CHECK(std::find(a.active_events.begin(), a.active_events.end(), "ZS_NO_SUCH_EVENT") == a.active_events.end());
  const auto m = std::find_if(a.missing_events.begin(), a.missing_events.end(),
                              [](auto& e) { return e.first == "ZS_NO_SUCH_EVENT"; });
  REQUIRE(m != a.missing_events.end());
  CHECK_FALSE(m->second.empty());
}

TEST_CASE("event lists parse, drop repeats and reject empty names", "[counters]") {
  CHECK(CounterSpec::parse_events("PAPI_L1_DCM,PAPI_L1_DCM,PAPI_TOT_CYC").events ==
        std::vector<std::string>{"PAPI_L1_DCM", "PAPI_TOT_CYC"});
  CHECK(CounterSpec::parse_events("X", CounterBackend::Null).backend == CounterBackend::Null);
  CHECK_THROWS_AS(CounterSpec::parse_events(""), std::invalid_argument);
  CHECK_THROWS_AS(CounterSpec::parse_events("A,,B"), std::invalid_argument);
  CHECK_THROWS_AS(CounterSpec::parse_events("A,"), std::invalid_argument);
}

TEST_CASE("null backend: start, stop and read work and count nothing", "[counters]") {
  CounterSpec spec;
  spec.backend = CounterBackend::Null;
  ThreadCounters tc(spec);
  const CounterAvailability& a = tc.availability();
  CHECK_FALSE(a.available);
  CHECK(a.source == "null");
  CHECK_FALSE(a.reason.empty());
  REQUIRE(a.missing_events.size() == spec.events.size());
  for (int r = 0; r < 3; ++r) {
    tc.start();
    CHECK(tc.stop().empty());
  }
  CHECK(tc.read().empty());
  tc.reset();
  CHECK(tc.read().empty());
  CHECK(probe_counters(spec).source == "null");
  CHECK(counters_json(a)["source"] == "null");
}

TEST_CASE("merging sums per event and drops an event missing from any part", "[counters]") {
  const CounterValues a{{"PAPI_L1_DCM", 10}, {"PAPI_L2_DCM", 3}, {"PAPI_TOT_INS", 100}};
  const CounterValues b{{"PAPI_L1_DCM", 5}, {"PAPI_TOT_INS", 50}};
  const CounterValues c{{"PAPI_TOT_INS", 7}, {"PAPI_L1_DCM", 1}};
  CHECK(merge_counter_values({a, b, c}) == CounterValues{{"PAPI_L1_DCM", 16}, {"PAPI_TOT_INS", 157}});
  CHECK(merge_counter_values({a}) == a);
  CHECK(merge_counter_values({}).empty());
  CHECK(merge_counter_values({a, {}}).empty());
  CHECK(find_counter(a, "PAPI_L2_DCM") == std::optional<std::uint64_t>(3));
  CHECK_FALSE(find_counter(b, "PAPI_L2_DCM"));
  CounterTotal t;
  CHECK_FALSE(t.any());
  t.add(a);
  t.add(b);
  CHECK(t.any());
  CHECK(t.values() == CounterValues{{"PAPI_L1_DCM", 15}, {"PAPI_TOT_INS", 150}});
}

TEST_CASE("derived metrics: the paper's L2 hit rate, misses per 1,000 instructions, TLB misses per tile", "[counters]") {
  using U = std::optional<std::uint64_t>;
  CHECK(l2_data_hit_rate(U(1024), U(16)) == 0.984375);  // 1 - 16/1024, exact in binary
  CHECK(l2_data_miss_rate(U(1024), U(16)) == 0.015625);
  CHECK(l2_data_hit_rate(U(8), U(8)) == 0.0);
  CHECK_FALSE(l2_data_hit_rate(U(0), U(0)));
  CHECK_FALSE(l2_data_hit_rate(U(0), U(5)));
  CHECK_FALSE(l2_data_miss_rate(U(0), U(0)));
  CHECK_FALSE(l2_data_hit_rate(std::nullopt, U(5)));
  CHECK_FALSE(l2_data_hit_rate(U(5), std::nullopt));
  CHECK(misses_per_kilo_instruction(U(3), U(1500)) == 2.0);
  CHECK(misses_per_kilo_instruction(U(0), U(1500)) == 0.0);
  CHECK_FALSE(misses_per_kilo_instruction(U(3), U(0)));
  CHECK_FALSE(misses_per_kilo_instruction(std::nullopt, U(10)));
  CHECK(tlb_misses_per_tile(U(300), 4) == 75.0);
  CHECK_FALSE(tlb_misses_per_tile(U(300), 0));
  CHECK_FALSE(tlb_misses_per_tile(std::nullopt, 4));

  const MemoryCounts m = memory_counts_from_papi({{"PAPI_L1_DCM", 1024}, {"PAPI_L2_DCM", 16}, {"PAPI_TOT_INS", 4096}});
  CHECK(m.l1_data_misses == U(1024));
  CHECK(m.l2_data_misses == U(16));
  CHECK(m.instructions == U(4096));
  CHECK_FALSE(m.tlb_data_misses);
  CHECK_FALSE(m.cycles);
}

TEST_CASE("counters JSON: values and derived fields only when available, missing events by name", "[counters]") {
  CounterAvailability a;
  a.available = true;
  a.source = "papi";
  a.active_events = {"PAPI_L1_DCM", "PAPI_L2_DCM", "PAPI_TLB_DM"};
  a.missing_events = {{"PAPI_TOT_INS", "Event does not exist"}};
  const nlohmann::json j = counters_json(a, {{"PAPI_L1_DCM", 1024}, {"PAPI_L2_DCM", 16}, {"PAPI_TLB_DM", 40}}, 8);
  CHECK(j["available"] == true);
  CHECK_FALSE(j.contains("reason"));
  CHECK(j["values"]["PAPI_L1_DCM"] == 1024);
  CHECK(j["l1_data_misses"] == 1024);
  CHECK(j["l2_data_misses"] == 16);
  CHECK(j["l2_data_hit_rate"] == 0.984375);
  CHECK(j["tlb_data_misses_per_tile"] == 5.0);
  CHECK(j["missing_events"]["PAPI_TOT_INS"] == "Event does not exist");
  CHECK_FALSE(j.contains("instructions"));  // absent, not a sentinel
  CHECK_FALSE(j.contains("l1_data_misses_per_kilo_instruction"));

  CounterAvailability off;
  off.source = "papi";
  off.reason = "perf_event component disabled: Error libpfm4 no default PMU found";
  off.missing_events = {{"PAPI_L1_DCM", "Component containing event is disabled"}};
  const nlohmann::json k = counters_json(off, {{"PAPI_L1_DCM", 5}});
  CHECK(k["available"] == false);
  CHECK(k["reason"] == off.reason);
  CHECK_FALSE(k.contains("values"));
  CHECK_FALSE(k.contains("l1_data_misses"));
}

TEST_CASE("region counters: frames, nested tiles and worker threads, ordered like Frame::tiles", "[counters]") {
  CounterSpec spec = CounterSpec::parse_events("WALL_NS,THREAD_CPU_NS,PAPI_TOT_INS", CounterBackend::Clock);
  RegionCounters rc(spec);
  REQUIRE(rc.active());
  CHECK(rc.availability().active_events == std::vector<std::string>{"WALL_NS", "THREAD_CPU_NS"});
  REQUIRE(rc.availability().missing_events.size() == 1);
  CHECK(rc.availability().missing_events[0].first == "PAPI_TOT_INS");

  auto tile = [&](int worker, PixelRect r) {
    TileRecord rec;
    rec.rect = r;
    rec.worker = worker;
    RegionCounters::tile_begin_hook(&rc, worker);
    busy_loop(200'000);
    RegionCounters::tile_end_hook(&rc, worker, rec);
  };
  rc.begin_frame();
  busy_loop(100'000);
  tile(0, {32, 0, 64, 32});  // on the calling thread, inside its frame
  std::thread other([&] {
    tile(1, {0, 32, 32, 64});
    tile(1, {0, 0, 32, 32});
  });
  other.join();
  const FrameCounters f = rc.end_frame();
  CHECK(f.tiles_counted == 3);

  const std::vector<TileCounters> tiles = rc.tiles();
  REQUIRE(tiles.size() == 3);
  CHECK((tiles[0].rect.x0 == 0 && tiles[0].rect.y0 == 0 && tiles[0].worker == 1));
  CHECK((tiles[1].rect.x0 == 32 && tiles[1].rect.y0 == 0 && tiles[1].worker == 0));
  CHECK((tiles[2].rect.x0 == 0 && tiles[2].rect.y0 == 32));
  for (const TileCounters& t : tiles) {
    REQUIRE(t.values.size() == 2);
    CHECK(*find_counter(t.values, "WALL_NS") > 0);
  }
  const CounterValues sum = merge_counter_values({tiles[0].values, tiles[1].values, tiles[2].values});
  CHECK(rc.tile_totals() == sum);
  CHECK(f.tiles == sum);
  // The calling thread's frame holds its own tile; the frame adds the other thread's two.
  const std::uint64_t own_tile = *find_counter(tiles[1].values, "THREAD_CPU_NS");
  const std::uint64_t calling = *find_counter(f.calling_thread, "THREAD_CPU_NS");
  CHECK(calling >= own_tile);
  CHECK(*find_counter(f.frame, "THREAD_CPU_NS") ==
        calling + *find_counter(tiles[0].values, "THREAD_CPU_NS") + *find_counter(tiles[2].values, "THREAD_CPU_NS"));

  rc.begin_frame();  // a new frame forgets the old tiles
  CHECK(rc.tiles().empty());
  CHECK(rc.end_frame().tiles_counted == 0);
}

TEST_CASE("region counters: with nothing countable every hook is a no-op", "[counters]") {
  CounterSpec spec;
  spec.backend = CounterBackend::Null;
  RegionCounters rc(spec);
  CHECK_FALSE(rc.active());
  rc.begin_frame();
  TileRecord rec;
  RegionCounters::tile_begin_hook(&rc, 0);
  RegionCounters::tile_end_hook(&rc, 0, rec);
  const FrameCounters f = rc.end_frame();
  CHECK(f.calling_thread.empty());
  CHECK(f.frame.empty());
  CHECK(f.tiles_counted == 0);
  CHECK(rc.tiles().empty());
}
