#!/usr/bin/env bash
# dem2d on the default biaxial run, this tree side by side with an earlier commit (docs/performance.md, "dem2d:
# where a step's time goes"): ROUNDS interleaved runs of each to --strain-end 0.02 (pinned, the summary's
# ns_per_particle_step_cpu), then each build's instructions of a shearing step under callgrind (the run interrupted
# near its end, its checkpoint resumed under valgrind), counted by function and by how often each instruction runs.
#   bench/dem2d_profile.sh [BASE_COMMIT]     (default 3957a02)
# Writes docs/img/performance/dem2d_side_by_side.{csv,md} and dem2d_instructions.{csv,md}.
# Environment: BENCH_CPU (core to pin to, default 1; empty: no pinning), ROUNDS (default 3), TMPDIR.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
base=${1:-3957a02}
rounds=${ROUNDS:-3}
cpu=${BENCH_CPU-1}
work=${TMPDIR:-/tmp}/microcontact-dem2d-profile
out="$root/docs/img/performance"
command -v valgrind >/dev/null || { echo "dem2d_profile.sh: needs valgrind (apt-get install valgrind)" >&2; exit 2; }
git -C "$root" cat-file -e "$base^{commit}" 2>/dev/null ||
  { echo "dem2d_profile.sh: no commit '$base' in this clone's history (a full clone has it)" >&2; exit 2; }
mkdir -p "$work" "$out"

build() {  # build SOURCE_DIR BUILD_DIR: the biaxial example in Release
  cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMICROCONTACT_BUILD_TESTS=OFF \
    -DMICROCONTACT_BUILD_BENCH=OFF >/dev/null
  cmake --build "$2" --target biaxial -j 2 >/dev/null
}
if [[ ! -d $work/base-src ]]; then git -C "$root" worktree add --detach "$work/base-src" "$base" >/dev/null; fi
git -C "$work/base-src" checkout --quiet --detach "$base"
build "$work/base-src" "$work/base-build"
build "$root" "$work/this-build"
declare -A binary=([$base]="$work/base-build/examples/apps/biaxial/biaxial"
  ["this tree"]="$work/this-build/examples/apps/biaxial/biaxial")
pin=()
if [[ -n $cpu ]] && command -v taskset >/dev/null && taskset -c "$cpu" true 2>/dev/null; then
  pin=(taskset -c "$cpu")
fi

runs="$work/side_by_side.txt"
: >"$runs"
for ((r = 1; r <= rounds; ++r)); do
  for b in "$base" "this tree"; do
    dir="$work/run-${b// /_}-$r"
    rm -rf "$dir"
    "${pin[@]}" "${binary[$b]}" --strain-end 0.02 --out "$dir" >/dev/null 2>&1
    echo "$b|$r|$dir/summary.json" >>"$runs"
  done
done

# Each build: a run interrupted by SIGINT at about 90 % of its shearing (its summary gives the stage's length),
# then the rest of the shearing resumed under callgrind, counting only the shearing World's step().
profiles="$work/profiles.txt"
: >"$profiles"
for b in "$base" "this tree"; do
  tag=${b// /_}
  shearing=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["shearing_seconds"])' \
    "$work/run-$tag-1/summary.json")
  log="$work/interrupted-$tag.log"
  rm -rf "$work/interrupted-$tag" "$work"/interrupted-"$tag".partial-*
  "${pin[@]}" "${binary[$b]}" --strain-end 0.02 --out "$work/interrupted-$tag" >"$log" 2>&1 &
  pid=$!
  until grep -q "shearing" "$log" 2>/dev/null || ! kill -0 $pid 2>/dev/null; do sleep 0.2; done
  sleep "$(python3 -c "print(0.9 * $shearing)")"
  kill -INT $pid 2>/dev/null || true
  wait $pid || true
  partial=$(grep -o "biaxial --resume [^ ]*" "$log" | cut -d' ' -f3 || true)
  [[ -n $partial ]] || { echo "dem2d_profile.sh: the $b run ended before its interruption ($log)" >&2; exit 1; }
  valgrind --tool=callgrind --dump-instr=yes --callgrind-out-file="$work/callgrind-$tag.out" \
    --toggle-collect='dem2d::World<microcontact::ContactLaw<double, microcontact::BondedNormal*::step()' \
    "${binary[$b]}" --resume "$partial" >"$work/callgrind-$tag.log" 2>&1
  objdump -d --no-show-raw-insn "${binary[$b]}" >"$work/disassembly-$tag.txt"
  echo "$b|$work/callgrind-$tag.out|$work/disassembly-$tag.txt|$work/run-$tag-1/summary.json" >>"$profiles"
done
python3 "$root/bench/dem2d_profile.py" "$runs" "$profiles" "$out"
