#!/usr/bin/env bash
# The main job: builds the examples and runs the paper's biaxial test in quick mode,
# then prints where its pictures are. Arguments are passed on to `biaxial`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/cmake/install-debian-deps.sh"
build="$root/build/examples"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMICROCONTACT_BUILD_TESTS=OFF -DMICROCONTACT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target contact_path biaxial
echo "== one bonded contact along examples/contact_path/paths/demo.csv (first rows):"
"$build/examples/contact_path/contact_path" "$root/examples/contact_path/paths/demo.csv" | head -n 8 | column -s, -t
out="$root/out/biaxial-quick"
echo "== the biaxial test of An et al. (2018), quick mode:"
"$build/examples/biaxial/biaxial" --quick --out "$out" "$@"
echo "pictures: $out/*.svg (open them in a browser); numbers: $out/summary.json, $out/stress_strain.csv"
