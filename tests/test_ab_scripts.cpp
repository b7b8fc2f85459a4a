// The measuring scripts — scripts/ab_pinned.sh (frames, pinned to one core), scripts/ab_load.sh
// (mesh loads), scripts/first_touch.sh (page faults), scripts/two_thread_question.py,
// scripts/large_mesh_targets.sh (the SPX3 turntable against a baseline) and
// scripts/scheduler_tile_cpu.py (two workers' tiles against the lone cores): each refuses bad
// arguments with its usage, and on real runs reports every run, the revisions and the summary
// lines.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <regex>
#include <sched.h>
#include <string>
#include <sys/wait.h>

#include "test_support.hpp"

namespace {

struct Run {
  int status;
  std::string out;
};

Run run_command(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

Run run_script(const std::string& script, const std::string& args) {
  return run_command(std::string("bash '") + ZS_SOURCE_DIR + "/scripts/" + script + "' " + args + " 2>&1");
}

// Whether some part of the output matches the regular expression.
bool matches(const std::string& out, const std::string& pattern) { return std::regex_search(out, std::regex(pattern)); }

}  // namespace

TEST_CASE("ab_pinned.sh: usage errors exit 2 with the usage, --help exits 0", "[reports][ab]") {
  const Run bad = run_script("ab_pinned.sh", "only-one-argument");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("scripts/ab_pinned.sh BASE NEW ROUNDS -- RENDER_ARGS") != std::string::npos);
  const std::string bin = ZS_CLI_BINARY;
  const Run rounds = run_script("ab_pinned.sh", "'" + bin + "' '" + bin + "' zero -- cube:2 --size 8");
  CHECK(rounds.status == 2);
  CHECK(rounds.out.find("ROUNDS must be a positive integer") != std::string::npos);
  const Run missing = run_script("ab_pinned.sh", "/nonexistent/zsweep '" + bin + "' 2 -- cube:2 --size 8");
  CHECK(missing.status == 1);
  CHECK(missing.out.find("/nonexistent/zsweep: not an executable") != std::string::npos);
  const Run help = run_script("ab_pinned.sh", "--help");
  CHECK(help.status == 0);
  CHECK(help.out.find("ZS_AB_CORE") != std::string::npos);
}

TEST_CASE("ab_pinned.sh: three rounds of one binary against itself", "[reports][ab]") {
  const std::string bin = ZS_CLI_BINARY;
  const Run r = run_script("ab_pinned.sh", "'" + bin + "' '" + bin + "' 3 -- cube:2 --size 16 --threads 1");
  INFO(r.out);
  REQUIRE(r.status == 0);
  // Three runs of each, in seconds.
  CHECK(matches(r.out, R"(base runs: \d+\.\d{4} \d+\.\d{4} \d+\.\d{4}\n)"));
  CHECK(matches(r.out, R"(new runs:  \d+\.\d{4} \d+\.\d{4} \d+\.\d{4}\n)"));
  CHECK(matches(r.out, R"(new/base: median over 3 rounds \d+\.\d{3} )"));
  // Both revisions are the build's own (a binary records its revision when it is built).
  CHECK(matches(r.out, R"(base: .*, revision [0-9a-f]{12})"));
  CHECK(matches(r.out, R"(load before: [0-9.]+ [0-9.]+ [0-9.]+)"));
}

TEST_CASE("ab_load.sh: usage errors exit 2 with the usage, --help exits 0", "[reports][ab]") {
  const Run bad = run_script("ab_load.sh", "2 cube:2");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("scripts/ab_load.sh ROUNDS DATASET BINARY...") != std::string::npos);
  const std::string bin = ZS_CLI_BINARY;
  const Run rounds = run_script("ab_load.sh", "0 cube:2 '" + bin + "'");
  CHECK(rounds.status == 2);
  CHECK(rounds.out.find("ROUNDS must be a positive integer") != std::string::npos);
  const Run missing = run_script("ab_load.sh", "1 cube:2 '" + bin + "' /nonexistent/zsweep");
  CHECK(missing.status == 1);
  CHECK(missing.out.find("/nonexistent/zsweep: not an executable") != std::string::npos);
  CHECK(run_script("ab_load.sh", "--help").status == 0);
}

