#!/usr/bin/env bash
# The distributed renderer against threads on one machine (issue 20). Run it on a quiet machine:
# every number in its summary comes from the records it writes beside it. Needs the release
# build with MPI (zsweep, zsweep-mpi) and the shared datasets (Post; ZS_DATA_DIR).
#  1. Overhead: Post 1024², `mpirun -np 2 zsweep-mpi render --threads 1` (both tile transfers)
#     against one process `zsweep render --threads 2`, interleaved RUNS times (each run one
#     launch rendering FRAMES frames, its median frame kept); the medians over runs, the ratio,
#     and the communication share of the distributed frames.
#  2. The mesh onto both ranks: `--mesh-from each` against `root`, interleaved RUNS times.
#  3. Simulator: the network calibrated (np 2), np 2, 3, 4 frames recorded (--threads 1,
#     interleaved RUNS times with the trace: 1-, 2-, 3- and 4-thread frames of the view in one
#     process), and `zsweep-mpi predict` for each round's np runs from that round's own trace
#     (check-R.json), the error of each np the median over rounds; predictions for 16..1024 ranks
#     from every round's trace (each tile's median).
# Writes the records (frame, distributed-frame, network-model, distributed-check; `zsweep
# validate OUT` checks them) and summary.md under OUT; `uptime` before and after each part.
# With OUT = reports/results/mpi (the committed place) it also rewrites README.md's block between the bench_mpi markers with
# summary.md's overhead lines.
# Usage: bash scripts/bench_mpi.sh [RUNS (5)] [FRAMES (3)] [OUT (reports/out/mpi)]
# ZS_BENCH_SCENE replaces the scene (e.g. "gaussians:10 --size 96" for a smoke run of the script);
# ZS_BENCH_BIN the binaries' folder (build/release/bin), ZS_BENCH_MPIRUN the launcher (mpirun).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5} frames=${2:-3} out=${3:-reports/out/mpi}
B=${ZS_BENCH_BIN:-build/release/bin}
mpi=("${ZS_BENCH_MPIRUN:-mpirun}" --oversubscribe --allow-run-as-root)
read -r -a scene <<< "${ZS_BENCH_SCENE:-post --size 1024} --rot-y 30 --rot-x 20 --tiling 16x16 --scheduler dynamic"
mkdir -p "$out"
rm -f "$out"/*.json "$out"/*.tsv "$out"/summary.md
load() { uptime | sed 's/.*load average/load average/'; }

echo "== overhead: ${scene[0]}, np 2 x 1 thread against 1 process x 2 threads ($runs runs of $frames frames)"
echo "before: $(load)" | tee "$out/load-overhead.txt"
for r in $(seq 1 "$runs"); do
  $B/zsweep render "${scene[@]}" --threads 2 --repeat "$frames" > "$out/threads-$r.json" 2> /dev/null
  for t in isend gather; do
    "${mpi[@]}" -np 2 $B/zsweep-mpi render "${scene[@]}" --threads 1 --transfer "$t" --repeat "$frames" \
      --record "$out/np2-$t-$r.json" > /dev/null
  done
  for m in each root; do
    "${mpi[@]}" -np 2 $B/zsweep-mpi render "${scene[@]}" --threads 1 --mesh-from "$m" --record "$out/mesh-$m-$r.json" > /dev/null
  done
  echo "run $r of $runs done"
done
echo "after: $(load)" | tee -a "$out/load-overhead.txt"

echo "== simulator: np 2..4 x 1 thread, measured and predicted"
echo "before: $(load)" | tee "$out/load-simulator.txt"
"${mpi[@]}" -np 2 $B/zsweep-mpi calibrate --out "$out/network.json" > /dev/null
# The trace (1- to 4-thread frames of the view in one process: the tile costs, and how fast 2, 3 and
# 4 workers sharing the 2 cores run) is taken in every round between the distributed runs, and
# each round's runs are predicted from its own trace: this machine's speed drifts by tens of
# percent within minutes, more than the 15% the check allows.
traces=()
for r in $(seq 1 "$runs"); do
  round=()
  for t in 1 2 3 4; do
    $B/zsweep render "${scene[@]}" --threads "$t" --repeat "$frames" --stats "$out/trace-$t-$r.json" > /dev/null 2>&1
    round+=("$out/trace-$t-$r.json")
  done
  traces+=("${round[@]}")
  measured=()
  for np in 2 3 4; do
    "${mpi[@]}" -np "$np" $B/zsweep-mpi render "${scene[@]}" --threads 1 --repeat "$frames" --record "$out/sim-np$np-$r.json" > /dev/null
    measured+=("$out/sim-np$np-$r.json")
  done
  $B/zsweep-mpi predict "${scene[@]}" --threads 1 --network "$out/network.json" --measured "$(IFS=,; echo "${measured[*]}")" \
    --trace-records "$(IFS=,; echo "${round[*]}")" --ranks 16 --out "$out/check-$r.json" > /dev/null
done
$B/zsweep-mpi predict "${scene[@]}" --threads 1 --network "$out/network.json" \
  --trace-records "$(IFS=,; echo "${traces[*]}")" --ranks 16,32,64,128,256,512,1024 --out "$out/check.json" > /dev/null
# 16x16 tiles leave most of 1024 ranks idle: the same predictions on 64x64 tiles (4096).
fine=("${scene[@]}")
for i in "${!fine[@]}"; do [ "${fine[$i]}" = 16x16 ] && fine[$i]=64x64; done
$B/zsweep-mpi predict "${fine[@]}" --threads 1 --network "$out/network.json" \
  --ranks 16,32,64,128,256,512,1024 --out "$out/predict-64x64.json" > /dev/null
echo "after: $(load)" | tee -a "$out/load-simulator.txt"

mesh_default=$($B/zsweep-mpi render --help | sed -n '/--mesh-from/,/default:/p' | sed -n 's/.*(default: \([a-z]*\)).*/\1/p' | head -1)
python3 - "$out" "$runs" "$mesh_default" <<'PY' | tee "$out/summary.md"
import json, os, statistics, sys
out, runs, mesh_default = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rec = lambda name: json.load(open(os.path.join(out, name)))
med = statistics.median
def others(r):
    o = r["results"]["hosts"][0]["others_cores"]
    return o
