#!/usr/bin/env bash
# Sanitizer suites (issue 7): `asan` builds the asan preset (ASan + UBSan, RelWithDebInfo) and
# runs the whole default test suite; `tsan` builds the tsan preset and runs the threading tests
# (schedulers, allocators, thread counts, per-thread stats and counters, the hard cases).
# Usage: scripts/run_sanitizers.sh [asan|tsan|all]   (default: all). Installs nothing beyond
# scripts/install_deps.sh (gcc's own sanitizer runtimes). Any report fails the run.
# Cost on the quiet 2-core machine (2026-12-17): asan 2048 s (an old tree, nearly every file
# rebuilt, 27 min of it the build; 353 tests in 427 s), tsan 741 s from a clean tree.
# .ci/run runs each after the normal tests only when its estimate fits in the rest of its
# 30-minute budget: both on a quiet machine; under load asan (or, in between, tsan) is skipped
# with a message on stderr, and the full coverage is then this script run by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
jobs="$(nproc)"

# The tests TSan runs: every multi-threaded render (the [sweep] and [hard] cases cover the
# three schedulers at 1-8 threads with the four allocators, merged FrameStats and TileRecords),
# the worker pool and the schedulers' assignment rules ([pool]),
# per-thread counters and the schedule simulator's measured runs. ~[.] keeps hidden known-bug
# cases out (Catch2 v2 would otherwise let them match a tag); ~[process-exact] the counts of the
# whole process that TSan's shadow memory and its own thread change (tests/CMakeLists.txt).
tsan_spec='[sweep]~[slow]~[.]~[process-exact],[policy]~[slow]~[.]~[process-exact],[pool]~[slow]~[.]~[process-exact],[counters]~[slow]~[.]~[process-exact],[reports]~[slow]~[.]~[process-exact]'

run_asan() {
  bash scripts/install_deps.sh
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  # halt_on_error/abort: the first report fails its test; leaks are errors too, but for the
  # third-party ones .ci/lsan.supp names.
  ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1" \
  LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --preset asan -j "$jobs"
}

run_tsan() {
  bash scripts/install_deps.sh
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan -j "$jobs" --target zsweep_tests
  # .ci/tsan.supp lists third-party false positives only (see the file).
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/.ci/tsan.supp" \
    build/tsan/tests/zsweep_tests "$tsan_spec"
}

case "$what" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "run_sanitizers.sh: unknown suite '$what' (valid: asan, tsan, all)" >&2; exit 2 ;;
esac
