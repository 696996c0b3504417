#!/usr/bin/env bash
# The boundary study: the default sample between the paper's rigid side walls and between segmented ones, seeds
# 1-3 (6 runs of one to two minutes each on an idle core, two at a time under nice), and docs/boundary_study.md with
# its figures; runs already in out/boundary/ with the same arguments are reused. Arguments go to boundary.py.
exec "$(dirname "$0")/study.sh" boundary "$@"
