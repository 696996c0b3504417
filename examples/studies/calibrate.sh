#!/usr/bin/env bash
# The grain scale calibrated to the paper's peak (docs/reproduction.md, "The grain scale"): disk counts
# tried on seeds 1-3, each run stopped 1 % of strain past its peak, until the fitted count settles on one
# whose mean peak is within 5 % of 6.7 MPa (a few minutes a point on 2 cores; runs already in out/calibration/ with the same arguments are
# reused). Writes docs/img/reproduction/calibration.json and prints the value of calibrated_particles
# (examples/apps/biaxial/options.hpp). Arguments go to calibrate.py (e.g. --start 3000, --jobs 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/examples/build.sh" reproduction biaxial
python3 "$root/examples/studies/calibrate.py" "$root/build/examples/examples/apps/biaxial/biaxial" \
  "$root/out/calibration" "$root/docs/img/reproduction/calibration.json" "$@"
