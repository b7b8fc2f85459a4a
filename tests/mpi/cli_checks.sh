#!/usr/bin/env bash
# zsweep-mpi end to end, for ctest (label mpi):
#   cli_checks.sh images ZSWEEP ZSWEEP_MPI MPIRUN  — images and PNG bytes equal to `zsweep render`'s
#       for -np 1..4 (rules, transfers, threads, tilings, both mesh sources), a valid record, --help
#       and a usage error without mpirun;
#   cli_checks.sh faults ZSWEEP ZSWEEP_MPI MPIRUN  — a rank killed by SIGKILL, a rank out of memory,
#       a bad mesh on one rank and a different mesh on one rank each end the whole job non-zero within
#       30 s with a message naming the rank and the cause, and leave no image;
#   cli_checks.sh bench ZSWEEP ZSWEEP_MPI MPIRUN   — scripts/bench_mpi.sh on a small scene: its
#       records validate and its summary states every verdict.
set -euo pipefail
what=$1 zsweep=$2 zmpi=$3 mpirun=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpi() { "$mpirun" --oversubscribe --allow-run-as-root "$@"; }
scene=(gaussians:10 --size 128 --rot-y 30 --rot-x 20)
# zsweep render prints a frame record (results.image_hash); zsweep-mpi render its frame summary.
hash_of() {
  python3 -c 'import json, sys
j = json.load(open(sys.argv[1]))
print(j["results"]["image_hash"] if "results" in j else j["image_hash"])' "$1" 2> /dev/null || true
}
fail() { echo "FAILED: $*" >&2; exit 1; }

images() {
  "$zsweep" render "${scene[@]}" --threads 1 --out "$tmp/one.png" > "$tmp/one.json"
  want=$(hash_of "$tmp/one.json")
  [ -n "$want" ] || fail "no image_hash from zsweep render"
  local cases=(
    "1|--scheduler dynamic --transfer isend --threads 2"
    "2|--scheduler static --transfer gather --threads 1 --mesh-from root"
    "3|--scheduler work-stealing --transfer isend --threads 2 --tiling adaptive"
    "4|--scheduler dynamic --transfer gather --threads 1 --tiling 13x7 --mesh-from root --repeat 2 --record $tmp/rec.json"
    "4|--scheduler work-stealing --transfer gather --threads 1 --tiling 8x8"
  )
  for c in "${cases[@]}"; do
    np=${c%%|*}
    read -r -a flags <<< "${c#*|}"
    rm -f "$tmp/mpi.png"
    mpi -np "$np" "$zmpi" render "${scene[@]}" "${flags[@]}" --out "$tmp/mpi.png" > "$tmp/mpi.json"
    got=$(hash_of "$tmp/mpi.json")
    [ "$got" = "$want" ] || fail "-np $np ${flags[*]}: image_hash $got, single process $want"
    cmp -s "$tmp/one.png" "$tmp/mpi.png" || fail "-np $np ${flags[*]}: the PNG differs from zsweep render's"
    echo "ok: -np $np ${flags[*]}"
  done
  grep -q '"kind": "distributed-frame"' "$tmp/rec.json" || fail "no distributed-frame record"
  grep -q '"ranks": 4' "$tmp/rec.json" || fail "the record does not say 4 ranks"
  # The network model and a prediction beside the measured frame: small, only to check them.
  mpi -np 2 "$zmpi" calibrate --grabs 500 --repeats 10 --out "$tmp/net.json" > /dev/null
  "$zmpi" predict "${scene[@]}" --threads 1 --tiling 13x7 --scheduler dynamic --network "$tmp/net.json" \
    --measured "$tmp/rec.json" --ranks 16,1024 --out "$tmp/check.json" > /dev/null
  # `zsweep validate` accepts all three but for what depends on where the test runs: a loaded
  # machine, a dirty or newer tree.
  "$zsweep" validate "$tmp/rec.json" "$tmp/net.json" "$tmp/check.json" > "$tmp/validate.out" || true
  grep -q '^3 record(s) checked' "$tmp/validate.out" || fail "zsweep validate: $(cat "$tmp/validate.out")"
  bad=$(grep '^FAIL' "$tmp/validate.out" | grep -v -E '^FAIL  [^:]*: (loaded|dirty|stale|unknown-revision):' || true)
  [ -z "$bad" ] || fail "zsweep validate refuses the mpi records:
$bad"
  echo "ok: the distributed-frame, network-model and distributed-check records validate"
  # Without mpirun: --help, and a usage error (exit 2) before MPI starts.
  "$zmpi" render --help > /dev/null || fail "zsweep-mpi render --help"
  # The same scene and render flags as zsweep render's (all but its per-process extras: the
  # counters, and the turntable of one process's kept renderer).
  "$zsweep" render --help | grep -o -- '^  --[a-z-]*' | sort > "$tmp/flags-render"
  "$zmpi" render --help | grep -o -- '^  --[a-z-]*' | sort > "$tmp/flags-mpi"
  missing=$(comm -23 "$tmp/flags-render" "$tmp/flags-mpi" | grep -v -x -E '  --(stats|counters|events|counter-backend|check-reference|turntable|out-each)' || true)
  [ -z "$missing" ] || fail "zsweep-mpi render lacks zsweep render's flags:$missing"
  set +e
  "$zmpi" render gaussians:10 --transfer carrier-pigeon 2> "$tmp/usage.err"
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "a bad --transfer exits $rc, not 2"
  grep -q "zsweep-mpi render: unknown tile transfer 'carrier-pigeon'" "$tmp/usage.err" || fail "usage error: $(cat "$tmp/usage.err")"
}

