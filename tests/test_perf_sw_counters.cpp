// Linux software events: the perf-sw backend of one thread, and ProcessCounters of the whole
// process, each checked against what the kernel reports independently (getrusage) around the
// same region, and against work whose counts are known (pages touched, sleeps, forced moves
// between CPUs, CPU time).
#include <catch2/catch.hpp>

#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

#include "counters/counters_json.hpp"
#include "counters/perf_sw_events.hpp"
#include "counters/process_counters.hpp"
#include "counters/region_counters.hpp"
#include "counters/thread_counters.hpp"
#include "zsweep/core/thread_cpu_clock.hpp"
#include "test_support.hpp"

using namespace zs;

namespace {

constexpr std::size_t kPage = 4096;

struct Usage {
  std::uint64_t faults, switches;
};

Usage thread_usage() {
  rusage r{};
  getrusage(RUSAGE_THREAD, &r);
  return {static_cast<std::uint64_t>(r.ru_minflt + r.ru_majflt), static_cast<std::uint64_t>(r.ru_nvcsw + r.ru_nivcsw)};
}

// Fresh anonymous memory of `pages` pages, aligned to 2 MiB so huge pages can back all of it.
struct FreshPages {
  char* base = nullptr;
  std::size_t bytes = 0, mapped = 0;
  void* map = nullptr;

  FreshPages(std::size_t pages, bool huge) : bytes(pages * kPage), mapped(bytes + (2u << 20)) {
    map = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    REQUIRE(map != MAP_FAILED);
    const auto a = (reinterpret_cast<std::uintptr_t>(map) + (2u << 20) - 1) & ~std::uintptr_t((2u << 20) - 1);
    base = reinterpret_cast<char*>(a);
    madvise(base, bytes, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  }
  ~FreshPages() { munmap(map, mapped); }
  void touch() {
    for (std::size_t i = 0; i < bytes; i += kPage) static_cast<volatile char*>(base)[i] = 1;
  }
};

std::uint64_t value(const CounterValues& v, const char* name) {
  const auto x = find_counter(v, name);
  INFO(name);
  REQUIRE(x);
  return *x;
}

void pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  REQUIRE(sched_setaffinity(0, sizeof set, &set) == 0);
}

}  // namespace

TEST_CASE("perf-sw backend: every Linux software event counts on this thread, by source", "[counters]") {
  ThreadCounters tc(CounterSpec{perf_software_event_names(), CounterBackend::PerfSoftware});
  const CounterAvailability& a = tc.availability();
  INFO(counters_json(a).dump());
  REQUIRE(a.available);  // no PMU needed: the kernel counts software events itself
  CHECK(a.source == "perf-sw");
  CHECK(a.active_events.size() + a.missing_events.size() == perf_software_event_names().size());
  REQUIRE(a.event_sources.size() == a.active_events.size());
  for (const std::string& s : a.event_sources) CHECK(s.rfind("perf software", 0) == 0);
  const CounterAvailability bad = probe_counters(CounterSpec::parse_events("minor-faults,cycles", CounterBackend::PerfSoftware));
  CHECK(bad.active_events == std::vector<std::string>{"minor-faults"});
  REQUIRE(bad.missing_events.size() == 1);
  CHECK(bad.missing_events[0].first == "cycles");
  CHECK(counter_backend_name(parse_counter_backend("perf-sw")) == "perf-sw");
  CHECK_THROWS_AS(parse_counter_backend("perf"), std::invalid_argument);
}

TEST_CASE("perf-sw backend: N fresh pages fault between N/512 and N + slack, within 1% of getrusage", "[counters][process-exact]") {
  ThreadCounters tc(CounterSpec{perf_software_event_names(), CounterBackend::PerfSoftware});
  REQUIRE(tc.availability().available);
  tc.start();  // a first region, so the backend's own buffers are allocated before the measured one
  tc.stop();
  constexpr std::size_t kPages = 16384;  // 64 MiB
  for (const bool huge : {false, true}) {
    INFO((huge ? "MADV_HUGEPAGE" : "MADV_NOHUGEPAGE") << ", " << kPages << " pages");
    FreshPages mem(kPages, huge);
    const Usage u0 = thread_usage();
    tc.start();
    mem.touch();
    const CounterValues v = tc.stop();
    const Usage u1 = thread_usage();
    const std::uint64_t minor = value(v, "minor-faults"), major = value(v, "major-faults");
    const std::uint64_t faults = minor + major, independent = u1.faults - u0.faults;
    INFO("perf " << faults << " faults, getrusage " << independent);
    CHECK(value(v, "page-faults") == faults);
    CHECK(faults >= kPages / 512);
    CHECK(faults <= kPages + 16);
    CHECK(std::llabs(static_cast<long long>(faults) - static_cast<long long>(independent)) <= independent / 100);
  }
}

