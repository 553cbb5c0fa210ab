#!/usr/bin/env bash
# Time from launch until the world has discovered every agent (grf-launch's discovery_s), for
# 10, 25 and 50 agent processes on this host, a few runs each, over the shared-memory profile
# (or TRANSPORT=udp|discovery). Not a ctest test: a measurement.
# Usage: tests/launch/discovery_bench.sh [BUILD_DIR] [REPEATS]   (defaults: build, 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
repeats=${2:-3}
transport=${TRANSPORT:-shm}
domain=${DOMAIN:-180}
work=$(mktemp -d)
keep=0
trap '[ $keep -eq 0 ] && rm -rf "$work"' EXIT
printf "%-7s %-10s %s\n" agents transport "discovery_s per run (launch to 'all N agents present'), then the mean"
for spec in 2x5 5x5 5x10; do
  count=${spec%x*}
  size=${spec#*x}
  n=$((count * size))
  times=()
  for ((i = 0; i < repeats; i++)); do
    "$build/launcher/grf-launch" "$root/deploy/scenarios/segregation-5x10.yaml" --quiet --bin-dir "$build" \
      --out "$work/$n-$i" --steps 20 --set groups.count="$count" --set groups.size="$size" \
      --set run.transport="$transport" --set run.domain="$domain" --timeout 300 ||
      { keep=1; echo "(run $i with $n agents failed: see $work/$n-$i/logs)" >&2; }
    times+=("$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["discovery_s"]; print("%.2f" % d if d is not None else "-")' "$work/$n-$i/launch.json")")
  done
  mean=$(printf "%s\n" "${times[@]}" | awk '$1 != "-" {s += $1; k++} END {if (k) printf "%.2f", s / k; else print "-"}')
  printf "%-7s %-10s %s  mean %s\n" "$n" "$transport" "${times[*]}" "$mean"
done
