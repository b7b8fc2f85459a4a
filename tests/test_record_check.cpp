// What `zsweep validate` refuses: planted records that are stale, loaded, dirty, missing a
// revision or naming an absolute path, each with its reason; a fresh, quiet record passes. And
// the committed records and docs name no place on the machine that wrote them.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "reports/lib/frame_json.hpp"
#include "reports/lib/machine_load.hpp"
#include "reports/lib/record_check.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_schema.hpp"

namespace {

using namespace zs;
using namespace zs::reports;
using nlohmann::json;

std::string git(const std::string& args) {
  const std::string cmd = std::string("git -C '") + ZS_SOURCE_DIR + "' " + args + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[256];
  while (p && std::fgets(buf, sizeof buf, p.get())) out += buf;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// A frame record as a clean build at HEAD would write it, timed on a quiet machine.
json fresh_record() {
  ReportContext c = current_context("zsweep render cube:2");
  c.build.revision = git("rev-parse HEAD");
  c.build.dirty = false;
  c.build.dirty_paths.clear();
  c.load = {{"before", machine_load_json(machine_load(0.05, 0.0, 1.0), 2)},
            {"during", machine_load_json(machine_load(1.1, 1.0, 1.0), 2)}};
  Frame f;
  f.stats.worker_busy_s = {0.5};
  return make_report("frame", c, inputs_json("cube:2", json::object(), json::object()), frame_results(f));
}

std::string labels(const RecordVerdict& v) {
  std::string s;
  for (const auto& [l, why] : v.problems) s += l + ": " + why + "\n";
  return s;
}

}  // namespace

TEST_CASE("validate: a fresh record from a clean build, timed on a quiet machine, passes", "[reports][validate]") {
  const RecordVerdict v = check_record(fresh_record());
  INFO(labels(v));
  REQUIRE(v.ok());
  REQUIRE(v.kind == "frame");
  REQUIRE(v.revision.size() == 40);
}

TEST_CASE("validate: planted records fail, each naming its reason", "[reports][validate]") {
  SECTION("stale: the renderer changed since the record's revision") {
    // The parent of the last commit that touched zsweep/: the renderer differs from HEAD's.
    const std::string last = git("log -1 --format=%H -- zsweep");
    REQUIRE(last.size() == 40);
    json r = fresh_record();
    r["context"]["build"]["revision"] = git("rev-parse " + last + "^");
    const RecordVerdict v = check_record(r);
    INFO(labels(v));
    REQUIRE(v.has("stale"));
    REQUIRE(v.problems.size() == 1);
    REQUIRE(labels(v).find("zsweep/ changed since") != std::string::npos);
  }
  SECTION("not stale: only files outside the renderer changed since") {
    json r = fresh_record();
    // The last commit that touched zsweep/ itself: nothing in zsweep/ changed after it.
    r["context"]["build"]["revision"] = git("log -1 --format=%H -- zsweep");
    REQUIRE(check_record(r).ok());
  }
  SECTION("loaded: other processes used more than 0.25 core during the timings") {
    json r = fresh_record();
    r["context"]["load"]["during"] = machine_load_json(machine_load(1.6, 1.0, 1.0), 2);  // others: 0.6 cores
    const RecordVerdict v = check_record(r);
    INFO(labels(v));
    REQUIRE(v.has("loaded"));
    REQUIRE(labels(v).find("0.60 cores during") != std::string::npos);
    r["context"]["load"]["during"] = machine_load_json(machine_load(1.2, 1.0, 1.0), 2);  // 0.2: fine
    REQUIRE(check_record(r).ok());
  }
  SECTION("not judged: a window too short for the clock ticks to measure") {
    json r = fresh_record();
    // 10 ms in which one tick went to another process: 0.93 cores by the counts, and nothing known.
    r["context"]["load"]["during"] = machine_load_json(machine_load(0.0197, 0.0100, 0.0104), 2);
    REQUIRE(r["context"]["load"]["during"]["others_cores"].get<double>() > 0.9);
    REQUIRE(check_record(r).ok());
    // The same share over half a second is judged.
    r["context"]["load"]["during"] = machine_load_json(machine_load(0.93, 0.465, 0.5), 2);
    REQUIRE(check_record(r).has("loaded"));
  }
  SECTION("missing revision") {
    json r = fresh_record();
    r["context"]["build"]["revision"] = "";
    REQUIRE(check_record(r).has("no-revision"));
    r["context"]["build"]["revision"] = "unknown (git failed)";
    REQUIRE(check_record(r).has("no-revision"));
    r["context"]["build"]["revision"] = "0123456789abcdef0123456789abcdef01234567";  // in no history
    REQUIRE(check_record(r).has("unknown-revision"));
  }
  SECTION("dirty: built from a tree that differed from its revision") {
    json r = fresh_record();
    r["context"]["build"]["dirty"] = true;
    r["context"]["build"]["dirty_paths"] = {"zsweep/sweep/tile_sweeper.hpp"};
    const RecordVerdict v = check_record(r);
    REQUIRE(v.has("dirty"));
    REQUIRE(labels(v).find("tile_sweeper.hpp") != std::string::npos);
  }
  SECTION("an absolute path anywhere") {
    json r = fresh_record();
    r["results"]["out"] = "/tmp/zsweep/post.png";
    const RecordVerdict v = check_record(r);
    REQUIRE(v.has("absolute-path"));
    REQUIRE(labels(v).find("results.out: /tmp/zsweep/post.png") != std::string::npos);
  }
  SECTION("not a record, and schema problems") {
    REQUIRE(check_record(json{{"a", 1}}).has("not-a-record"));
    json r = fresh_record();
    r["results"]["totals"].erase("sweep_s");
    REQUIRE(check_record(r).has("invalid"));
  }
  SECTION("Google Benchmark output: its zsweep_record context is checked like a record's") {
    json ctx = fresh_record()["context"];
    json bench = {{"context", {{"zsweep_record", ctx.dump()}}}, {"benchmarks", json::array()}};
    REQUIRE(check_record(bench).ok());
    ctx["build"]["dirty"] = true;
    bench["context"]["zsweep_record"] = ctx.dump();
    REQUIRE(check_record(bench).has("dirty"));
    REQUIRE(check_record(json{{"context", json::object()}, {"benchmarks", json::array()}}).has("not-a-record"));
  }
}

TEST_CASE("the writer makes every path in a record relative", "[reports][validate]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "zsweep-test-record-paths";
  std::filesystem::remove_all(dir);
  json r = fresh_record();
  r["context"]["command"] = "zsweep render " + std::string(ZS_SOURCE_DIR) + "/datasets/x.off --out " + (dir / "img.png").string() +
                            " --stats /somewhere/else/stats.json";
  write_report((dir / "frame.json").string(), r);
  std::ifstream in(dir / "frame.json");
  std::stringstream text;
  text << in.rdbuf();
  const json back = json::parse(text.str());
  REQUIRE(back["context"]["command"] == "zsweep render datasets/x.off --out img.png --stats .../stats.json");
  REQUIRE(check_record(back).ok());
  std::filesystem::remove_all(dir);
}

TEST_CASE("nothing committed under reports/results/ or docs/ names a machine's folders", "[reports][validate]") {
  int files = 0;
  for (const char* root : {"reports/results", "docs", "README.md", "reports/README.md"}) {
    const std::filesystem::path p = std::filesystem::path(ZS_SOURCE_DIR) / root;
    if (!std::filesystem::exists(p)) continue;
    auto scan = [&](const std::filesystem::path& f) {
      if (f.extension() == ".png") return;
      ++files;
      std::ifstream in(f, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      const std::string s = text.str();
      for (const char* bad : {"/work/", "/tmp/", "/home/", "/root/"}) {
        INFO(f.string() << " holds " << bad);
        CHECK(s.find(bad) == std::string::npos);
      }
    };
    if (std::filesystem::is_regular_file(p)) scan(p);
    else
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) scan(e.path());
  }
  REQUIRE(files >= 3);
}
