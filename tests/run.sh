#!/usr/bin/env bash
# Builds and runs the tests. See --help.
set -euo pipefail
usage() {
  cat <<'TEXT'
usage: ./tests/run.sh [--fast | --long] [--help]

  (none)   what CI runs: g++ and clang++ Release builds of everything with -Wall -Wextra -Werror (the g++
           build also with the LAMMPS host, examples/hosts/lammps, and its tests, CTest label "lammps", through the
           driver on Debian's LAMMPS; then LAMMPS built from Debian's source package with its PLUGIN package,
           once, and the "lammps" tests again through the plugin in its own lmp),
           a clang++ AddressSanitizer + UndefinedBehaviorSanitizer build of the tests with a 10 s
           libFuzzer run (CTest label "fuzz"), and every test but the long stability sweeps (label "long")
  --fast   the edit-compile loop: one g++ Release build and the tests that run in seconds
           (all but the labels long, install, options and lammps)
  --long   as without options, plus the long stability sweeps
  --help   this text

On Debian 12 run as root it installs the packages it needs first (examples/install-debian-deps.sh).
Build folders: build/gcc-release, build/lammps-src (LAMMPS from source), build/lammps-plugin, build/clang-release,
build/sanitize.
TEXT
}
mode=ci
case ${1:-} in
  "") ;;
  --fast | --long) mode=${1#--} ;;
  --help | -h)
    usage
    exit 0
    ;;
  *)
    echo "tests/run.sh: unknown option '$1'" >&2
    usage >&2
    exit 2
    ;;
esac
(($# <= 1)) || { echo "tests/run.sh: one option at most" >&2; exit 2; }

root=$(cd "$(dirname "$0")/.." && pwd)
"$root/examples/install-debian-deps.sh"
jobs=$(nproc)

run() {  # name, ctest label exclusion, then extra cmake arguments
  local dir="$root/build/$1" exclude=$2
  shift 2
  echo "== $(basename "$dir")" >&2
  cmake -S "$root" -B "$dir" -G Ninja -DMICROCONTACT_WERROR=ON "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" ${exclude:+-LE "$exclude"}
}

# The lammps tests once more, through the plugin in the stock lmp of a LAMMPS built from Debian's source package
# (examples/hosts/lammps/build-lammps.sh; cached in build/lammps-src, so built once: about 7 minutes on 2 idle cores).
plugin() {
  local lammps=$root/build/lammps-src dir=$root/build/lammps-plugin
  echo "== $(basename "$dir")" >&2
  JOBS=$jobs "$root/examples/hosts/lammps/build-lammps.sh" "$lammps"
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ -DMICROCONTACT_BUILD_LAMMPS=ON \
    -DMICROCONTACT_WERROR=ON -DMICROCONTACT_LAMMPS_ROUTE=plugin -DCMAKE_PREFIX_PATH="$lammps/install" -DLAMMPS_FMT_DIR="$lammps/source/src" \
    -DLAMMPS_PLUGIN_DIR="$lammps/source/src" >/dev/null
  cmake --build "$dir" -j "$jobs" --target lammps_tests
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" -L lammps
}

case $mode in
  fast) run gcc-release 'long|install|options|lammps' -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ \
    -DMICROCONTACT_BUILD_LAMMPS=ON ;;
  ci | long)
    long='long|'
    [[ $mode == long ]] && long=''
    run gcc-release "${long%|}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ -DMICROCONTACT_BUILD_LAMMPS=ON
    plugin
    run clang-release "${long}options" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++
    # The sanitizers check the code the tests run; the benchmarks and the packaging are checked above.
    run sanitize "${long}install|options" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DMICROCONTACT_SANITIZE=ON -DMICROCONTACT_BUILD_BENCH=OFF -DMICROCONTACT_FUZZ=ON
    ;;
esac
