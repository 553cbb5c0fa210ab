#!/usr/bin/env bash
# The count options of every command line (--steps, --seed, --threads, --jobs, --id, --rounds,
# --agents) and the scenario's integer keys through --set: a negative, fractional, hex or too
# large value is an error naming the option and the value, with exit code 2. Before, grf-sim
# --steps -5 took -5 as 2^64 - 5 and ran forever. Every command runs under `timeout`, so a
# value that is accepted again fails the test instead of hanging it. The log level of every
# program (--log-level, $GRF_LOG_LEVEL) likewise: an unknown one is exit 2, not "off".
# Usage: negative_counts_test.sh BUILD_DIR [SOURCE_DIR]
set -uo pipefail
build=${1:?usage: $0 BUILD_DIR [SOURCE_DIR]}
root=${2:-$(cd "$(dirname "$0")/../.." && pwd)}
scenario=$root/deploy/scenarios/default.yaml
experiment=$root/experiments/fig3-segregation.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

sim=$build/sim/grf-sim
world=$build/world/grf-world
agent=$build/agent/grf-agent
monitor=$build/monitor/grf-monitor
launch=$build/launcher/grf-launch
runner=$build/experiments/grf-experiment
probe=$build/tests/system/grf-probe
failures=0
for exe in "$sim" "$world" "$agent" "$monitor" "$launch" "$runner"; do
  [[ -x $exe ]] || { echo "FAIL: $exe is not built"; failures=$((failures + 1)); }
done

# expect WANT COMMAND...: COMMAND exits with 2 and WANT is part of its stderr.
expect() {
  local want=$1 rc=0
  shift
  timeout 10 "$@" >"$work/stdout" 2>"$work/stderr" </dev/null || rc=$?
  if [[ $rc -eq 2 ]] && grep -qF -- "$want" "$work/stderr"; then
    echo "ok: ${*#"$build"/}"
  else
    echo "FAIL: $* -> exit $rc (want 2 and: $want)"
    sed 's/^/  stderr: /' "$work/stderr" | head -5
    failures=$((failures + 1))
  fi
}

nonneg="must be a non-negative integer"
u64=18446744073709551615
for v in -5 -1 1.5 0x10 +3 abc; do
  expect "grf-sim: --steps: $nonneg, got '$v'" "$sim" "$scenario" --steps "$v" --quiet --out "$work/sim"
  expect "grf-sim: --seed: $nonneg, got '$v'" "$sim" "$scenario" --seed "$v" --quiet --out "$work/sim"
  expect "grf-sim: --threads: $nonneg, got '$v'" "$sim" "$scenario" --threads "$v" --quiet --out "$work/sim"
  expect "grf-world: --steps: $nonneg, got '$v'" "$world" "$scenario" --steps "$v" --quiet
  expect "grf-world: --seed: $nonneg, got '$v'" "$world" "$scenario" --seed "$v" --quiet
  expect "grf-agent: --id: $nonneg, got '$v'" "$agent" --id "$v" --scenario "$scenario"
  expect "grf-launch: --steps: $nonneg, got '$v'" "$launch" "$scenario" --steps "$v" --quiet --out "$work/launch"
  expect "grf-launch: --seed: $nonneg, got '$v'" "$launch" "$scenario" --seed "$v" --quiet --out "$work/launch"
  expect "grf-experiment: --jobs: $nonneg, got '$v'" "$runner" "$experiment" --jobs "$v" --quiet --out "$work/exp"
done
expect "grf-sim: --steps: $nonneg, got '-5'" "$sim" "$scenario" --steps=-5 --quiet --out "$work/sim"
expect "grf-sim: --steps: must be at most $u64, got '18446744073709551616'" \
  "$sim" "$scenario" --steps 18446744073709551616 --quiet --out "$work/sim"
expect "grf-sim: --threads: must be from 1 to 1024, got '0'" "$sim" "$scenario" --threads 0 --quiet --out "$work/sim"
expect "grf-experiment: --jobs: must be from 1 to 256, got '0'" "$runner" "$experiment" --jobs 0 --quiet --out "$work/exp"
expect "grf-agent: --id: must be at most 4294967295, got '4294967296'" "$agent" --id 4294967296 --scenario "$scenario"
for v in -5 -1-3 3--5 3- +3 1.5 ''; do
  expect "grf-launch: --agents: must be N or FIRST-LAST of non-negative integers, got '$v'" \
    "$launch" "$scenario" --agents "$v" --quiet --out "$work/launch"
