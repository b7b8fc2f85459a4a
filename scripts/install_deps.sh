#!/usr/bin/env bash
# Installs the Debian 12 packages zsweep needs, only those missing (idempotent; no-op when all present).
set -euo pipefail
# libcurl4-openssl-dev and libssl-dev: `zsweep data fetch` (HTTP downloads, SHA-256 checks);
# python3 (with matplotlib) also runs the tests' loopback HTTP server. libopenmpi-dev and
# openmpi-bin: the distributed renderer (zsweep-mpi) and its tests (ctest -L mpi); the rest builds
# and passes without them. time: /usr/bin/time -v, the peak RSS of scripts/large_mesh_targets.sh
# (and its test).
packages=(build-essential cmake pkg-config libtbb-dev nlohmann-json3-dev catch2 libbenchmark-dev
          libpapi-dev papi-tools libpng-dev zlib1g-dev libcerf-dev valgrind python3-matplotlib python3-mpmath
          libcurl4-openssl-dev libssl-dev libpugixml-dev liblz4-dev liblzma-dev libopenmpi-dev openmpi-bin time)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install_deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
