#!/usr/bin/env bash
# The softening study: the default sample with softening bonds over a range of fracture energies against the
# paper's brittle bond, seeds 1-3 (15 runs of about a minute each on an idle core, two at a time under nice), and
# docs/softening_study.md with its figures; runs already in out/softening/ with the same arguments are reused.
# Arguments go to softening.py (e.g. --jobs 1).
exec "$(dirname "$0")/study.sh" softening "$@"