TEST_CASE("perf-sw backend: context switches, migrations and task-clock against known work", "[counters]") {
  ThreadCounters tc(CounterSpec{perf_software_event_names(), CounterBackend::PerfSoftware});
  REQUIRE(tc.availability().available);
  const bool kernel_level = tc.availability().event_sources.front() == "perf software";
  tc.start();
  tc.stop();

  // Sleeping switches out at least once per sleep.
  const Usage u0 = thread_usage();
  tc.start();
  for (int i = 0; i < 20; ++i) usleep(200);
  CounterValues v = tc.stop();
  const Usage u1 = thread_usage();
  if (kernel_level) {
    const std::uint64_t cs = value(v, "context-switches"), independent = u1.switches - u0.switches;
    CHECK(cs >= 10);  // a sleep whose timer expires before the thread blocks does not switch
    CHECK(std::llabs(static_cast<long long>(cs) - static_cast<long long>(independent)) <= 2);
  } else {
    CHECK_FALSE(find_counter(v, "context-switches"));  // missing, not a 0 read at user level
  }

  // Pinning to another CPU moves the thread there at once.
  const std::vector<int> cpus = test::allowed_cpus();
  REQUIRE_FALSE(cpus.empty());
  tc.start();
  for (int i = 0; i < 10; ++i) pin(cpus[static_cast<std::size_t>(i) % cpus.size()]);
  v = tc.stop();
  cpu_set_t all;
  CPU_ZERO(&all);
  for (int c : cpus) CPU_SET(c, &all);
  sched_setaffinity(0, sizeof all, &all);
  if (kernel_level) {
    if (cpus.size() >= 2) CHECK(value(v, "cpu-migrations") >= 9);
    else CHECK(value(v, "cpu-migrations") == 0);
  }

  // task-clock is the thread's CPU time, give or take interrupt time: the kernel's thread clock
  // leaves it out (IRQ time accounting), task-clock does not (+0.3% seen here on a loaded VM).
  const std::uint64_t cpu0 = thread_cpu_ns();
  tc.start();
  volatile std::uint64_t sink = 0;
  for (std::uint64_t i = 0; i < 60'000'000; ++i) sink = sink + i;
  v = tc.stop();
  const std::uint64_t cpu = thread_cpu_ns() - cpu0, task = value(v, "task-clock");
  CHECK(std::llabs(static_cast<long long>(task) - static_cast<long long>(cpu)) <= static_cast<long long>(cpu / 50 + 200'000));
}

TEST_CASE("ProcessCounters: faults of every thread, against getrusage(RUSAGE_SELF); threads started inside noted",
          "[counters][process-exact]") {
  constexpr std::size_t kPages = 8192;
  // Two threads that exist before the region and fault inside it.
  std::atomic<int> go{0};
  std::vector<std::unique_ptr<FreshPages>> mem;
  for (int i = 0; i < 2; ++i) mem.push_back(std::make_unique<FreshPages>(kPages, false));
  std::vector<std::thread> workers;
  for (int i = 0; i < 2; ++i)
    workers.emplace_back([&, i] {
      while (go.load() == 0) std::this_thread::yield();
      mem[static_cast<std::size_t>(i)]->touch();
    });
  ProcessCounters pc;
  go = 1;
  for (std::thread& t : workers) t.join();
  const ProcessCounts c = pc.end();
  INFO(process_counts_json(c).dump());
  REQUIRE(c.availability.available);
  CHECK(c.threads_counted >= 3);
  CHECK(c.threads_started_inside == 0);
  CHECK(c.perf_complete());
  const std::uint64_t faults = value(c.perf, "minor-faults") + value(c.perf, "major-faults");
  const std::uint64_t independent = c.rusage.minor_faults + c.rusage.major_faults;
  CHECK(faults >= 2 * kPages / 512);
  CHECK(faults <= 2 * kPages + 64);
  CHECK(std::llabs(static_cast<long long>(faults) - static_cast<long long>(independent)) <= independent / 100);
  CHECK(c.page_faults() == faults);
  CHECK(c.cpu_migrations().has_value());
  const nlohmann::json j = process_counts_json(c);
  CHECK(j["source"] == "perf software");
  CHECK(j["page_faults"] == faults);
  CHECK(j.contains("cpu_migrations"));

  // A thread started inside the region is not in the perf counts: the kernel's totals stand in,
  // and migrations (which only perf counts) are absent.
  FreshPages late(kPages, false);
  ProcessCounters pc2;
  std::atomic<bool> done{false};
  std::thread t([&] {
    late.touch();
    done = true;
    while (done.load()) std::this_thread::yield();  // alive at end()
  });
  while (!done.load()) std::this_thread::yield();
  const ProcessCounts d = pc2.end();
  done = false;
  t.join();
  CHECK(d.threads_started_inside == 1);
  CHECK_FALSE(d.perf_complete());
  CHECK(d.page_faults() == d.rusage.minor_faults + d.rusage.major_faults);
  CHECK(d.page_faults() >= kPages / 512);
  CHECK_FALSE(d.cpu_migrations());
  CHECK(process_counts_json(d)["source"] == "getrusage");
}

TEST_CASE("perf-sw backend through RegionCounters: a frame's faults include its tiles on every thread", "[counters][process-exact]") {
  RegionCounters rc(CounterSpec{{"minor-faults", "task-clock"}, CounterBackend::PerfSoftware});
  REQUIRE(rc.active());
  constexpr std::size_t kPages = 2048;
  FreshPages a(kPages, false), b(kPages, false);
  rc.begin_frame();
  RegionCounters::tile_begin_hook(&rc, 0);
  a.touch();
  TileRecord rec;
  rec.rect = {0, 0, 8, 8};
  RegionCounters::tile_end_hook(&rc, 0, rec);
  std::thread other([&] {
    TileRecord r;
    r.rect = {8, 0, 16, 8};
    RegionCounters::tile_begin_hook(&rc, 1);
    b.touch();
    RegionCounters::tile_end_hook(&rc, 1, r);
  });
  other.join();
  const FrameCounters f = rc.end_frame();
  const std::vector<TileCounters> tiles = rc.tiles();
  REQUIRE(tiles.size() == 2);
  for (const TileCounters& t : tiles) {
    CHECK(value(t.values, "minor-faults") >= kPages / 512);
    CHECK(value(t.values, "minor-faults") <= kPages + 16);
  }
  CHECK(value(f.frame, "minor-faults") >= 2 * kPages / 512);
  CHECK(value(f.frame, "minor-faults") ==
        value(f.calling_thread, "minor-faults") + value(tiles[1].values, "minor-faults"));
}
