#!/usr/bin/env bash
# Issue 18's large-mesh targets, measured interleaved against a baseline binary on one machine.
# Each round, for each binary (alternating which goes first):
#   - load: `zsweep info DATASET` (read_s includes subdivision, topology_s the topology);
#   - turntable: VIEWS views about y at SIZE² on THREADS threads. The new binary renders them with
#     one renderer (`render --turntable VIEWS`); a binary without --turntable renders each view in
#     its own process (`render --rot-y DEG`), which is what every frame cost before. Peak RSS from
#     /usr/bin/time -v (whole process), frame times from the records (loading excluded).
# Each run also gives its mean sweep and its mean set-up + culling per frame, so the medians say
# which phase a difference in frame time comes from.
# Prints one line per run and the medians; run it on a quiet machine.
#
#   scripts/large_mesh_targets.sh NEW_BINARY BASE_BINARY [ROUNDS] [DATASET] [SIZE] [THREADS] [VIEWS]
#     defaults: 3 rounds, spx3, 1024, 2 threads, 10 views. BASE_BINARY is built from its
#     revision in a worktree of its own (see scripts/speed_targets.sh).
# Targets: mean frame NEW ≤ 0.5× BASE; (set-up + culling) ≤ 15% of NEW's frame; NEW's peak RSS
# ≤ 1.2 GB; NEW's load (read_s + topology_s) ≤ 0.5× BASE's.
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" || $# -lt 2 ]]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]] && exit 0 || exit 2
fi
new="$1" base="$2"
rounds="${3:-3}"; ds="${4:-spx3}"; size="${5:-1024}"; threads="${6:-2}"; views="${7:-10}"
[[ -x /usr/bin/time ]] || { echo "large_mesh_targets.sh: needs /usr/bin/time for the peak RSS (Debian: time)" >&2; exit 1; }
for b in "$new" "$base"; do [[ -x "$b" ]] || { echo "large_mesh_targets.sh: $b: not an executable" >&2; exit 1; }; done
for a in rounds:"$rounds" size:"$size" threads:"$threads" views:"$views"; do
  [[ "${a#*:}" =~ ^[1-9][0-9]*$ ]] ||
    { echo "large_mesh_targets.sh: ${a%%:*} must be a positive integer, got '${a#*:}'" >&2; exit 2; }
done
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
has_turntable() { "$1" render --help 2>&1 | grep -q -- '--turntable'; }
field() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
rss() { grep 'Maximum resident set size' "$1" | awk '{print $NF * 1024}'; }

run_binary() {  # label binary round
  local label="$1" bin="$2" r="$3"
  "$bin" info "$ds" >"$out/info.json"  # every hardware thread, as render loads by default
  local load; load="$(field "$out/info.json" 'r["read_s"] + r["topology_s"]')"
  local mean setup peak sweep setup_cull
  if has_turntable "$bin"; then
    /usr/bin/time -v "$bin" render "$ds" --size "$size" --threads "$threads" --turntable "$views" \
      >"$out/tt.json" 2>"$out/time.txt"
    mean="$(field "$out/tt.json" 'r["results"]["turntable"]["mean_total_s"]')"
    sweep="$(field "$out/tt.json" 'sum(f["sweep_s"] for f in r["results"]["turntable"]["frames"]) / len(r["results"]["turntable"]["frames"])')"
    setup_cull="$(field "$out/tt.json" 'sum(f["setup_s"] + f["cull_s"] for f in r["results"]["turntable"]["frames"]) / len(r["results"]["turntable"]["frames"])')"
    peak="$(rss "$out/time.txt")"
  else
    local sum=0 su=0 sw=0 peak_max=0
    for ((v = 0; v < views; ++v)); do
      local deg; deg="$(python3 -c "print(360.0 * $v / $views)")"
      /usr/bin/time -v "$bin" render "$ds" --size "$size" --threads "$threads" --rot-y "$deg" \
        >"$out/one.json" 2>"$out/time.txt"
      sum="$(field "$out/one.json" "$sum + (r['results']['totals']['total_s'] if 'results' in r else r['frame']['total_s'])")"
      su="$(field "$out/one.json" "$su + (r['results']['totals']['setup_s'] + r['results']['totals']['cull_s'] if 'results' in r else r['frame']['setup_s'] + r['frame']['cull_s'])")"
      sw="$(field "$out/one.json" "$sw + (r['results']['totals']['sweep_s'] if 'results' in r else r['frame']['sweep_s'])")"
      local p; p="$(rss "$out/time.txt")"; ((p > peak_max)) && peak_max="$p"
    done
    mean="$(python3 -c "print($sum / $views)")"; peak="$peak_max"
    sweep="$(python3 -c "print($sw / $views)")"; setup_cull="$(python3 -c "print($su / $views)")"
  fi
  setup="$(python3 -c "print($setup_cull / $mean)")"  # the frames' share: both are means over the views
  echo "$label round=$r load_s=$load mean_frame_s=$mean mean_sweep_s=$sweep mean_setup_cull_s=$setup_cull" \
    "setup_cull_share=$setup peak_rss_bytes=$peak" | tee -a "$out/runs.txt"
}

source "$(dirname "${BASH_SOURCE[0]}")/binary_revision.sh"
echo "new:  $new, revision $(binary_revision "$new")"
echo "base: $base, revision $(binary_revision "$base")"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; ++r)); do
  if ((r % 2)); then run_binary new "$new" "$r"; run_binary base "$base" "$r"
  else run_binary base "$base" "$r"; run_binary new "$new" "$r"; fi
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out/runs.txt" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    label, *kv = line.split()
    d = dict(x.split("=") for x in kv)
    runs.setdefault(label, []).append({k: float(v) for k, v in d.items() if k != "round"})
med = {l: {k: statistics.median(r[k] for r in rs) for k in rs[0]} for l, rs in runs.items()}
for l, m in med.items():
    print(l, " ".join(f"{k}={v:.4g}" for k, v in m.items()))
if "base" in med and "new" in med:
    print(f"new/base: mean frame {med['new']['mean_frame_s'] / med['base']['mean_frame_s']:.3f}, "
          f"sweep {med['new']['mean_sweep_s'] / med['base']['mean_sweep_s']:.3f}, "
          f"set-up + culling {med['new']['mean_setup_cull_s'] / med['base']['mean_setup_cull_s']:.3f}, "
          f"load {med['new']['load_s'] / med['base']['load_s']:.3f}, "
          f"peak RSS {med['new']['peak_rss_bytes'] / med['base']['peak_rss_bytes']:.3f}")
PY
