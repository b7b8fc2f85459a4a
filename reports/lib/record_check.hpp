// Checking a written record against what a reader must be able to trust: it matches the schema,
// names no absolute path, names the revision it was built from (from a clean tree), the
// renderer's code (zsweep/) has not changed since that revision, and its timings ran on a
// quiet machine. `zsweep validate` runs this over files and folders.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/lib/machine_load.hpp"

namespace zs::reports {

struct RecordVerdict {
  std::string kind;      // the record's kind; "benchmark" for Google Benchmark output
  std::string revision;  // as recorded ("" when none)
  // Each a label and its reason: "invalid", "absolute-path", "no-revision", "dirty",
  // "unknown-revision", "stale", "loaded", "not-a-record".
  std::vector<std::pair<std::string, std::string>> problems;
  bool ok() const { return problems.empty(); }
  bool has(const std::string& label) const;
};

struct RecordCheckOptions {
  std::string repository;              // where git answers; empty: the source tree this binary was built from
  std::string renderer_dir = "zsweep";  // what counts as the renderer's code
  double loaded_above_cores = 0.25;
  // A load window shorter than this (a record whose own run took milliseconds) is not judged
  // by its others' share: the clock ticks cannot measure it.
  double shortest_judged_window_s = kShortestJudgedWindowS;
};

// A parsed record: Google Benchmark JSON (its context's `zsweep_record`) or an envelope.
RecordVerdict check_record(const nlohmann::json& record, const RecordCheckOptions& options = {});

}  // namespace zs::reports
