// How busy the machine was with other work while an experiment ran: total CPU time from
// /proc/stat minus this process's own (getrusage), per second of wall time — on a shared
// machine it says how far measured times can be trusted.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>

namespace zs::reports {

struct LoadSnapshot {
  std::chrono::steady_clock::time_point wall;
  double machine_busy_s = -1;  // all CPUs' non-idle time since boot (-1: /proc/stat unreadable)
  double self_cpu_s = 0;       // this process and its waited-for children, user + system
};

LoadSnapshot load_snapshot();

// /proc/stat counts in clock ticks (10 ms per CPU): over a shorter window than this, one tick of
// another process reads as a large share of a core, so such a window says nothing of the load.
inline constexpr double kShortestJudgedWindowS = 0.5;

struct MachineLoad {
  double wall_s = 0;
  double others_cores = -1;  // mean cores used by other processes (-1: unknown)
  double self_cores = 0;     // mean cores used by this process
};

MachineLoad machine_load(const LoadSnapshot& from, const LoadSnapshot& to);
// From busy, self and wall deltas (the pure part, tested).
MachineLoad machine_load(double machine_busy_s, double self_cpu_s, double wall_s);

nlohmann::json machine_load_json(const MachineLoad& load, unsigned cores);

}  // namespace zs::reports