done
expect "grf-launch: --agents: FIRST must be <= LAST, got '5-3'" "$launch" "$scenario" --agents 5-3 --quiet --out "$work/launch"
expect "grf-launch: --agents: must be at most 4294967295, got '0-4294967296'" \
  "$launch" "$scenario" --agents 0-4294967296 --quiet --out "$work/launch"
if [[ -x $probe ]]; then
  expect "grf-probe: --id: $nonneg, got '-1'" "$probe" inject --id -1
  expect "grf-probe: --rounds: must be from 1 to 2147483647, got '0'" "$probe" inject --id 0 --rounds 0
  expect "grf-probe: --rounds: $nonneg, got '-2'" "$probe" inject --id 0 --rounds -2
fi

# The scenario's unsigned keys through --set, on the programs that read the scenario first.
expect "--set steps=-5: steps: must be in [1, $u64], got -5" "$sim" "$scenario" --set steps=-5 --quiet --out "$work/sim"
expect "--set seed=-1: seed: must be in [0, $u64], got -1" "$world" "$scenario" --set seed=-1 --quiet
expect "--set groups.size=-3: groups.size: must be in [1, 100000], got -3" "$monitor" --scenario "$scenario" --set groups.size=-3 --quiet
expect "--set groups.count=-2: groups.count: must be in [1, 100000], got -2" "$agent" --id 0 --scenario "$scenario" --set groups.count=-2
expect "--set run.domain=-1: run.domain: must be in [0, 232], got -1" "$launch" "$scenario" --set run.domain=-1 --quiet --out "$work/launch"

# An unknown log level, from --log-level or $GRF_LOG_LEVEL, is bad usage too (it used to mean
# "off"): exit 2, naming the source and the value, before anything runs.
levels="must be one of trace|debug|info|warn|error|critical|off"
expect "grf-sim: --log-level: $levels, got 'bogus'" "$sim" "$scenario" --log-level bogus --quiet --out "$work/sim"
expect "grf-world: --log-level: $levels, got 'bogus'" "$world" "$scenario" --log-level bogus --quiet
expect "grf-agent: --log-level: $levels, got 'bogus'" "$agent" --id 0 --scenario "$scenario" --log-level bogus
expect "grf-monitor: --log-level: $levels, got 'bogus'" "$monitor" --scenario "$scenario" --log-level bogus --quiet
expect "grf-launch: --log-level: $levels, got 'bogus'" "$launch" "$scenario" --log-level bogus --quiet --out "$work/launch"
expect "grf-experiment: --log-level: $levels, got 'bogus'" "$runner" "$experiment" --log-level bogus --quiet --out "$work/exp"
expect "grf-sim: \$GRF_LOG_LEVEL: $levels, got 'verbose'" env GRF_LOG_LEVEL=verbose "$sim" "$scenario" --quiet --out "$work/sim"
expect "grf-world: \$GRF_LOG_LEVEL: $levels, got 'verbose'" env GRF_LOG_LEVEL=verbose "$world" "$scenario" --quiet
expect "grf-launch: \$GRF_LOG_LEVEL: $levels, got 'verbose'" env GRF_LOG_LEVEL=verbose "$launch" "$scenario" --quiet --out "$work/launch"
expect "grf-agent: \$GRF_LOG_LEVEL: $levels, got 'verbose'" env GRF_LOG_LEVEL=verbose "$agent" --id 0 --scenario "$scenario"
expect "grf-monitor: \$GRF_LOG_LEVEL: $levels, got 'verbose'" env GRF_LOG_LEVEL=verbose "$monitor" --scenario "$scenario" --quiet
expect "grf-experiment: \$GRF_LOG_LEVEL: $levels, got 'verbose'" env GRF_LOG_LEVEL=verbose "$runner" "$experiment" --quiet --out "$work/exp"
if [[ -x $probe ]]; then
  expect "grf-probe: --log-level: $levels, got 'bogus'" "$probe" --log-level bogus status
fi

# A valid count still works, and is decimal (CLI11 alone reads 010 as octal 8).
rc=0
timeout 30 "$sim" "$scenario" --steps 010 --threads 1 --quiet --out "$work/sim" >"$work/stdout" 2>&1 || rc=$?
if [[ $rc -eq 0 ]] && grep -q ": 10 steps," "$work/stdout"; then
  echo "ok: grf-sim --steps 010 runs 10 steps"
else
  echo "FAIL: grf-sim --steps 010 -> exit $rc:"
  sed 's/^/  /' "$work/stdout" | head -5
  failures=$((failures + 1))
fi

if [[ $failures -ne 0 ]]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all passed"
