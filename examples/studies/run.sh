#!/usr/bin/env bash
# The paper's studies (An et al. 2018, section 3) on several seeds, and docs/reproduction.md with its
# figures regenerated from them (about half an hour on 2 cores; runs already in out/reproduction/
# with the same arguments are reused). Arguments go to reproduce.py (e.g. --seeds 5, --jobs 4).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/examples/build.sh" reproduction biaxial
build="$root/build/examples"
python3 "$root/examples/studies/reproduce.py" "$build/examples/apps/biaxial/biaxial" "$root/out/reproduction" \
  "$root/docs" "$@"
echo "written: $root/docs/reproduction.md and $root/docs/img/reproduction/"
