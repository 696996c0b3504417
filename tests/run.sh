#!/usr/bin/env bash
# Builds everything and runs all tests: g++ and clang++ with -Werror, then AddressSanitizer +
# UndefinedBehaviorSanitizer. Long sweeps (CTest label "long") run only with --long.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/cmake/install-debian-deps.sh"
jobs=$(nproc)
exclude=(-LE long)
[[ ${1:-} == --long ]] && exclude=()

run() {  # name, then extra cmake arguments
  local dir="$root/build/$1"; shift
  echo "== $(basename "$dir")" >&2
  cmake -S "$root" -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" "${exclude[@]}"
}

run gcc-release -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++
run clang-release -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++
run sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DMICROCONTACT_SANITIZE=ON
