#!/usr/bin/env bash
# The main job: install what is missing, build, and run the default scenario distributed: one
# grf-world, one grf-monitor and one grf-agent process per robot over Fast DDS (grf-launch), in
# real time (50 Hz: the scenario's dt of 0.02 s, so a minute of the swarm takes a minute), with
# the live view on http://127.0.0.1:8080/ (open it in a browser while it runs) and the
# trajectory recorded for a replay afterwards (grf-view).
# Usage: deploy/run.sh [SCENARIO] [grf-launch options...]   (outputs in runs/<scenario>/)
# With a SCENARIO, its own run.mode and rate are kept. GRF_VIEW=[ADDR:]PORT serves the view
# elsewhere (default 127.0.0.1:8080; 0 for any free port, named in runs/<scenario>/logs/monitor.log).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/setup.sh"
"$root/deploy/build.sh"
extra=()
if [ $# -eq 0 ]; then
  extra=(--mode realtime --set run.rate_hz=50)
fi
scenario=${1:-$root/deploy/scenarios/default.yaml}
shift || true
out=$root/runs/$(basename "$scenario" .yaml)
view=${GRF_VIEW:-127.0.0.1:8080}
echo "== the live view's address comes next (\"live view: http://...\"): open it in a browser while the swarm runs"
"$root/build/launcher/grf-launch" "$scenario" --out "$out" --trajectory --http "$view" "${extra[@]}" "$@"
echo "Look at: $out/snapshot.svg (the swarm at the end, coloured by group), $out/metrics.csv (clusters,"
echo "cohesion, velocity error per step), $out/summary.json, and each process's log in $out/logs/."
echo "Replay the run in a browser: $root/build/view/grf-view $out   (then open http://127.0.0.1:8081/)"
