#include "reports/lib/record_check.hpp"

#include <sys/wait.h>

#include <cctype>
#include <cstdio>

#include "reports/lib/record_paths.hpp"
#include "reports/lib/report_schema.hpp"

#ifndef ZS_REPORTS_SOURCE_DIR
#define ZS_REPORTS_SOURCE_DIR ""
#endif

namespace zs::reports {
namespace {

using nlohmann::json;

// Exit status of a git command (its output discarded); -1 when it cannot run.
int git_status(const std::string& repo, const std::string& args) {
  if (repo.find('\'') != std::string::npos) return -1;
  const std::string cmd = "git -C '" + repo + "' " + args + " >/dev/null 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool hex_revision(const std::string& r) {
  if (r.size() < 7 || r.size() > 40) return false;
  for (char c : r)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// The provenance parts common to both shapes: context.build and context.load.
void check_context(const json& context, const RecordCheckOptions& o, RecordVerdict& v) {
  const json build = context.value("build", json::object());
  v.revision = build.value("revision", "");
  if (v.revision.empty()) {
    v.problems.push_back({"no-revision", "the record does not name the revision its binary was built from"});
  } else if (!hex_revision(v.revision)) {
    v.problems.push_back({"no-revision", "'" + v.revision + "' is not a git revision"});
  } else {
    if (build.value("dirty", false)) {
      std::string paths;
      for (const auto& p : build.value("dirty_paths", json::array())) paths += (paths.empty() ? "" : ", ") + p.get<std::string>();
      v.problems.push_back({"dirty", "built from a tree that differed from " + v.revision.substr(0, 12) +
                                         (paths.empty() ? "" : " (" + paths + ")")});
    }
    const std::string repo = o.repository.empty() ? std::string(ZS_REPORTS_SOURCE_DIR) : o.repository;
    if (git_status(repo, "cat-file -e " + v.revision + "^{commit}") != 0) {
      v.problems.push_back({"unknown-revision", v.revision.substr(0, 12) + " is not in the history of " +
                                                    (o.repository.empty() ? std::string("this repository") : repo)});
    } else if (const int d = git_status(repo, "diff --quiet " + v.revision + " HEAD -- " + o.renderer_dir); d != 0) {
      v.problems.push_back({"stale", d == 1 ? o.renderer_dir + "/ changed since " + v.revision.substr(0, 12) +
                                                  " (git diff " + v.revision.substr(0, 12) + " HEAD -- " + o.renderer_dir + ")"
                                            : "git could not compare " + v.revision.substr(0, 12) + " with HEAD"});
    }
  }
  const json load = context.value("load", json());
  if (load.is_object())
    for (const char* window : {"before", "during"}) {
      const json w = load.value(window, json());
      if (!w.is_object()) continue;
      const json others = w.value("others_cores", json());
      const json wall = w.value("wall_s", json());
      const bool measurable = !(wall.is_number() && wall.get<double>() < o.shortest_judged_window_s);
      const bool over = measurable && others.is_number() && others.get<double>() > o.loaded_above_cores;
      if (over || w.value("loaded", false)) {
        char why[200];
        if (!over && w.value("disturbed", false))
          std::snprintf(why, sizeof why, "its timed threads were preempted %.0f times a second (limit %.0f)",
                        w.value("involuntary_per_s", 0.0), w.value("max_involuntary_per_s", 0.0));
        else
          std::snprintf(why, sizeof why, "other processes used %.2f cores %s its timings (limit %.2f)",
                        others.is_number() ? others.get<double>() : -1.0, window == std::string("before") ? "just before" : "during",
                        o.loaded_above_cores);
        v.problems.push_back({"loaded", why});
        break;
      }
    }
}

}  // namespace

bool RecordVerdict::has(const std::string& label) const {
  for (const auto& [l, why] : problems)
    if (l == label) return true;
  return false;
}

RecordVerdict check_record(const json& record, const RecordCheckOptions& options) {
  RecordVerdict v;
  if (!record.is_object()) {
    v.problems.push_back({"not-a-record", "not a JSON object"});
    return v;
  }
  if (const auto p = find_absolute_path(record)) v.problems.push_back({"absolute-path", *p});
  const bool benchmark = record.contains("benchmarks") && record.contains("context") && record["context"].is_object();
  if (benchmark) {
    v.kind = "benchmark";
    const json& c = record["context"];
    if (!c.contains("zsweep_record") || !c["zsweep_record"].is_string()) {
      v.problems.push_back({"not-a-record", "Google Benchmark output without zsweep's record context (zsweep_record)"});
      return v;
    }
    const json inner = json::parse(c["zsweep_record"].get<std::string>(), nullptr, false);
    if (inner.is_discarded() || !inner.is_object()) {
      v.problems.push_back({"invalid", "context.zsweep_record is not a JSON object"});
      return v;
    }
    check_context(inner, options, v);
    return v;
  }
  if (!record.contains("schema_version") || !record.contains("kind")) {
    v.problems.push_back({"not-a-record", "neither a record envelope (schema_version, kind) nor benchmark output"});
    return v;
  }
  v.kind = record["kind"].is_string() ? record["kind"].get<std::string>() : "?";
  for (const std::string& p : validate_report(record))
    if (p.find("is an absolute path") == std::string::npos) v.problems.push_back({"invalid", p});
  if (record.contains("context") && record["context"].is_object()) check_context(record["context"], options, v);
  return v;
}

}  // namespace zs::reports
