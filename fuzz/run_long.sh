#!/usr/bin/env bash
# A longer fuzz run of every target (fuzz/README.md): each one fuzzes for SECONDS (default 600)
# from a working copy of its corpus (fuzz/corpus/<target>, never written), with its dictionary,
# and the summary goes to fuzz/results/long-run.md: executions, exec/s, libFuzzer's final cov: and
# ft:, the corpus size at the end, the findings (crash-, timeout-, oom-, leak- files).
#
# Usage: fuzz/run_long.sh [SECONDS_PER_TARGET]
# Environment:
#   BUILD_DIR  the GRF_FUZZ build (default build-fuzz; `ninja -C build-fuzz fuzz` first)
#   TARGETS    the targets (default: fuzz_scenario fuzz_experiment fuzz_cdr fuzz_launch_args)
#   RUNS       also stop a target after this many executions (libFuzzer -runs; default: time only)
#   PARALLEL   targets fuzzed at once (default 1; one core each)
#   WORK_DIR   working corpora, logs and findings (default BUILD_DIR/long-run/<target>/)
#   OUT        the summary (default fuzz/results/long-run.md)
#   MERGE=1    afterwards, add to fuzz/corpus/<target> the inputs of the working corpus that bring
#              new coverage (libFuzzer -merge=1; review before committing)
# A finding stops its target (libFuzzer's default): minimise it with
#   BUILD_DIR/fuzz/<target> -minimize_crash=1 -runs=100000 -exact_artifact_path=MIN FILE
# and commit MIN under fuzz/regressions/<target>/ with the fix.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
build_dir=${BUILD_DIR:-$root/build-fuzz}
read -r -a targets <<<"${TARGETS:-fuzz_scenario fuzz_experiment fuzz_cdr fuzz_launch_args}"
work_root=${WORK_DIR:-$build_dir/long-run}
out=${OUT:-$root/fuzz/results/long-run.md}
parallel=${PARALLEL:-1}

for t in "${targets[@]}"; do
  [ -x "$build_dir/fuzz/$t" ] || { echo "no $build_dir/fuzz/$t: ninja -C $build_dir fuzz (GRF_FUZZ=ON)" >&2; exit 2; }
done

run_one() {
  local t=$1 w=$work_root/$1
  rm -rf "$w"
  mkdir -p "$w/corpus" "$w/artifacts"
  cp -r "$root/fuzz/corpus/$t/." "$w/corpus/"
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -close_fd_mask=1
    -artifact_prefix="$w/artifacts/")
  [ -n "${RUNS:-}" ] && args+=(-runs="$RUNS")
  [ -f "$root/fuzz/$t.dict" ] && args+=(-dict="$root/fuzz/$t.dict")
  local t0=$SECONDS status=0
  nice -n 10 "$build_dir/fuzz/$t" "${args[@]}" "$w/corpus" >"$w/log" 2>&1 || status=$?
  echo "$status $((SECONDS - t0))" >"$w/status"
  echo "== $t: exit $status after $((SECONDS - t0)) s ($(grep -c . <(ls "$w/artifacts")) findings)"
}

echo "== fuzzing ${targets[*]}: ${seconds} s each${RUNS:+ (or $RUNS runs)}, $parallel at a time; logs in $work_root/<target>/log"
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if ((running >= parallel)); then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

# libFuzzer's -print_final_stats=1 value NAME in LOG.
final_stat() { sed -n "s/^stat::$1:[[:space:]]*//p" "$2" | tail -1; }

# The summary: one row per target from libFuzzer's last status line and its final stats.
mkdir -p "$(dirname "$out")"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git -C "$root" status --porcelain 2>/dev/null | grep -q . && echo " (with local changes)" || true)
flags=$(sed -n 's/^CMAKE_CXX_FLAGS_RELWITHDEBINFO:[A-Z]*=//p' "$build_dir/CMakeCache.txt" 2>/dev/null || true)
{
  echo "# Long fuzz run"
  echo
  echo "$(date -u +%Y-%m-%dT%H:%MZ), commit $commit$dirty, \`fuzz/run_long.sh $seconds\`${RUNS:+ with RUNS=$RUNS}" \
    "(PARALLEL=$parallel) on $(nproc) cores; build: clang $(clang --version | sed -n 's/.*version \([0-9.]*\).*/\1/p' | head -1)," \
    "RelWithDebInfo${flags:+ ($flags)}, -fsanitize=fuzzer,address,undefined."
  echo "Each target from a copy of fuzz/corpus/<target> with fuzz/<target>.dict, \`-timeout=10 -rss_limit_mb=2048\`."
  echo
  echo "| target | seconds | executions | exec/s | cov | ft | corpus (files / size) | new units | peak RSS MB | findings |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"
  any_finding=0
  for t in "${targets[@]}"; do
    w=$work_root/$t
    read -r status took <"$w/status"
    last=$(grep -E '^#[0-9]+[[:space:]]+(DONE|NEW|REDUCE|pulse|INITED)' "$w/log" | tail -1 || true)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
    execs=$(final_stat number_of_executed_units "$w/log")
    rate=$(final_stat average_exec_per_sec "$w/log")
    new=$(final_stat new_units_added "$w/log")
    rss=$(final_stat peak_rss_mb "$w/log")
    files=$(find "$w/corpus" -type f | wc -l)
    size=$(find "$w/corpus" -type f -printf '%s\n' | awk '{s += $1} END {printf "%.0f KiB", s / 1024}')
    mapfile -t found < <(ls "$w/artifacts")
    if ((${#found[@]} == 0)); then
      findings="none"
      ((status == 0)) || findings="none (exit $status)"
    else
      findings="${#found[@]}: ${found[*]}"
      any_finding=1
    fi
    echo "| $t | $took | ${execs:-?} | ${rate:-?} | ${cov:-?} | ${ft:-?} | $files / $size | ${new:-?} | ${rss:-?} | $findings |"
  done
  echo
  echo "cov: code edges covered (libFuzzer's -fsanitize-coverage counters, harness and libraries included);"
  echo "ft: features (edges with hit-count buckets, comparisons); new units: inputs added to the working corpus."
  [ $any_finding = 0 ] || echo "Findings are in $work_root/<target>/artifacts/ on the machine that ran it."
  echo $any_finding >"$work_root/any-finding"
} >"$out"
cat "$out"

if [ "${MERGE:-0}" = 1 ]; then
  for t in "${targets[@]}"; do
    before=$(find "$root/fuzz/corpus/$t" -type f | wc -l)
    nice -n 10 "$build_dir/fuzz/$t" -merge=1 -timeout=10 -rss_limit_mb=2048 "$root/fuzz/corpus/$t" "$work_root/$t/corpus" \
      >"$work_root/$t/merge.log" 2>&1
    echo "== $t: fuzz/corpus/$t had $before files, now $(find "$root/fuzz/corpus/$t" -type f | wc -l)"
  done
fi
# Exit status: 0 no finding, 1 a finding (its file in WORK_DIR/<target>/artifacts/).
[ "$(cat "$work_root/any-finding")" = 0 ]
