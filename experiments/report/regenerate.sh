#!/usr/bin/env bash
# Regenerates experiments/report/README.md and its figures from the committed results (no run
# is repeated). To redo a batch itself, run the command at the top of its experiment file, e.g.
#   build/experiments/grf-experiment experiments/fig3-segregation.yaml --out experiments/results/fig3-segregation
# (finished runs are skipped: delete a results folder to run it again from scratch).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
r=experiments/results
/usr/bin/python3 experiments/report/make_report.py --out experiments/report \
  --segregation $r/fig3-segregation \
  --segregation $r/fig3-longer-15x10 \
  --segregation $r/fig3-longer-30x10 \
  --segregation $r/fig3-pso-range \
  --noise $r/fig5-noise \
  --noise $r/fig5-noise-per-robot \
  --snapshots $r/fig4-snapshots \
  --discussion experiments/report/discussion.md
