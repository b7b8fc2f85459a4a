#!/usr/bin/env python3
"""Two workers against the lone cores, tile by tile, for each scheduler.

Each round renders the case on 1 thread pinned to core 0, then pinned to core 1, then on 2
threads with each scheduler (static, dynamic, work-stealing), all with --stats, and matches the
last frame's tiles by rectangle. It prints, per scheduler, the 2-thread sweep over the pair time
of that round's lone cores, 1 / (1/s_0 + 1/s_1), and for each worker the CPU its tiles took over
what a lone core spent on the same tiles, the core whose ratio is nearer 1 (1.00: a worker sweeps
its tiles as fast as a process alone on its core). A ratio above 1 that one scheduler shows and another does not is a
cost of which tiles share a worker, not of the cores.

  python3 scripts/scheduler_tile_cpu.py BINARY [--rounds N] [--repeat N] -- RENDER_ARGS...
    e.g. ... build/release/bin/zsweep --rounds 2 -- spx --size 1024 --tf SPX.TF
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

SCRIPTS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, SCRIPTS)  # also when loaded by path, as the tests do
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from two_thread_question import positive  # noqa: E402

SCHEDULERS = ("static", "dynamic", "work-stealing")


def render(binary, args, stats, pin=None):
    cmd = (["taskset", "-c", str(pin)] if pin is not None else []) + [binary, "render", *args, "--stats", stats]
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"scheduler_tile_cpu.py: {' '.join(cmd)} failed:\n{done.stderr.strip()}")
    results = json.load(open(stats))["results"]
    tiles = {tuple(t["rect"].values()) if isinstance(t["rect"], dict) else tuple(t["rect"]): t for t in results["tiles"]}
    return tiles, results["totals"]["sweep_s"]


def revision(binary):
    """The revision the binary records, as the shell A/B scripts print it (binary_revision.sh)."""
    return subprocess.run(["bash", "-c", 'source "$1/binary_revision.sh" && binary_revision "$2"', "-", SCRIPTS, binary],
                          capture_output=True, text=True).stdout.strip()


def worker_ratios(two, lone):
    """Per worker of the 2-thread frame: its tiles' CPU over a lone core's on the same tiles, for
    the lone core whose ratio is nearer 1 (the core the worker most likely ran on: the records do
    not say, and on uneven cores the other one is off by their speed ratio)."""
    ratios = []
    for w in (0, 1):
        mine = [k for k, t in two.items() if t["worker"] == w]
        cpu = sum(two[k]["cpu_s"] for k in mine)
        each = [cpu / sum(core[k]["cpu_s"] for k in mine) for core in lone] if mine else []
        ratios.append(min(each, key=lambda r: abs(math.log(r))) if each else None)
    return ratios


def ratio_text(r):
    return "none" if r is None else f"{r:.3f}"  # none: a worker that swept no tile (a tiny frame)


def main():
    argv = sys.argv[1:]
    render_args = []
    if "--" in argv:
        cut = argv.index("--")
        argv, render_args = argv[:cut], argv[cut + 1:]
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("binary")
    parser.add_argument("--rounds", type=positive, default=2)
    parser.add_argument("--repeat", type=positive, default=5, help="frames per run (the stats keep the last)")
    opts = parser.parse_args(argv)
    if not render_args:
        parser.error("RENDER_ARGS after -- (at least the mesh) are required")
    if not os.access(opts.binary, os.X_OK):
        sys.exit(f"scheduler_tile_cpu.py: {opts.binary}: not an executable")
    if not {0, 1} <= os.sched_getaffinity(0):
        sys.exit("scheduler_tile_cpu.py: needs two cores to run on (0 and 1)")
    args = [*render_args, "--repeat", str(opts.repeat)]
    with open("/proc/loadavg") as f:
        print(f"binary: {revision(opts.binary)}; case: render {' '.join(render_args)} --repeat {opts.repeat}; "
              f"{opts.rounds} rounds; load before: {' '.join(f.read().split()[:3])}")
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        for r in range(1, opts.rounds + 1):
            lone = []
            sweeps = []
            for core in (0, 1):
                tiles, sweep = render(opts.binary, [*args, "--threads", "1"], stats, core)
                lone.append(tiles)
                sweeps.append(sweep)
            pair = 1 / (1 / sweeps[0] + 1 / sweeps[1])
            cells = [f"round {r}: lone sweep core 0 {sweeps[0]:.4f} s, core 1 {sweeps[1]:.4f} s"]
            for scheduler in SCHEDULERS:
                two, sweep = render(opts.binary, [*args, "--threads", "2", "--scheduler", scheduler], stats)
                w0, w1 = worker_ratios(two, lone)
                cells.append(f"{scheduler}: sweep {sweep:.4f} s = {sweep / pair:.3f} of pair, worker tile CPU / lone {ratio_text(w0)} {ratio_text(w1)}")
            print(" | ".join(cells), flush=True)
    with open("/proc/loadavg") as f:
        print(f"load after: {' '.join(f.read().split()[:3])}")


if __name__ == "__main__":
    main()
