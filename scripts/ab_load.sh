#!/usr/bin/env bash
# Loading a mesh with several zsweep binaries, alternated: the A/B check for a change to the
# readers, subdivision or topology. `zsweep info DATASET` times the load (read_s: reading with
# subdivision) and the topology with its mesh check (topology_s) on every hardware thread, as
# `render` loads by default.
#
#   scripts/ab_load.sh ROUNDS DATASET BINARY...
#     e.g. scripts/ab_load.sh 6 spx3 ../base/build/release/bin/zsweep build/release/bin/zsweep
# Each round runs every binary once, the order rotating by one each round. Prints every run,
# then per binary the medians of read_s, topology_s and their sum, and each sum's ratio to the
# first binary's; each binary's revision and the load average before and after.
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" || $# -lt 3 ]]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]] && exit 0 || exit 2
fi
rounds="$1" ds="$2"
shift 2
bins=("$@")
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "ab_load.sh: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
for b in "${bins[@]}"; do [[ -x "$b" ]] || { echo "ab_load.sh: $b: not an executable" >&2; exit 1; }; done
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

source "$(dirname "${BASH_SOURCE[0]}")/binary_revision.sh"
for i in "${!bins[@]}"; do echo "binary $i: ${bins[$i]}, revision $(binary_revision "${bins[$i]}")"; done
echo "case: info $ds; $rounds rounds"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
n="${#bins[@]}"
for ((r = 0; r < rounds; ++r)); do
  for ((k = 0; k < n; ++k)); do
    i=$(((k + r) % n))
    "${bins[$i]}" info "$ds" >"$out/info.json"
    python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(sys.argv[2], sys.argv[3], r["read_s"], r["topology_s"])' \
      "$out/info.json" "$r" "$i" | tee -a "$out/runs.txt"
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out/runs.txt" "$n" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    _, i, read, topo = line.split()
    runs.setdefault(int(i), []).append((float(read), float(topo)))
first = None
for i in range(int(sys.argv[2])):
    rs = runs[i]
    read = statistics.median(r for r, _ in rs)
    topo = statistics.median(t for _, t in rs)
    total = statistics.median(r + t for r, t in rs)
    first = first or total
    print(f"binary {i}: read_s {read:.3f} topology_s {topo:.3f} load {total:.3f} "
          f"(ratio to binary 0: {total / first:.3f}; medians of {len(rs)} runs)")
PY