# expect_failure NAME PATTERN... -- MPIRUN-ARGS: the job must exit non-zero within 30 s, its
# stderr must match every PATTERN (extended regex, case-insensitive), and no image be written.
expect_failure() {
  local name=$1
  shift
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  rm -f "$tmp/fault.png"
  local t0 rc t1
  t0=$(date +%s.%N)
  set +e
  timeout 60 "$mpirun" --oversubscribe --allow-run-as-root "$@" > "$tmp/fault.out" 2> "$tmp/fault.err"
  rc=$?
  set -e
  t1=$(date +%s.%N)
  local took
  took=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
  [ "$rc" != 0 ] || fail "$name: the job exited 0"
  [ "$rc" != 124 ] || fail "$name: the job hung (killed after 60 s)"
  awk -v t="$took" 'BEGIN { exit !(t < 30) }' || fail "$name: the job took ${took} s to end (limit 30 s)"
  for p in "${patterns[@]}"; do
    grep -Eqi "$p" "$tmp/fault.err" || fail "$name: stderr does not match '$p':
$(cat "$tmp/fault.err")"
  done
  [ ! -e "$tmp/fault.png" ] || fail "$name: an image was written"
  echo "ok: $name (exit $rc after ${took} s)"
}

faults() {
  expect_failure "a rank killed mid-frame" "rank 1" "signal 9|killed" -- \
    -np 3 "$zmpi" render "${scene[@]}" --threads 1 --fault 1:kill --out "$tmp/fault.png"
  expect_failure "a rank out of memory mid-frame" "rank 2 .*failed during frame 1: out of memory" -- \
    -np 3 "$zmpi" render "${scene[@]}" --threads 2 --scheduler static --fault 2:oom --out "$tmp/fault.png"
  printf 'OFF\n4 1\n0 0 0 0.5\n1 0 0\n' > "$tmp/bad.off"
  expect_failure "a bad mesh on one rank" "rank 1 .*failed reading the mesh '.*bad\.off'" "bad\.off:[0-9]+:" -- \
    -np 1 "$zmpi" render "${scene[@]}" --threads 1 --out "$tmp/fault.png" : \
    -np 1 "$zmpi" render "$tmp/bad.off" "${scene[@]:1}" --threads 1 --out "$tmp/fault.png"
  expect_failure "a different mesh on one rank" "rank 2 .*its mesh differs from rank 0's" -- \
    -np 2 "$zmpi" render "${scene[@]}" --threads 1 --out "$tmp/fault.png" : \
    -np 1 "$zmpi" render gaussians:9 "${scene[@]:1}" --threads 1 --out "$tmp/fault.png"
}

# scripts/bench_mpi.sh itself, on a small scene (1 run of 1 frame): every record it writes (16,
# the round's four trace frames and its check among them) is
# one `zsweep validate` accepts (but for where the test runs) and its summary states each verdict.
bench() {
  local root out=reports/out/mpi-bench-check
  root=$(cd "$(dirname "$0")/../.." && pwd)
  rm -rf "${root:?}/$out"
  ZS_BENCH_SCENE="gaussians:8 --size 64" ZS_BENCH_BIN="$(dirname "$zmpi")" ZS_BENCH_MPIRUN="$mpirun" \
    bash "$root/scripts/bench_mpi.sh" 1 1 "$out" > "$tmp/bench.out" 2>&1 || fail "bench_mpi.sh: $(tail -20 "$tmp/bench.out")"
  "$zsweep" validate "$root/$out" > "$tmp/validate.out" || true
  grep -q '^16 record(s) checked' "$tmp/validate.out" || fail "bench_mpi.sh's records: $(cat "$tmp/validate.out")"
  bad=$(grep '^FAIL' "$tmp/validate.out" | grep -v -E '^FAIL  [^:]*: (loaded|dirty|stale|unknown-revision):' || true)
  [ -z "$bad" ] || fail "zsweep validate refuses bench_mpi.sh's records:
$bad"
  for p in 'within 10% of threads: (holds|does not hold)' 'communication ≤ 5% of the frame: (holds|does not hold)' \
           'is faster' "Every np's median error within 15%: (holds|does not hold)" '^\| 1024 \|'; do
    grep -Eq "$p" "$root/$out/summary.md" || fail "bench_mpi.sh's summary lacks '$p'"
  done
  rm -rf "${root:?}/$out"
  echo "ok: bench_mpi.sh writes valid records and its summary"
}

"$what"
