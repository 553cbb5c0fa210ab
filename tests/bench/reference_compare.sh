#!/usr/bin/env bash
# Byte-identity of a build's runs against a reference build (e.g. an older commit built in a git
# worktree): grf-sim's metrics.csv, trajectory.csv, scenario.yaml, snapshot.svg and summary.json
# (without its timings), and lock-step grf-launch trajectories, for a few scenarios and seeds.
# Usage: tests/bench/reference_compare.sh REF_BUILD_DIR [NEW_BUILD_DIR]
# The scenarios are this tree's; run.transport is set to shm for grf-sim so that scenario.yaml
# reads the same as in trees whose default transport was shm. Prints one line per case; exit 1
# on any difference. Not a ctest: it needs a second build.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
ref=${1:?usage: $0 REF_BUILD_DIR [NEW_BUILD_DIR]}
new=${2:-$root/build}
find_bin() { for p in "$1/sim/$2" "$1/world/$2" "$1/launcher/$2" "$1/deploy/launcher/$2"; do [ -x "$p" ] && { echo "$p"; return; }; done; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
norm() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); [d.pop(k,None) for k in ('wall_s','robot_steps_per_s')]; print(json.dumps(d,sort_keys=True))" "$1"; }
for spec in "default.yaml 1 600" "default.yaml 2 600" "flocking-5x30-noise6.yaml 3 300" "segregation-5x10.yaml 4 400" \
  "epuck-5.yaml 5 300" "flocking-5x30-noise2.yaml 6 200"; do
  set -- $spec
  for b in ref new; do
    dir=$ref; [ $b = new ] && dir=$new
    "$(find_bin "$dir" grf-sim)" "$root/deploy/scenarios/$1" --seed "$2" --steps "$3" --set run.transport=shm --trajectory \
      --threads 2 -q --out "$work/$b" >/dev/null 2>&1 || echo "grf-sim of $b failed on $1"
    norm "$work/$b/summary.json" >"$work/$b/summary.norm"
  done
  same=yes
  for f in metrics.csv trajectory.csv scenario.yaml summary.norm snapshot.svg; do
    cmp -s "$work/ref/$f" "$work/new/$f" || { echo "  $f differs"; same=no; fail=1; }
  done
  echo "grf-sim $1 seed $2, $3 steps: identical=$same"
done
for spec in "default.yaml 1 300" "segregation-5x10.yaml 3 200"; do
  set -- $spec
  for b in ref new; do
    dir=$ref; [ $b = new ] && dir=$new
    tr=star; [ $b = ref ] && tr=shm  # older trees have no star transport; the trajectory does not depend on it
    "$(find_bin "$dir" grf-launch)" "$root/deploy/scenarios/$1" --seed "$2" --steps "$3" --trajectory --set run.transport=$tr \
      --set run.domain=140 -q --out "$work/l$b" >"$work/l$b.log" 2>&1 || echo "grf-launch of $b: exit $? (see its log)"
  done
  cmp -s "$work/lref/trajectory.csv" "$work/lnew/trajectory.csv" && cmp -s "$work/lref/metrics.csv" "$work/lnew/metrics.csv" \
    && same=yes || { same=no; fail=1; }
  echo "grf-launch lock-step $1 seed $2, $3 steps: identical=$same"
done
exit $fail
