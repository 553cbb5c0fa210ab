#!/usr/bin/env bash
# The report generator on a tiny experiment: runs it, generates the report, checks the table,
# the figures and the snapshots are there, that the wall times come from timing.json (and from
# aggregate.json in results from before timing.json), and that a missing results folder is an error.
set -euo pipefail
runner=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/scenario.yaml" <<YAML
name: tiny
steps: 120
arena: {half_width: 1.0}
groups: {count: 2, size: 3}
YAML
cat > "$work/tiny.yaml" <<YAML
name: tiny-seg
runs: 3
metrics_every: 20
snapshot_steps: [0, 60]
methods:
  - grf
  - global-potential
  - {name: gradient-energy, controller: gradient, set: [gradient.energy=full]}
configurations:
  - {name: small, scenario: scenario.yaml}
YAML
"$runner" "$work/tiny.yaml" --out "$work/results" --jobs 2 --quiet
/usr/bin/python3 "$root/experiments/report/make_report.py" --out "$work/report" \
  --segregation "$work/results" --noise "$work/results" --snapshots "$work/results"
report=$work/report/README.md
grep -q "^| GRF | 3 |" "$report" || { echo "no GRF row with 3 runs"; cat "$report"; exit 1; }
grep -q "^| global potential | 3 |" "$report" || { echo "no global potential row"; exit 1; }
grep -q "^| gradient descent (whole energy) | 3 |" "$report" || { echo "no row for the method variant"; exit 1; }
grep -q "Batch wall time" "$report" || { echo "no wall time"; exit 1; }
test -s "$work/results/timing.json" || { echo "no timing.json"; exit 1; }
if grep -q "wall_s" "$work/results/aggregate.json"; then echo "measured times in aggregate.json"; exit 1; fi
# The us per robot-step column is timing.json's.
us=$(/usr/bin/python3 -c "import json,sys; t=json.load(open(sys.argv[1])); print(f\"{t['configurations'][0]['methods'][0]['us_per_robot_step']:.2f}\")" "$work/results/timing.json")
grep -q "^| GRF | 3 |.* | $us |\$" "$report" || { echo "no GRF row with timing.json's $us us per robot-step"; grep "^| GRF" "$report"; exit 1; }
# Results from before timing.json kept their times in aggregate.json: they still render, the
# same as the new form. No committed batch is in that form any more, so both forms are made from
# this batch, with a batch wall time of 754 s (12.6 min) to look for.
cp -r "$work/results" "$work/new-form"
cp -r "$work/results" "$work/old-form"
/usr/bin/python3 - "$work/new-form" "$work/old-form" <<'PY'
import json, os, sys
new_form, old_form = sys.argv[1], sys.argv[2]
timing = json.load(open(os.path.join(new_form, "timing.json")))
timing["batch_wall_s"] = 754.0
json.dump(timing, open(os.path.join(new_form, "timing.json"), "w"))
agg = json.load(open(os.path.join(old_form, "aggregate.json")))
agg["batch_wall_s"] = timing["batch_wall_s"]
agg["invocations"] = timing["invocations"]
times = {(c["name"], m["method"]): m for c in timing["configurations"] for m in c["methods"]}
for c in agg["configurations"]:
    for m in c["methods"]:
        m.update({k: v for k, v in times[(c["name"], m["method"])].items() if k != "method"})
json.dump(agg, open(os.path.join(old_form, "aggregate.json"), "w"))
os.remove(os.path.join(old_form, "timing.json"))
PY
# Rendered from the same folder name, so that the two reports can be compared whole.
mv "$work/old-form" "$work/batch"
/usr/bin/python3 "$root/experiments/report/make_report.py" --out "$work/old" --segregation "$work/batch" >/dev/null
mv "$work/batch" "$work/old-form" && mv "$work/new-form" "$work/batch"
/usr/bin/python3 "$root/experiments/report/make_report.py" --out "$work/new" --segregation "$work/batch" >/dev/null
grep -q "Batch wall time on this machine (2 cores, 2 runs at a time): \*\*12.6 min\*\*" "$work/old/README.md" \
  || { echo "results of the old form lost their wall time"; grep -n "wall time" "$work/old/README.md"; exit 1; }
diff "$work/new/README.md" "$work/old/README.md" || { echo "results of the old form render differently"; exit 1; }
grep -q '^| gradient descent (whole energy) | gradient descent | `gradient.energy=full` | `energy: full`' "$report" \
  || { echo "no parameters of the variant"; grep -n "parameters" -A6 "$report"; exit 1; }
grep -q '^| global potential | global potential | - | `same_distance: 0.3`' "$report" || { echo "no global potential parameters"; exit 1; }
grep -q "at the published code's" "$report" || { echo "no published-code extrapolation"; exit 1; }
grep -q "Seeds 1 to 3" "$report" || { echo "no seeds"; exit 1; }
test -s "$work/report/figures/tiny-seg-small-clusters.svg" || { echo "no clusters figure"; exit 1; }
test -s "$work/report/figures/tiny-seg-noise.svg" || { echo "no noise figure"; exit 1; }
test -s "$work/report/figures/tiny-seg-small-grf-snapshot-60.svg" || { echo "no snapshot"; exit 1; }
grep -q "<svg" "$work/report/figures/tiny-seg-small-clusters.svg"
if /usr/bin/python3 "$root/experiments/report/make_report.py" --out "$work/r2" --segregation "$work/nothing" 2>/dev/null; then
  echo "a missing results folder was not an error"; exit 1
fi
echo "report test passed"
