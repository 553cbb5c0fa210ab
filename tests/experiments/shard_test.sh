#!/usr/bin/env bash
# A batch run as 3 shards, then merged, is the batch run on one host: a tiny experiment
# (2 configurations x 2 methods x 3 seeds) run once into S, and as 3 shards (separate
# grf-experiment processes, at the same time) both into one shared folder M and into a folder
# each (D1..D3, as on hosts without a shared filesystem) copied together into C; the merges'
# aggregate.json and curve.csv are S's byte for byte, every run's metrics.csv too and its
# summary.json but for its timing fields; the shards' runs are disjoint and cover the plan; a
# merge with a shard missing exits 3 naming a missing run; bad --shard values exit 2; a rerun
# shard skips its finished runs; the cluster example scripts parse.
set -euo pipefail
runner=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
cat >"$work/scenario.yaml" <<YAML
name: tiny
steps: 120
arena: {half_width: 1.0}
groups: {count: 2, size: 3}
YAML
cat >"$work/tiny.yaml" <<YAML
name: tiny-shards
runs: 3
metrics_every: 20
methods: [grf, gradient]
configurations:
  - {name: small, scenario: scenario.yaml}
  - {name: larger, scenario: scenario.yaml, set: [groups.size=4]}
YAML
exp=$work/tiny.yaml
# The plan, in planRuns order: configuration, method, seed.
plan=()
for c in small larger; do for m in grf gradient; do for s in 1 2 3; do plan+=("$c/$m/seed-$s"); done; done; done

runs_in() { (cd "$1" && find . -mindepth 3 -maxdepth 3 -type d -name 'seed-*' | sed 's|^\./||' | sort); }

"$runner" "$exp" --out "$work/S" --jobs 2 --quiet >/dev/null
[ "$(runs_in "$work/S")" = "$(printf '%s\n' "${plan[@]}" | sort)" ] || fail "single-host runs are not the plan"

# 3 shards at the same time into one shared folder, and into a folder each.
pids=()
for k in 1 2 3; do
  "$runner" "$exp" --out "$work/M" --jobs 1 --quiet --shard "$k/3" >"$work/shard-$k.out" &
  pids+=($!)
  "$runner" "$exp" --out "$work/D$k" --jobs 1 --quiet --shard "$k/3" >/dev/null &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p" || fail "a shard exited with $?"; done
for k in 1 2 3; do
  grep -q "shard $k/3: 4 of the plan's 12 runs" "$work/shard-$k.out" || fail "shard $k: $(cat "$work/shard-$k.out")"
  grep -q -- "--aggregate-only --out $work/M" "$work/shard-$k.out" || fail "shard $k does not say how to merge"
done
for f in aggregate.json timing.json batches.json; do
  [ ! -e "$work/M/$f" ] || fail "a shard wrote $f"
done
[ "$(ls "$work/M/batches" | grep -c '^shard-[123]-of-3-.*\.json$')" = 3 ] || fail "not one record per shard: $(ls "$work/M/batches")"

# Shard k holds the runs i = k-1, k+2, ... of the plan: disjoint, and together the plan.
for k in 1 2 3; do
  expected=$(for i in "${!plan[@]}"; do if [ $((i % 3 + 1)) = "$k" ]; then echo "${plan[$i]}"; fi; done | sort)
  [ "$(runs_in "$work/D$k")" = "$expected" ] || fail "shard $k ran $(runs_in "$work/D$k" | tr '\n' ' ')"
done
[ -z "$(cat <(runs_in "$work/D1") <(runs_in "$work/D2") <(runs_in "$work/D3") | sort | uniq -d)" ] \
  || fail "a run in two shards"
[ "$(runs_in "$work/M")" = "$(runs_in "$work/S")" ] || fail "the shards' runs are not the plan"

# The separate folders copied together, as rsync of each host's OUT would.
mkdir "$work/C"
for k in 1 2 3; do cp -R "$work/D$k/." "$work/C/"; done
[ "$(ls "$work/C/batches" | wc -l)" = 3 ] || fail "a shard's record overwritten in the copy"

for merged in M C; do
  "$runner" "$exp" --out "$work/$merged" --aggregate-only --quiet >/dev/null 2>"$work/merge.err" \
    || fail "merge of $merged exited with $?: $(cat "$work/merge.err")"
  cmp "$work/S/aggregate.json" "$work/$merged/aggregate.json" || fail "$merged/aggregate.json differs"
  curves=0
  for curve in "$work"/S/*/*/curve.csv; do
    cmp "$curve" "$work/$merged/${curve#"$work/S/"}" || fail "$merged: ${curve#"$work/S/"} differs"
    curves=$((curves + 1))
  done
  [ "$curves" = 4 ] || fail "$curves curves"
  [ "$(cd "$work/$merged" && ls ./*/*/curve.csv | wc -l)" = 4 ] || fail "$merged: more curves than S"
  for r in "${plan[@]}"; do
    cmp "$work/S/$r/metrics.csv" "$work/$merged/$r/metrics.csv" || fail "$merged: $r/metrics.csv differs"
  done
  /usr/bin/python3 - "$work/S" "$work/$merged" "${plan[@]}" <<'PY' || fail "$merged: summaries differ"
