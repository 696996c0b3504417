#!/usr/bin/env bash
# Builds example targets in build/examples (Release, no tests or benchmarks), after installing what
# they need on Debian 12 (examples/install-debian-deps.sh MODE). usage: examples/build.sh MODE TARGET...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=$1
shift
"$root/examples/install-debian-deps.sh" "$mode"
build="$root/build/examples"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMICROCONTACT_BUILD_TESTS=OFF -DMICROCONTACT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target "$@"
