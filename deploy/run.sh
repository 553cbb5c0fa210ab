#!/usr/bin/env bash
# The main job: install what is missing, build, and run the default scenario distributed: one
# grf-world, one grf-monitor and one grf-agent process per robot over Fast DDS (grf-launch).
# Usage: deploy/run.sh [SCENARIO] [grf-launch options...]   (outputs in runs/<scenario>/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/setup.sh"
"$root/deploy/build.sh"
scenario=${1:-$root/deploy/scenarios/default.yaml}
shift || true
out=$root/runs/$(basename "$scenario" .yaml)
"$root/build/launcher/grf-launch" "$scenario" --out "$out" "$@"
echo "Look at: $out/snapshot.svg (the swarm at the end, coloured by group), $out/metrics.csv (clusters,"
echo "cohesion, velocity error per step), $out/summary.json, and each process's log in $out/logs/."
