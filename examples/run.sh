#!/usr/bin/env bash
# The main job: builds the examples and runs the paper's biaxial test (3243 disks generated, the
# calibrated grain scale, to 15 % axial strain; about a minute on one core), then prints where its pictures are. Arguments are
# passed on to `biaxial` (e.g. --quick for a small sample, --help for the options).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/examples/build.sh" examples contact_path biaxial
build="$root/build/examples"
mkdir -p "$root/out"
demo="$root/out/contact_path_demo.csv"
echo "== one bonded contact along examples/apps/contact_path/paths/demo.csv (first rows of $demo):"
"$build/examples/apps/contact_path/contact_path" "$root/examples/apps/contact_path/paths/demo.csv" >"$demo"
sed -n 1,6p "$demo"
echo "== the biaxial test of An et al. (2018), section 2.4:"
out="$root/out/biaxial"  # a result set of its own: the run replaces it whole (docs/biaxial.md)
"$build/examples/apps/biaxial/biaxial" --out "$out" "$@"
echo "pictures: $out/*.svg (open them in a browser); numbers: $out/summary.json, $out/stress_strain.csv"