TEST_CASE("ab_load.sh: two rounds of one binary against itself", "[reports][ab]") {
  const std::string bin = ZS_CLI_BINARY;
  const Run r = run_script("ab_load.sh", "2 cube:3 '" + bin + "' '" + bin + "'");
  INFO(r.out);
  REQUIRE(r.status == 0);
  // Every run: round, binary, read_s, topology_s; the rotation puts binary 1 first in round 1.
  CHECK(matches(r.out, R"(\n0 0 [0-9.e-]+ [0-9.e-]+\n0 1 )"));
  CHECK(matches(r.out, R"(\n1 1 [0-9.e-]+ [0-9.e-]+\n1 0 )"));
  CHECK(matches(r.out, R"(binary 0: read_s [0-9.]+ topology_s [0-9.]+ load [0-9.]+ \(ratio to binary 0: 1\.000; medians of 2 runs\))"));
  CHECK(matches(r.out, R"(binary 1: read_s .*medians of 2 runs\))"));
  CHECK(matches(r.out, R"(binary 1: .*, revision [0-9a-f]{12})"));
  CHECK(matches(r.out, R"(load before: [0-9.]+ [0-9.]+ [0-9.]+)"));
}

#ifdef ZS_FIRST_TOUCH_EXE
TEST_CASE("first_touch.sh: records the revision, the load and both page sizes' five touches", "[reports][ab]") {
  const Run help = run_script("first_touch.sh", "--help");
  CHECK(help.status == 0);
  CHECK(help.out.find("scripts/first_touch.sh [BINARY]") != std::string::npos);
  const Run missing = run_script("first_touch.sh", "/nonexistent/probe");
  CHECK(missing.status == 1);
  CHECK(missing.out.find("/nonexistent/probe: not an executable") != std::string::npos);
  const Run bad = run_script("first_touch.sh", std::string("'") + ZS_FIRST_TOUCH_EXE + "' -- --mib 0");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--mib needs a positive integer, got '0'") != std::string::npos);

  const Run r = run_script("first_touch.sh", std::string("'") + ZS_FIRST_TOUCH_EXE + "' -- --mib 4 --rest 0");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(matches(r.out, R"(revision: ([0-9a-f]{12}|unknown).*cores online)"));
  CHECK(matches(r.out, R"(free page reporting: )"));
  CHECK(matches(r.out, R"(load before: \S+ \S+ \S+\n)"));
  CHECK(matches(r.out, R"(load after: \S+ \S+ \S+\n)"));
  const std::string five = R"((\s+\d+\.\d){5}\n)";
  CHECK(matches(r.out, "4KiB" + five));
  CHECK(matches(r.out, "2MiB" + five));
}
#endif

TEST_CASE("two_thread_question.py: usage errors exit 2 naming the bad argument", "[reports][ab]") {
  const std::string script = std::string("python3 '") + ZS_SOURCE_DIR + "/scripts/two_thread_question.py' '" +
                             ZS_CLI_BINARY + "' ";
  const Run rounds = run_command(script + "--rounds 0 2>&1");
  CHECK(rounds.status == 2);
  CHECK(rounds.out.find("--rounds: a positive integer, got '0'") != std::string::npos);
  const Run cases = run_command(script + "--cases cube:8:64 2>&1");
  CHECK(cases.status == 2);
  CHECK(cases.out.find("'cube:8:64' is not DATASET:SIZE") != std::string::npos);
  CHECK(run_command(script + "--help 2>&1").status == 0);
}

