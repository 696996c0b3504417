#!/usr/bin/env bash
# The search over the inputs the paper leaves open (docs/search.md): 8 points of a fractional factorial
# design, 3 seeds each, sheared to 15 %; docs/search.md regenerated from them (about 40 minutes on 2 cores;
# runs already in out/search/ with the same arguments are reused). Arguments go to search.py.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/examples/build.sh" reproduction biaxial
python3 "$root/examples/studies/search.py" "$root/build/examples/examples/apps/biaxial/biaxial" "$root/out/search" \
  "$root/docs" "$@"
echo "written: $root/docs/search.md and $root/docs/img/reproduction/search.json"
