// The measuring scripts — scripts/ab_pinned.sh (frames, pinned to one core), scripts/ab_load.sh
// (mesh loads) and scripts/first_touch.sh (page faults): each refuses bad arguments with its
// usage, and on real runs reports every run, the revisions and the summary lines.
#include <catch2/catch.hpp>

#include <cstdio>
#include <memory>
#include <regex>
#include <string>
#include <sys/wait.h>

namespace {

struct Run {
  int status;
  std::string out;
};

Run run_script(const std::string& script, const std::string& args) {
  const std::string cmd = std::string("bash '") + ZS_SOURCE_DIR + "/scripts/" + script + "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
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