import json, os, sys
single, merged, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
timing = {"wall_s", "robot_steps_per_s"}
for r in runs:
    a, b = (json.load(open(os.path.join(d, r, "summary.json"))) for d in (single, merged))
    assert timing <= a.keys(), r
    differ = {k for k in a.keys() | b.keys() if a.get(k) != b.get(k)} - timing
    assert not differ, f"{r}: {sorted(differ)}"
    assert a["interrupted"] is False and a["steps"] == 120, r
PY
  # The measured side: every shard's invocation, summed.
  /usr/bin/python3 - "$work/$merged/timing.json" <<'PY' || fail "$merged/timing.json"
import json, sys
t = json.load(open(sys.argv[1]))
assert t["invocation_count"] == 3, t["invocation_count"]
assert sorted(i["shard"] for i in t["invocations"]) == ["1/3", "2/3", "3/3"]
assert sum(i["runs_executed"] for i in t["invocations"]) == 12
assert abs(t["batch_wall_s"] - sum(i["wall_s"] for i in t["invocations"])) < 1e-9
assert all(m["runs"] == 3 and m["run_wall_s_sum"] > 0 for c in t["configurations"] for m in c["methods"])
PY
done

# A shard rerun skips its finished runs and records nothing.
"$runner" "$exp" --out "$work/M" --jobs 1 --quiet --shard 2/3 | grep -q "0 run now" || fail "shard 2 ran again"
[ "$(ls "$work/M/batches" | wc -l)" = 3 ] || fail "a rerun with nothing to do recorded an invocation"

# Shard 2 missing: exit 3, naming one of its runs; --allow-missing aggregates the rest.
mkdir "$work/P"
for k in 1 3; do cp -R "$work/D$k/." "$work/P/"; done
rc=0
"$runner" "$exp" --out "$work/P" --aggregate-only --quiet >/dev/null 2>"$work/missing.err" || rc=$?
[ "$rc" = 3 ] || fail "merge with a shard missing exited with $rc"
grep -q "4 of the 12 planned runs missing" "$work/missing.err" || fail "no count of missing runs: $(cat "$work/missing.err")"
grep -q "small/grf/seed-2" "$work/missing.err" || fail "the missing run not named: $(cat "$work/missing.err")"
"$runner" "$exp" --out "$work/P" --aggregate-only --allow-missing --quiet >/dev/null 2>&1 || fail "--allow-missing exited with $?"
/usr/bin/python3 -c "import json,sys; a=json.load(open(sys.argv[1])); assert a['runs_missing'] == 4 and a['runs_planned'] == 12" \
  "$work/P/aggregate.json" || fail "runs_missing not 4"

# Bad --shard values: exit 2 with a message, nothing written.
for bad in 0/3 4/3 3 a/b 1/0 1/10001 -1/3; do
  rc=0
  "$runner" "$exp" --out "$work/bad" --quiet --shard "$bad" >/dev/null 2>"$work/bad.err" || rc=$?
  [ "$rc" = 2 ] || fail "--shard $bad exited with $rc"
  grep -q "grf-experiment: --shard: .*, got '$bad'" "$work/bad.err" || fail "--shard $bad: $(cat "$work/bad.err")"
  [ ! -e "$work/bad" ] || fail "--shard $bad wrote $work/bad"
done
rc=0
"$runner" "$exp" --out "$work/M" --shard 1/3 --aggregate-only >/dev/null 2>"$work/bad.err" || rc=$?
[ "$rc" = 2 ] && grep -q "a shard does not aggregate" "$work/bad.err" || fail "--shard with --aggregate-only: $rc"

# The cluster examples are valid shell.
bash -n "$root/experiments/cluster/parallel-ssh.sh" || fail "parallel-ssh.sh"
bash -n "$root/experiments/cluster/slurm-array.sbatch" || fail "slurm-array.sbatch"
grep -q -- '--shard "${SLURM_ARRAY_TASK_ID}/${shards}"' "$root/experiments/cluster/slurm-array.sbatch" \
  || fail "slurm-array.sbatch does not run a shard"
echo "shard test passed"
