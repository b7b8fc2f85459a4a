// TimingGate: timings on a shared machine. Before a timed block it waits (bounded, with a note
// on stderr) until other processes use at most `limit_cores`; a long enough block during which
// they used more is run again; and it keeps the loads of the blocks it kept, so a record can say
// how quiet its timings were and be labelled `loaded` when they were not. Around each block it
// also counts the process's involuntary context switches and CPU migrations (ProcessCounters):
// the load says others ran, these say they took our cores from under the timed threads.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "counters/process_counters.hpp"
#include "reports/lib/machine_load.hpp"

namespace zs::reports {

struct GateOptions {
  double limit_cores = 0.25;  // others' mean CPUs above which a timing is `loaded`
  double sample_s = 0.3;      // the window measured before a block
  double max_wait_s = 90;     // then the block runs anyway, and its record says so
  int max_retries = 2;        // reruns of a block measured above the limit
  // Shorter blocks are judged by the window before them only.
  double min_judged_block_s = kShortestJudgedWindowS;
  // Involuntary switches per second of kept blocks above which the timings count as disturbed
  // (and the record `loaded`): a timed thread alone on its core is preempted only by the odd
  // kernel thread; one sharing it is preempted every time slice. When a run's threads fill
  // every core, any wake-up elsewhere preempts one of them, so a quiet machine still shows some.
  double max_involuntary_per_s = 100;
};

class TimingGate {
 public:
  using Note = std::function<void(const std::string&)>;
  TimingGate(GateOptions options, unsigned cores, Note note = {});

  // Runs `block` (it times something and returns what it measured) once the machine is quiet;
  // reruns it while others used more than the limit during it, up to max_retries times. The
  // last run's result is returned and its load kept.
  template <class Block>
  auto run(Block&& block) {
    return run(std::forward<Block>(block), [](const auto&) { return false; });
  }
  // The same, and also rerun while `disturbed(result)` says the block's own measurements show
  // it was disturbed (a block too short for the load to judge, whose threads were off their
  // cores): within the same max_retries. A disturbed block kept because the retries ran out is
  // counted, not labelled loaded: its measurements say how much it was disturbed.
  template <class Block, class Judge>
  auto run(Block&& block, Judge&& disturbed) {
    for (int attempt = 0;; ++attempt) {
      wait_for_quiet();
      const LoadSnapshot from = load_snapshot();
      ProcessCounters process;
      const std::uint64_t children_from = children_involuntary_switches();
      auto result = block();
      const ProcessCounts counts = process.end();
      const std::uint64_t children = children_involuntary_switches() - children_from;
      const MachineLoad load = machine_load(from, load_snapshot());
      if (should_retry(load, attempt)) continue;
      const bool self_disturbed = disturbed(std::as_const(result));
      if (self_disturbed && attempt < options_.max_retries) {
        ++self_disturbed_reruns_;
        if (note_) note_("a timing's own measurements show it disturbed: rerunning it");
        continue;
      }
      self_disturbed_kept_ += self_disturbed;
      keep(load, counts, children, attempt);
      return result;
    }
  }

  // Starts a new record's tally (an experiment's): the next wait's window becomes its "before".
  void begin_record();
  // {"before": window, "during": the kept blocks' load with their counts} for context.load.
  nlohmann::json load_json() const;
  bool loaded() const;  // the kept blocks' load was above the limit, or one was kept loaded
  int timed_blocks() const { return blocks_; }

 private:
  void wait_for_quiet();
  bool should_retry(const MachineLoad& load, int attempt);
  // A block may time child processes (speed-table's binaries): their switches, once waited for.
  static std::uint64_t children_involuntary_switches();
  void keep(const MachineLoad& load, const ProcessCounts& counts, std::uint64_t children_switches, int attempt);
  bool disturbed() const;

  GateOptions options_;
  unsigned cores_;
  Note note_;
  bool have_before_ = false;
  MachineLoad before_;
  double kept_wall_s_ = 0, kept_others_s_ = 0, kept_self_s_ = 0, waited_s_ = 0, worst_others_ = 0;
  int blocks_ = 0, retried_ = 0, loaded_blocks_ = 0;
  int self_disturbed_reruns_ = 0, self_disturbed_kept_ = 0;
  std::uint64_t involuntary_switches_ = 0, cpu_migrations_ = 0;
  bool migrations_known_ = true;
  bool others_known_ = true;
};

}  // namespace zs::reports