TEST_CASE("two_thread_question.py: work shares weigh each worker's tiles by their lone-run cost", "[reports][ab]") {
  // Three tiles; the lone runs cost them 1:1:2 and 1:3:4 (each normalised, then averaged: 3/16,
  // 5/16, 8/16); worker 1 swept the first and the last (11/16), worker 0 the middle one (5/16),
  // the 2-thread run's own CPU playing no part.
  const std::string program =
      "import importlib.util, sys\n"
      "spec = importlib.util.spec_from_file_location('ttq', sys.argv[1])\n"
      "ttq = importlib.util.module_from_spec(spec); spec.loader.exec_module(ttq)\n"
      "a = {'tile_cpu': [[[0, 0, 8, 8], 0, 1.0], [[8, 0, 16, 8], 0, 1.0], [[16, 0, 24, 8], 0, 2.0]]}\n"
      "b = {'tile_cpu': [[[0, 0, 8, 8], 0, 1.0], [[8, 0, 16, 8], 0, 3.0], [[16, 0, 24, 8], 0, 4.0]]}\n"
      "two = {'tile_cpu': [[[16, 0, 24, 8], 1, 9.0], [[0, 0, 8, 8], 1, 9.0], [[8, 0, 16, 8], 0, 9.0]]}\n"
      "print(' '.join('%.6f' % s for s in ttq.work_shares(two, a, b)))\n";
  const Run r = run_command("python3 -c \"" + program + "\" '" + ZS_SOURCE_DIR + "/scripts/two_thread_question.py' 2>&1");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out == "0.687500 0.312500\n");
}

TEST_CASE("two_thread_question.py: two rounds on a generated mesh, round by round", "[reports][ab]") {
  const std::string json = (zs::test::scratch_dir("two-thread") / "runs.json").string();
  const Run r = run_command(std::string("python3 '") + ZS_SOURCE_DIR + "/scripts/two_thread_question.py' '" +
                            ZS_CLI_BINARY + "' --rounds 2 --views 2 --cases cube:64 --json '" + json + "' 2>&1");
  INFO(r.out);
  cpu_set_t mine;
  REQUIRE(sched_getaffinity(0, sizeof mine, &mine) == 0);
  if (CPU_COUNT(&mine) < 2) {  // it pins a run to each of two cores
    CHECK(r.status != 0);
    CHECK(r.out.find("needs two cores to run on") != std::string::npos);
    return;
  }
  REQUIRE(r.status == 0);
  // The medians: one row per thread count, the pinned and concurrent columns on the 2-thread one.
  CHECK(matches(r.out, R"(\| cube 64 \| 1 \| \d+\.\d{4} \|)"));
  CHECK(matches(r.out, R"(\| cube 64 \| 2 \| \d+\.\d{4} \|.*\| \d+\.\d{4} / \d+\.\d{4} \| \d+\.\d{2} \|)"));
  // Round by round: a row per round whose last column holds the busier worker's share of the work
  // and the share the lone cores predict for the faster one, both at least a half and at most all.
  const std::regex round_row(R"(\| cube 64 \| (\d) \|.*\| (\d\.\d{3}) / (\d\.\d{3}) \|\n)");
  int rounds = 0;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), round_row); it != std::sregex_iterator(); ++it) {
    ++rounds;
    CHECK(std::stoi((*it)[1]) == rounds);
    for (int k : {2, 3}) {
      CHECK(std::stod((*it)[k]) >= 0.5);
      CHECK(std::stod((*it)[k]) <= 1.0);
    }
  }
  CHECK(rounds == 2);
  CHECK(matches(r.out, R"(binary: [0-9a-f]{12}( \(dirty\))?; 2 rounds, medians)"));
  // Every run's summary, the tiles of the last frame among it (64² in 2×2 tiles: four).
  std::ifstream in(json);
  REQUIRE(in);
  const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"cube:64:p1", "cube:64:p2", "cube:64:p1@", "cube:64:p1@.+\\+"})
    CHECK(matches(saved, std::string("\"") + key));
  CHECK(matches(saved, R"("tile_cpu": \[\s*\[\s*\[\s*0,\s*0,\s*32,\s*32\s*\])"));
}

