#!/usr/bin/env bash
# The first-touch record: zsweep_first_touch (benchmarks/first_touch) with the tree's revision,
# the load average before and after, and the kernel's free page reporting setting, which decides
# how soon freed memory goes back to the host.
#
#   scripts/first_touch.sh [BINARY] [-- ARGS...]   (default build/release/bin/zsweep_first_touch)
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
cd "$(dirname "$0")/.."
bin="build/release/bin/zsweep_first_touch"
if [[ $# -gt 0 && "$1" != "--" ]]; then bin="$1"; shift; fi
[[ "${1:-}" == "--" ]] && shift
[[ -x "$bin" ]] || { echo "first_touch.sh: $bin: not an executable (cmake --build build/release --target zsweep_first_touch)" >&2; exit 1; }
dirty=""
[[ -z "$(git status --porcelain -- benchmarks/first_touch 2>/dev/null)" ]] || dirty=" (benchmarks/first_touch differs from it)"
echo "revision: $(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)$dirty; $(getconf _NPROCESSORS_ONLN) cores online; kernel $(uname -r)"
reporting="$(tr ' ' '\n' < /proc/cmdline | grep '^page_reporting' || true)"
echo "free page reporting: ${reporting:-not set on the kernel command line}"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$bin" "$@"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
