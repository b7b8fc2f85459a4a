#!/usr/bin/env python3
"""Issue 18's two-thread question: why 2 threads are not worth 2 cores on small frames.

For each case (dataset, size) and thread count 1 and 2, interleaved over ROUNDS rounds, runs
`zsweep render CASE --threads P --turntable VIEWS --stats FILE --counters --counter-backend perf-sw
--events task-clock,context-switches,cpu-migrations` and reports, as medians over rounds:

  - the mean frame after the first (the renderer's buffers already faulted in) and its phases:
    set-up (view set-up inside it), culling, sweep; the share of the frame outside the sweep; the bound
    on the 2-thread speedup were the sweep to halve exactly, with the rest as measured at p = 2
    (set-up and culling run on every thread too, so the share outside the sweep is no Amdahl
    serial fraction); the measured speedup of the frame and of the sweep alone;
  - the sweep's CPU against its wall time per worker (sum of the tiles' thread CPU over the sweep's
    makespan): below 1 means the worker was off the CPU (another process, an uneven vCPU);
  - the cores' own speeds: the 1-thread run repeated pinned to each of the first two cores this
    process may use (taskset), in the same round, and the sweep speedup they allow — two workers
    that take tiles as they free up finish the sweep in 1 / (1/s_a + 1/s_b) of the time, s_a and s_b
    the pinned 1-thread sweeps, so the bound is s_1 · (1/s_a + 1/s_b) with s_1 the unpinned one
    (2 when both cores are as fast as the one the 1-thread run got);
  - the cores' speeds while both are busy: two 1-thread runs at once, one pinned to each core, and
    the sweep speedup those speeds allow (the same bound from their sweeps); and the sweep's CPU
    time summed over workers at p = 2 against what the two lone pinned runs would spend on it,
    2 / (1/c_a + 1/c_b) from their sweep CPU c_a, c_b. Where the concurrent runs are as fast as the
    lone ones, yet the 2-thread sweep spends more CPU on the same tiles, the cost lies in sharing
    one frame between two threads (each worker's tiles farther apart, say), not in the cores, the
    host or idle workers;
  - round by round, as the cores' speeds drift between rounds and the unpinned 1-thread run's speed
    is that of whichever core it lands on: the 2-thread sweep against the time two workers at that
    round's lone pinned speeds need, 1 / (1/s_a + 1/s_b), and the share of the last frame's work
    the busier 2-thread worker took (tiles weighed by their thread CPU in the lone runs, matched by
    rectangle) against the share the lone cores' speeds predict for the faster one: the two
    workers sweep one frame at once, so their shares compare their speeds without the drift
    between runs;
  - the load imbalance of the sweep (Ma), page faults per frame, and the per-thread task clock,
    context switches and migrations of the last frame from perf software events;
  - the worker pool's threads started (pool_threads_started): a 2-thread run starts its one pool
    thread once per process, never per frame, which the record shows;
  - each run's binary revision (and whether its tree was dirty) and the other processes' load while
    it ran, kept in the JSON and summarised under the table.

Nothing here is timed by the test suite; run it on a quiet machine:

  scripts/two_thread_question.py build/release/bin/zsweep [--rounds 3] [--views 10] \
      [--cases spx:1024,spx1:1024,spx2:1024] [--json out.json]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def case_command(binary, dataset, size, threads, views, stats_path, core=None):
    pin = [] if core is None else ["taskset", "-c", str(core)]
    return pin + [binary, "render", dataset, "--size", str(size), "--threads", str(threads), "--turntable", str(views),
                  "--tiling", f"{max(1, round(size / 32))}x{max(1, round(size / 32))}", "--stats", stats_path,
                  "--counters", "--counter-backend", "perf-sw", "--events", "task-clock,context-switches,cpu-migrations"]


def read_record(stats_path):
    with open(stats_path) as f:
        return json.load(f)


def run_case(binary, dataset, size, threads, views, stats_path, core=None):
    subprocess.run(case_command(binary, dataset, size, threads, views, stats_path, core), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return read_record(stats_path)


def run_together(binary, dataset, size, views, stats_paths, cores):
    """1-thread runs started at once, one pinned to each core; their records in core order."""
    procs = [subprocess.Popen(case_command(binary, dataset, size, 1, views, path, core),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
             for path, core in zip(stats_paths, cores)]
    for proc in procs:
        if proc.wait() != 0:
            sys.exit(f"two_thread_question.py: a concurrent 1-thread run of {dataset} failed (exit {proc.returncode})")
    return [read_record(path) for path in stats_paths]


def summarise(record):
    r = record["results"]
    frames = r["turntable"]["frames"]
    later = frames[1:] if len(frames) > 1 else frames
    mean = lambda k: statistics.fmean(fr[k] for fr in later)
    tiles = r["tiles"]
    workers = {}
    for t in tiles:
        workers.setdefault(t["worker"], 0.0)
        workers[t["worker"]] += t["cpu_s"]
    # The last frame's tiles (the same view in every run of a case): which worker swept each,
    # and its thread CPU, so a 2-thread run's work can be weighed by what the lone runs spent.
    tile_cpu = [[list(t["rect"]), t["worker"], t["cpu_s"]] for t in tiles]
    sweep = r["totals"]["sweep_s"]  # the last frame's, as the tiles are
    return {
        "frame_s": mean("total_s"), "setup_s": mean("setup_s"), "view_setup_s": mean("view_setup_s"),
        "cull_s": mean("cull_s"), "sweep_s": mean("sweep_s"),
        "page_faults_per_frame": statistics.fmean(fr["page_faults"] for fr in later),
        "first_frame_page_faults": frames[0]["page_faults"],
        "sweep_cpu_over_wall_by_worker": {w: (c / sweep if sweep > 0 else None) for w, c in sorted(workers.items())},
        "sweep_cpu_s": sum(workers.values()),
        "tile_cpu": tile_cpu,
        "pool_threads_started": r["runtime"]["pool_threads_started"],
        "counters": record.get("counters"),
        # Provenance: the binary's revision and whether its tree was clean, and the other
        # processes' load while the run went (the record's context).
        "revision": record["context"]["build"]["revision"],
        "dirty": record["context"]["build"]["dirty"],
        "others_cores": record["context"]["load"]["during"]["others_cores"],
    }


def core_bound(sweep_one, sweep_a, sweep_b):
    """The sweep speedup two cores allow that sweep a 1-thread frame in sweep_a and sweep_b."""
    return sweep_one * (1 / sweep_a + 1 / sweep_b)


def work_shares(two, lone_a, lone_b):
    """The share of the last frame's work each worker of a 2-thread run took, sorted largest first:
    each tile weighed by its cost in the two lone 1-thread runs of the same view (thread CPU, each
    run's normalised to 1, averaged; tiles matched by their rectangles). Both workers sweep the same
    frame at once, so this compares their speeds free of the drift between runs."""
    weight = {}
    for lone in (lone_a, lone_b):
        total = sum(cpu for _, _, cpu in lone["tile_cpu"])
        for rect, _, cpu in lone["tile_cpu"]:
            weight[tuple(rect)] = weight.get(tuple(rect), 0.0) + cpu / total / 2
    share = {}
    for rect, worker, _ in two["tile_cpu"]:
        share[worker] = share.get(worker, 0.0) + weight[tuple(rect)]
    return sorted(share.values(), reverse=True)


def positive(text):
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"a positive integer, got '{text}'")
    return int(text)


def case_list(text):
    cases = []
    for c in text.split(","):
        parts = c.split(":")
        if len(parts) != 2 or not parts[0] or not parts[1].isdigit() or int(parts[1]) < 1:
            raise argparse.ArgumentTypeError(f"'{c}' is not DATASET:SIZE")
        cases.append((parts[0], int(parts[1])))
    return cases


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("--rounds", type=positive, default=3)
    ap.add_argument("--views", type=positive, default=10)
    ap.add_argument("--cases", type=case_list, default="spx:1024,spx1:1024,spx2:1024",
                    help="DATASET:SIZE,... (a generated mesh by its bare name: cube:64, not cube:8:64)")
    ap.add_argument("--json", help="write every run's summary here")
    a = ap.parse_args()
    cases = a.cases
    cores = sorted(os.sched_getaffinity(0))[:2]
    if len(cores) < 2:
        sys.exit("two_thread_question.py: needs two cores to run on, has " + str(len(cores)))
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for rnd in range(a.rounds):
            print(f"round {rnd + 1}/{a.rounds}, load {open('/proc/loadavg').read().split()[0]}", file=sys.stderr)
            for ds, size in cases:
                for p in (1, 2):
                    s = summarise(run_case(a.binary, ds, size, p, a.views, os.path.join(tmp, "stats.json")))
                    runs.setdefault((ds, size, p), []).append(s)
                for core in cores:
                    s = summarise(run_case(a.binary, ds, size, 1, a.views, os.path.join(tmp, "stats.json"), core))
                    runs.setdefault((ds, size, f"1@{core}"), []).append(s)
                paths = [os.path.join(tmp, f"together-{c}.json") for c in cores]
                for core, record in zip(cores, run_together(a.binary, ds, size, a.views, paths, cores)):
                    runs.setdefault((ds, size, f"1@{core}+"), []).append(summarise(record))
    print("| case | p | frame s | set-up s | cull s | sweep s | outside-sweep share | bound, sweep halved | speedup | "
          "sweep speedup | sweep CPU/wall per worker | faults/frame | 1-thread sweep s, pinned to core "
          + " / ".join(str(c) for c in cores) + " | sweep speedup the cores allow | the same, both run at once | "
          "sweep speedup they allow together | sweep CPU at p = 2 over the lone cores' |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for ds, size in cases:
        med = lambda p, k: statistics.median(s[k] for s in runs[(ds, size, p)])
        one, sweep_one = med(1, "frame_s"), med(1, "sweep_s")
        pinned = [med(f"1@{c}", "sweep_s") for c in cores]
        # Per round, as the cores' speeds drift between rounds; then the median.
        def allowed_by(suffix):
            return statistics.median(
                core_bound(r1["sweep_s"], ra["sweep_s"], rb["sweep_s"])
                for r1, ra, rb in zip(runs[(ds, size, 1)], runs[(ds, size, f"1@{cores[0]}{suffix}")],
                                      runs[(ds, size, f"1@{cores[1]}{suffix}")]))
        allowed, allowed_together = allowed_by(""), allowed_by("+")
        together = [med(f"1@{c}+", "sweep_s") for c in cores]
        lone_cpu = [med(f"1@{c}", "sweep_cpu_s") for c in cores]
        cpu_growth = med(2, "sweep_cpu_s") * core_bound(1, *lone_cpu) / 2  # over 2 / (1/c_a + 1/c_b)
        for p in (1, 2):
            last = runs[(ds, size, p)][-1]
            ratio = ", ".join(f"{v:.2f}" for v in last["sweep_cpu_over_wall_by_worker"].values() if v is not None)
            outside = med(p, "frame_s") - med(p, "sweep_s")  # set-up, culling and the rest, at p
            bound = one / (outside + sweep_one / p)
            print(f"| {ds} {size} | {p} | {med(p, 'frame_s'):.4f} | {med(p, 'setup_s'):.4f} | {med(p, 'cull_s'):.4f} | "
                  f"{med(p, 'sweep_s'):.4f} | {outside / med(p, 'frame_s'):.3f} | {bound:.2f} | "
                  f"{one / med(p, 'frame_s'):.2f} | {sweep_one / med(p, 'sweep_s'):.2f} | {ratio} | "
                  f"{med(p, 'page_faults_per_frame'):.0f} | "
                  + (" / ".join(f"{t:.4f}" for t in pinned) + f" | {allowed:.2f} | "
                     + " / ".join(f"{t:.4f}" for t in together) + f" | {allowed_together:.2f} | {cpu_growth:.3f} |"
                     if p == 2 else "| | | | |"))
    # Round by round: the cores' speeds drift between rounds (and which core the unpinned 1-thread
    # run lands on decides its speed), so the 2-thread sweep is set against the lone cores of its
    # own round: the time two workers at those speeds need, and the busier worker's work share.
    print()
    print("Per round: the 2-thread sweep against the two cores' own speeds in the same round. \"pair time\": "
          "1 / (1/s_a + 1/s_b), what two workers at the lone cores' speeds need. \"Larger work share\": of the "
          "last frame's tiles, weighed by their cost in the lone runs, the share the busier 2-thread worker "
          "swept (0.5: the two went equally fast), against the share the lone cores' speeds give the faster "
          "one, max(1/s_a, 1/s_b) / (1/s_a + 1/s_b).")
    print()
    print("| case | round | 1-thread sweep s (unpinned) | pinned to core " + " / ".join(str(c) for c in cores)
          + " | 2-thread sweep s | speedup | the cores allow | 2-thread sweep over pair time | "
          "larger work share, measured / from the lone cores |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ds, size in cases:
        rows = zip(runs[(ds, size, 1)], runs[(ds, size, f"1@{cores[0]}")], runs[(ds, size, f"1@{cores[1]}")],
                   runs[(ds, size, 2)])
        for rnd, (r1, ra, rb, r2) in enumerate(rows, 1):
            pair = 1 / (1 / ra["sweep_s"] + 1 / rb["sweep_s"])
            faster = max(1 / ra["sweep_s"], 1 / rb["sweep_s"]) * pair
            shown = f"{work_shares(r2, ra, rb)[0]:.3f} / {faster:.3f}"
            print(f"| {ds} {size} | {rnd} | {r1['sweep_s']:.4f} | {ra['sweep_s']:.4f} / {rb['sweep_s']:.4f} | "
                  f"{r2['sweep_s']:.4f} | {r1['sweep_s'] / r2['sweep_s']:.2f} | "
                  f"{core_bound(r1['sweep_s'], ra['sweep_s'], rb['sweep_s']):.2f} | {r2['sweep_s'] / pair:.3f} | "
                  f"{shown} |")
    every = [s for v in runs.values() for s in v]
    revisions = sorted({s["revision"][:12] + (" (dirty)" if s["dirty"] else "") for s in every})
    others = [s["others_cores"] for s in every if s["others_cores"] is not None]
    print()
    print(f"binary: {', '.join(revisions)}; {a.rounds} rounds, medians; other processes while the runs went: "
          + (f"median {statistics.median(others):.2f} cores, max {max(others):.2f}" if others else "not recorded"))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({f"{k[0]}:{k[1]}:p{k[2]}": v for k, v in runs.items()}, f, indent=1)


if __name__ == "__main__":
    main()