TEST_CASE("large_mesh_targets.sh: usage errors exit 2 with the usage, --help exits 0", "[reports][ab]") {
  const Run bad = run_script("large_mesh_targets.sh", "only-one-argument");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("scripts/large_mesh_targets.sh NEW_BINARY BASE_BINARY") != std::string::npos);
  const std::string bin = ZS_CLI_BINARY;
  const Run rounds = run_script("large_mesh_targets.sh", "'" + bin + "' '" + bin + "' 0");
  CHECK(rounds.status == 2);
  CHECK(rounds.out.find("rounds must be a positive integer, got '0'") != std::string::npos);
  const Run views = run_script("large_mesh_targets.sh", "'" + bin + "' '" + bin + "' 1 cube:3 32 1 two");
  CHECK(views.status == 2);
  CHECK(views.out.find("views must be a positive integer, got 'two'") != std::string::npos);
  const Run missing = run_script("large_mesh_targets.sh", "'" + bin + "' /nonexistent/zsweep");
  CHECK(missing.status == 1);
  CHECK(missing.out.find("/nonexistent/zsweep: not an executable") != std::string::npos);
  const Run help = run_script("large_mesh_targets.sh", "--help");
  CHECK(help.status == 0);
  CHECK(help.out.find("Targets: mean frame NEW") != std::string::npos);
  CHECK(help.out.find("set -euo") == std::string::npos);  // the comment only
}

TEST_CASE("large_mesh_targets.sh: a turntable against per-view processes, phase by phase", "[reports][ab]") {
  // The base is the same binary behind a wrapper whose help lacks --turntable, so the script
  // renders each of its views in a process of its own, as it does for a binary from before it.
  const auto dir = zs::test::scratch_dir("large-mesh-targets");
  const std::string wrapper = (dir / "before-turntable").string();
  {
    std::ofstream w(wrapper);
    w << "#!/usr/bin/env bash\n"
         "if [[ \"${1:-}\" == render && \"${2:-}\" == --help ]]; then '"
      << ZS_CLI_BINARY << "' \"$@\" 2>&1 | grep -v -- --turntable; exit 0; fi\n"
      << "exec '" << ZS_CLI_BINARY << "' \"$@\"\n";
  }
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  const Run r = run_script("large_mesh_targets.sh", std::string("'") + ZS_CLI_BINARY + "' '" + wrapper + "' 2 cube:3 32 1 2");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(matches(r.out, R"(new:  .*, revision [0-9a-f]{12})"));
  CHECK(matches(r.out, R"(base: .*before-turntable, revision [0-9a-f]{12})"));
  // Two rounds of each; in every run the sweep and the set-up + culling are parts of the frame.
  const std::regex run_line(
      R"((new|base) round=(\d) load_s=\S+ mean_frame_s=(\S+) mean_sweep_s=(\S+) mean_setup_cull_s=(\S+) )"
      R"(setup_cull_share=(\S+) peak_rss_bytes=\d+\n)");
  int runs = 0;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), run_line); it != std::sregex_iterator(); ++it) {
    ++runs;
    const double frame = std::stod((*it)[3]), sweep = std::stod((*it)[4]), setup_cull = std::stod((*it)[5]);
    CHECK(sweep > 0);
    CHECK(setup_cull > 0);
    CHECK(sweep + setup_cull <= frame * (1 + 1e-9));
    CHECK(std::stod((*it)[6]) == Approx(setup_cull / frame).epsilon(1e-6));
  }
  CHECK(runs == 4);
  CHECK(matches(r.out, R"(new/base: mean frame \d+\.\d{3}, sweep \d+\.\d{3}, set-up \+ culling \d+\.\d{3}, )"
                       R"(load \d+\.\d{3}, peak RSS \d+\.\d{3}\n)"));
}

TEST_CASE("scheduler_tile_cpu.py: usage errors exit 2 naming the bad argument", "[reports][ab]") {
  const std::string script = std::string("python3 '") + ZS_SOURCE_DIR + "/scripts/scheduler_tile_cpu.py' '" +
                             ZS_CLI_BINARY + "' ";
  const Run rounds = run_command(script + "--rounds 0 -- cube:8 2>&1");
  CHECK(rounds.status == 2);
  CHECK(rounds.out.find("--rounds: a positive integer, got '0'") != std::string::npos);
  const Run no_case = run_command(script + "2>&1");
  CHECK(no_case.status == 2);
  CHECK(no_case.out.find("RENDER_ARGS after -- (at least the mesh) are required") != std::string::npos);
  const Run missing = run_command(std::string("python3 '") + ZS_SOURCE_DIR +
                                  "/scripts/scheduler_tile_cpu.py' /nonexistent/zsweep -- cube:8 2>&1");
  CHECK(missing.status == 1);
  CHECK(missing.out.find("/nonexistent/zsweep: not an executable") != std::string::npos);
  CHECK(run_command(script + "--help 2>&1").status == 0);
}