def verdict(ok): return "holds" if ok else "does not hold"
threads = [rec(f"threads-{i}.json")["results"]["median_total_s"] for i in range(1, runs + 1)]
dist = {t: [rec(f"np2-{t}-{i}.json") for i in range(1, runs + 1)] for t in ("isend", "gather")}
t = med(threads)
print(f"<!-- written by scripts/bench_mpi.sh from the records in {out}/ -->")
print(f"### Overhead against threads on one machine ({rec('threads-1.json')['inputs']['dataset']}, "
      f"{rec('threads-1.json')['inputs']['camera']['width']}², 16x16 tiles, dynamic)")
print()
m = rec("threads-1.json")["context"]["machine"]
print(f"{runs} runs, interleaved, on {m['cores']} cores ({m['cpu_model']}); each run's median frame, then the median "
      f"over runs.")
print()
print("| | frame (s) | against 1 process × 2 threads | communication share | waiting share |")
print("|---|---|---|---|---|")
print(f"| 1 process, `--threads 2` | {t:.3f} | | | |")
ratios = {}
for name, rs in dist.items():
    f = med(r["results"]["frame_s"] for r in rs)
    c = med(r["results"]["balance"]["communication_share"] for r in rs)
    w = med(r["results"]["balance"]["waiting_share"] for r in rs)
    ratios[name] = (f / t - 1, c)
    print(f"| `-np 2 --threads 1 --transfer {name}` | {f:.3f} | {(f / t - 1) * 100:+.1f}% | {c * 100:.2f}% | {w * 100:.2f}% |")
print()
for name, (d, c) in ratios.items():
    print(f"- `{name}`: within 10% of threads: {verdict(abs(d) <= 0.10)} ({d * 100:+.1f}%); "
          f"communication ≤ 5% of the frame: {verdict(c <= 0.05)} ({c * 100:.2f}%)")
loads = [others(r) for rs in dist.values() for r in rs]
loads = [x for x in loads if x is not None]
if loads:
    print(f"- other processes while the np 2 frames ran: median {med(loads):.2f} cores, max {max(loads):.2f} "
          f"(records' `results.hosts[0].others_cores`)")
