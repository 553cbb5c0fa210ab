#!/usr/bin/env bash
# The main job: install what is missing, build, and run the default scenario.
# Usage: deploy/run.sh [SCENARIO] [grf-sim options...]   (outputs in runs/default/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/setup.sh"
"$root/deploy/build.sh"
scenario=${1:-$root/deploy/scenarios/default.yaml}
shift || true
out=$root/runs/$(basename "$scenario" .yaml)
"$root/build/world/grf-sim" "$scenario" --out "$out" "$@"
echo "Look at: $out/snapshot.svg (final swarm), $out/metrics.csv, $out/summary.json"