TEST_CASE("scheduler_tile_cpu.py: each worker's tile CPU against the lone core nearer its own", "[reports][ab]") {
  // Worker 0 swept A and B in 3 s of CPU, which took core 0 alone 3 s and core 1 4 s: 1.00 against
  // core 0 (0.75 against core 1 is further from 1). Worker 1 swept C in 5 s, which took core 0 4 s
  // and core 1 2 s: 1.25 against core 0.
  const std::string program =
      "import importlib.util, sys\n"
      "spec = importlib.util.spec_from_file_location('stc', sys.argv[1])\n"
      "stc = importlib.util.module_from_spec(spec); spec.loader.exec_module(stc)\n"
      "c0 = {'A': {'cpu_s': 1.0}, 'B': {'cpu_s': 2.0}, 'C': {'cpu_s': 4.0}}\n"
      "c1 = {'A': {'cpu_s': 2.0}, 'B': {'cpu_s': 2.0}, 'C': {'cpu_s': 2.0}}\n"
      "two = {'A': {'worker': 0, 'cpu_s': 1.5}, 'B': {'worker': 0, 'cpu_s': 1.5}, 'C': {'worker': 1, 'cpu_s': 5.0}}\n"
      "print(' '.join('%.6f' % r for r in stc.worker_ratios(two, [c0, c1])))\n";
  const Run r = run_command("python3 -c \"" + program + "\" '" + ZS_SOURCE_DIR + "/scripts/scheduler_tile_cpu.py' 2>&1");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out == "1.000000 1.250000\n");
}

TEST_CASE("scheduler_tile_cpu.py: one round on a generated mesh, every scheduler", "[reports][ab]") {
  const Run r = run_command(std::string("python3 '") + ZS_SOURCE_DIR + "/scripts/scheduler_tile_cpu.py' '" +
                            ZS_CLI_BINARY + "' --rounds 1 --repeat 2 -- cube:16 --size 128 2>&1");
  INFO(r.out);
  cpu_set_t mine;
  REQUIRE(sched_getaffinity(0, sizeof mine, &mine) == 0);
  if (CPU_COUNT(&mine) < 2 || !CPU_ISSET(0, &mine) || !CPU_ISSET(1, &mine)) {  // it pins runs to cores 0 and 1
    CHECK(r.status != 0);
    CHECK(r.out.find("needs two cores to run on") != std::string::npos);
    return;
  }
  REQUIRE(r.status == 0);
  CHECK(matches(r.out, R"(binary: [0-9a-f]{12}( \(dirty\))?; case: render cube:16 --size 128 --repeat 2; 1 rounds)"));
  CHECK(matches(r.out, R"(round 1: lone sweep core 0 \d+\.\d{4} s, core 1 \d+\.\d{4} s)"));
  // Round robin gives both workers tiles; the other two may leave a worker none on a small frame.
  for (const char* scheduler : {"static", "dynamic", "work-stealing"}) {
    const std::regex cell(std::string(" ") + scheduler +
                          R"(: sweep \d+\.\d{4} s = \d+\.\d{3} of pair, worker tile CPU / lone (\d+\.\d{3}|none) (\d+\.\d{3}|none))");
    std::smatch m;
    REQUIRE(std::regex_search(r.out, m, cell));
    for (int k : {1, 2}) {
      if (std::string(scheduler) == "static") REQUIRE(m[k] != "none");
      if (m[k] != "none") CHECK(std::stod(m[k]) > 0);
    }
  }
  CHECK(matches(r.out, R"(load after: \S+ \S+ \S+\n)"));
}