print()
mesh = {m: med(rec(f"mesh-{m}-{i}.json")["results"]["mesh_s"] for i in range(1, runs + 1)) for m in ("each", "root")}
faster = min(mesh, key=mesh.get)
print(f"Mesh onto both ranks (median of {runs}): every rank reading (`each`) {mesh['each']:.3f} s, "
      f"rank 0 reading and broadcasting (`root`) {mesh['root']:.3f} s; `{faster}` is faster"
      + (f", and is the default." if faster == mesh_default else f", but the default is `{mesh_default}`."))
print()
checks = [rec(f"check-{i}.json")["results"]["checks"] for i in range(1, runs + 1)]
print("### Simulator against measured frames (`--threads 1`)")
print()
print(f"Each round's np runs predicted from the trace taken just before them in that round ({runs} rounds); "
      "the medians over rounds.")
print()
print("| ranks | measured (s) | predicted (s) | error in each round | median error | communication share | other processes (cores) |")
print("|---|---|---|---|---|---|---|")
all_within = True
for k, first in enumerate(checks[0]):
    row = [c[k] for c in checks]
    errors = [c["relative_error"] for c in row]
    e = med(errors)
    all_within &= abs(e) <= 0.15
    o = [c["others_cores"] for c in row if c["others_cores"] is not None]
    print(f"| {first['ranks']} | {med(c['measured_s'] for c in row):.3f} | {med(c['predicted_s'] for c in row):.3f} | "
          + ", ".join(f"{x * 100:+.1f}%" for x in errors)
          + f" | {e * 100:+.1f}% | {med(c['measured_communication_share'] for c in row) * 100:.2f}% | "
          f"{'n/a' if not o else f'{max(o):.2f} max'} |")
print()
print(f"Every np's median error within 15%: {verdict(all_within)}.")
print()
r = rec("check.json")["results"]
print("Predicted, one rank per node, 1 thread each (Table 1 style):")
print()
print("| ranks | frame (s) | set-up (s) | sweeps (s) | transfer tail (s) | counter queueing Σ (s) | bytes to rank 0 | efficiency |")
print("|---|---|---|---|---|---|---|---|")
for p in r["predictions"]:
    print(f"| {p['ranks']} | {p['frame_s']:.4f} | {p['setup_s']:.4f} | {p['sweep_s']:.4f} | {p['transfer_tail_s']:.5f} | "
          f"{p['counter_wait_s']:.6f} | {p['bytes_to_root']:.0f} | {p['efficiency']:.3f} |")
print()
fine = rec("predict-64x64.json")["results"]
print(f"The same on 64x64 tiles ({fine['trace']['tiles']} tiles; 1-thread frame {fine['trace']['one_thread_frame_s']:.3f} s):")
print()
print("| ranks | frame (s) | transfer tail (s) | counter queueing Σ (s) | efficiency |")
print("|---|---|---|---|---|")
for p in fine["predictions"]:
    print(f"| {p['ranks']} | {p['frame_s']:.4f} | {p['transfer_tail_s']:.5f} | {p['counter_wait_s']:.6f} | {p['efficiency']:.3f} |")
print()
for part in ("overhead", "simulator"):
    lines = open(os.path.join(out, f"load-{part}.txt")).read().strip().splitlines()
    print(f"- `uptime` around the {part} part: " + "; ".join(lines))
PY

if [ "$out" = reports/results/mpi ]; then
  python3 - README.md "$out/summary.md" <<'PY'
import sys
readme, summary = sys.argv[1], sys.argv[2]
text = open(readme).read()
begin, end = "<!-- bench_mpi: begin -->", "<!-- bench_mpi: end -->"
i, j = text.find(begin), text.find(end)
if i < 0 or j < i:
    sys.exit("bench_mpi.sh: README.md has no bench_mpi block")
lines = open(summary).read().split("\n### Simulator")[0].strip()
open(readme, "w").write(text[:i + len(begin)] + "\n" + lines + "\n" + text[j:])
print("README.md: the bench_mpi block rewritten from", summary)
PY
fi
