#!/usr/bin/env bash
# Two zsweep binaries on one case, alternated and pinned to one core: the A/B check for a change
# to the renderer. This machine's two vCPUs are not equally fast (at times one is much slower
# than the other, and its speed wanders within minutes), so a comparison that lets the scheduler
# place each run measures the cores as much as the binaries; on one core the two binaries meet
# the same drift, and a ratio of neighbouring runs cancels most of it.
#
#   scripts/ab_pinned.sh BASE NEW ROUNDS -- RENDER_ARGS...
#     e.g. scripts/ab_pinned.sh ../base/build/release/bin/zsweep build/release/bin/zsweep 8 -- \
#            post --size 1024 --threads 1 --repeat 3
#   ZS_AB_CORE (default 0): the core both binaries run on.
# Each round runs both (the order alternating) and takes each run's median frame
# (results.median_total_s); prints every run, the median over rounds of new/base, the ratio of
# the fastest runs, each binary's revision and the load average before and after.
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" || $# -lt 5 || "${4:-}" != "--" ]]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'
  [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]] && exit 0 || exit 2
fi
base="$1" new="$2" rounds="$3"
shift 4
core="${ZS_AB_CORE:-0}"
for b in "$base" "$new"; do [[ -x "$b" ]] || { echo "ab_pinned.sh: $b: not an executable" >&2; exit 1; }; done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "ab_pinned.sh: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

source "$(dirname "${BASH_SOURCE[0]}")/binary_revision.sh"
echo "case: render $*; core $core; $rounds rounds"
echo "base: $base, revision $(binary_revision "$base")"
echo "new:  $new, revision $(binary_revision "$new")"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 0; r < rounds; ++r)); do
  if ((r % 2)); then order="new base"; else order="base new"; fi
  for w in $order; do
    bin="$base"; [[ "$w" == new ]] && bin="$new"
    taskset -c "$core" "$bin" render "$@" >"$out/run.json" 2>"$out/err.txt" ||
      { echo "ab_pinned.sh: $w run failed:" >&2; tail -5 "$out/err.txt" >&2; exit 1; }
    t="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["results"]["median_total_s"])' "$out/run.json")"
    echo "$w $t" >>"$out/times.txt"
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out/times.txt" <<'PY'
import statistics, sys
runs = {"base": [], "new": []}
for line in open(sys.argv[1]):
    w, t = line.split()
    runs[w].append(float(t))
b, n = runs["base"], runs["new"]
print("base runs:", " ".join(f"{x:.4f}" for x in b))
print("new runs: ", " ".join(f"{x:.4f}" for x in n))
ratios = [y / x for x, y in zip(b, n)]
print(f"new/base: median over {len(ratios)} rounds {statistics.median(ratios):.3f} "
      f"(rounds {min(ratios):.3f}-{max(ratios):.3f}); fastest run against fastest {min(n) / min(b):.3f}")
PY
