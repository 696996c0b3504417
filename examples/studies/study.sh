#!/usr/bin/env bash
# usage: study.sh NAME [ARGS]: builds the biaxial example, runs the study NAME.py (its runs go to out/NAME/, two at a
# time under nice; runs already there with the same arguments are reused) and writes docs/NAME_study.md with its
# figures in docs/img/NAME/. ARGS go to NAME.py (e.g. --jobs 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
study=$1
shift
"$root/examples/build.sh" reproduction biaxial
nice -n 10 python3 "$root/examples/studies/$study.py" "$root/build/examples/examples/apps/biaxial/biaxial" \
  "$root/out/$study" "$root/docs" "$@"
echo "written: $root/docs/${study}_study.md and $root/docs/img/$study/"
