#include "reports/lib/timing_gate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace zs::reports {

TimingGate::TimingGate(GateOptions options, unsigned cores, Note note)
    : options_(options), cores_(cores), note_(std::move(note)) {}

void TimingGate::begin_record() { *this = TimingGate(options_, cores_, note_); }

void TimingGate::wait_for_quiet() {
  const auto start = std::chrono::steady_clock::now();
  for (int round = 0;; ++round) {
    const LoadSnapshot from = load_snapshot();
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.sample_s));
    const MachineLoad window = machine_load(from, load_snapshot());
    if (!have_before_) {
      have_before_ = true;
      before_ = window;
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (window.others_cores < 0 || window.others_cores <= options_.limit_cores) {
      if (round > 0) waited_s_ += waited;
      return;
    }
    if (waited >= options_.max_wait_s) {
      waited_s_ += waited;
      if (note_) note_("other processes still use " + std::to_string(window.others_cores).substr(0, 4) +
                       " cores after " + std::to_string(int(waited)) + " s of waiting: timing anyway, labelled loaded");
      return;
    }
    if (note_ && round % 10 == 0)
      note_("waiting for a quiet machine: other processes use " + std::to_string(window.others_cores).substr(0, 4) +
            " cores (limit " + std::to_string(options_.limit_cores).substr(0, 4) + ")");
  }
}

bool TimingGate::should_retry(const MachineLoad& load, int attempt) {
  const bool judged = load.wall_s >= options_.min_judged_block_s && load.others_cores >= 0;
  if (!judged || load.others_cores <= options_.limit_cores || attempt >= options_.max_retries) return false;
  if (note_) note_("other processes used " + std::to_string(load.others_cores).substr(0, 4) + " cores during a timing: rerunning it");
  return true;
}

std::uint64_t TimingGate::children_involuntary_switches() {
  rusage r{};
  getrusage(RUSAGE_CHILDREN, &r);
  return static_cast<std::uint64_t>(r.ru_nivcsw);
}

void TimingGate::keep(const MachineLoad& load, const ProcessCounts& counts, std::uint64_t children_switches, int attempt) {
  ++blocks_;
  involuntary_switches_ += counts.rusage.involuntary_switches + children_switches;
  if (const auto m = counts.cpu_migrations()) cpu_migrations_ += *m;
  else migrations_known_ = false;
  retried_ += attempt > 0;
  kept_wall_s_ += load.wall_s;
  kept_self_s_ += load.self_cores * load.wall_s;
  if (load.others_cores < 0) {
    others_known_ = false;
    return;
  }
  kept_others_s_ += load.others_cores * load.wall_s;
  worst_others_ = std::max(worst_others_, load.others_cores);
  if (load.wall_s >= options_.min_judged_block_s && load.others_cores > options_.limit_cores) ++loaded_blocks_;
}

bool TimingGate::disturbed() const {
  return kept_wall_s_ > 0 && double(involuntary_switches_) / kept_wall_s_ > options_.max_involuntary_per_s;
}

bool TimingGate::loaded() const {
  return loaded_blocks_ > 0 || (others_known_ && kept_wall_s_ > 0 && kept_others_s_ / kept_wall_s_ > options_.limit_cores) ||
         disturbed();
}

nlohmann::json TimingGate::load_json() const {
  using nlohmann::json;
  json before = have_before_ ? machine_load_json(before_, cores_) : json(nullptr);
  MachineLoad during;
  during.wall_s = kept_wall_s_;
  during.self_cores = kept_wall_s_ > 0 ? kept_self_s_ / kept_wall_s_ : 0;
  during.others_cores = others_known_ && kept_wall_s_ > 0 ? kept_others_s_ / kept_wall_s_ : -1;
  json d = machine_load_json(during, cores_);
  d["timed_blocks"] = blocks_;
  d["rerun_blocks"] = retried_;
  d["self_disturbed_reruns"] = self_disturbed_reruns_;
  d["self_disturbed_kept_blocks"] = self_disturbed_kept_;
  d["loaded_blocks"] = loaded_blocks_;
  d["worst_block_others_cores"] = worst_others_;
  d["waited_s"] = waited_s_;
  d["limit_cores"] = options_.limit_cores;
  d["involuntary_switches"] = involuntary_switches_;
  d["involuntary_per_s"] = kept_wall_s_ > 0 ? double(involuntary_switches_) / kept_wall_s_ : 0.0;
  d["max_involuntary_per_s"] = options_.max_involuntary_per_s;
  d["cpu_migrations"] = migrations_known_ ? json(cpu_migrations_) : json(nullptr);
  d["disturbed"] = disturbed();
  d["loaded"] = loaded();
  return {{"before", before}, {"during", d}};
}

}  // namespace zs::reports
