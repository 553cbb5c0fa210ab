#!/usr/bin/env bash
# Soak runs: a long run while every process's RSS, CPU time and open file descriptors are
# recorded (tests/soak/proc_sampler.py), then a plot and the memory slope (tests/soak/plot.py).
# A script, not a test: it takes hours.
#   tests/soak/soak.sh realtime [HOURS] [SCENARIO]   grf-launch in real time at 10 Hz (default 2 h,
#                                                   the default scenario), a sample per minute
#   tests/soak/soak.sh sim [STEPS] [SCENARIO]        grf-sim lock-step (default 1e6 steps), every 5 s
#   tests/soak/soak.sh distributed [STEPS] [SCENARIO] grf-launch lock-step (default 1e5 steps), every 10 s
# Outputs in $GRF_SOAK_OUT (default soak-out/<kind>): samples.csv, soak.svg, soak.json, the run's
# own outputs in run/. The binaries are copied first, so rebuilding the tree during a soak does not
# touch it. Extra grf-launch/grf-sim options go in GRF_SOAK_ARGS (e.g. "--set run.transport=secure").
# Each kind has a DDS domain of its own (realtime 146, distributed 147; GRF_SOAK_DOMAIN), so that two
# soaks run side by side: two runs on one domain meet (a world took the other run's agents, measured).
# Needs python3-matplotlib for the plot.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${GRF_BUILD_DIR:-$root/build}
kind=${1:?usage: soak.sh realtime|sim|distributed [HOURS|STEPS] [SCENARIO]}
scenario=${3:-$root/deploy/scenarios/default.yaml}
out=${GRF_SOAK_OUT:-$root/soak-out/$kind}
mkdir -p "$out/bin"
for p in world/grf-world agent/grf-agent monitor/grf-monitor launcher/grf-launch sim/grf-sim; do
  cp "$build/$p" "$out/bin/"
done
cp -r "$root/deploy/fastdds" "$out/fastdds"
read -r -a extra <<<"${GRF_SOAK_ARGS:-}"
case $kind in realtime) domain=${GRF_SOAK_DOMAIN:-146} ;; *) domain=${GRF_SOAK_DOMAIN:-147} ;; esac
case $kind in
  realtime)
    hours=${2:-2}
    steps=$(/usr/bin/python3 -c "print(int(round($hours * 3600 * 10)))")
    period=60
    cmd=("$out/bin/grf-launch" "$scenario" --mode realtime --set run.rate_hz=10 --steps "$steps" --set "run.domain=$domain"
         --bin-dir "$out/bin" --profiles "$out/fastdds" --out "$out/run" --run-id "soak-realtime-$$"
         --timeout $((steps / 10 + 600)) "${extra[@]}")
    title="real time 10 Hz, $hours h ($steps steps), $(basename "$scenario")" ;;
  sim)
    steps=${2:-1000000}
    period=5
    cmd=("$out/bin/grf-sim" "$scenario" --steps "$steps" --out "$out/run" --quiet "${extra[@]}")
    title="grf-sim lock-step, $steps steps, $(basename "$scenario")" ;;
  distributed)
    steps=${2:-100000}
    period=10
    cmd=("$out/bin/grf-launch" "$scenario" --mode lockstep --steps "$steps" --set "run.domain=$domain" --bin-dir "$out/bin"
         --profiles "$out/fastdds" --out "$out/run" --run-id "soak-lockstep-$$" --quiet "${extra[@]}")
    title="grf-launch lock-step, $steps steps, $(basename "$scenario")" ;;
  *) echo "soak.sh: unknown kind '$kind' (realtime, sim or distributed)" >&2; exit 2 ;;
esac
echo "soak: ${cmd[*]}" >&2
start=$(date +%s)
"${cmd[@]}" >"$out/run.stdout" 2>"$out/run.stderr" &
pid=$!
/usr/bin/python3 "$root/tests/soak/proc_sampler.py" --root "$pid" --period "$period" --out "$out/samples.csv" &
sampler=$!
rc=0
wait "$pid" || rc=$?
wait "$sampler" || true
echo "soak: the run exited $rc after $(( $(date +%s) - start )) s" >&2
/usr/bin/python3 "$root/tests/soak/plot.py" "$out/samples.csv" "$out/soak" --title "$title"
exit "$rc"
