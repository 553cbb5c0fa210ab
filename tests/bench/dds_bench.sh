#!/usr/bin/env bash
# Benchmarks of the distributed runtime (issue 3, "Benchmark"), on this host over shared memory:
#   1. lock-step steps/s with 10, 25 and 50 agent processes (with the monitor, --monitor) against
#      grf-sim on the same scenario (segregation-5x10 with groups.size 2, 5, 10), as a ratio;
#   2. whether 50 agents sustain >= 100 steps/s with the monitor running;
#   3. CPU and RSS per agent process in real time at 10 Hz with 50 agents, over shared memory and
#      (3b) through grf-launch with a Discovery Server over UDP on loopback;
#   4. the time from launch until the world sees every agent (and the monitor).
# Usage: tests/bench/dds_bench.sh [BUILD_DIR]   (default: build). Env: STEPS (lock-step steps per
# run, default 2000), RT_SECONDS (real-time measurement window, default 20), DOMAIN (default 228).
# Prints a report and writes it to BUILD_DIR/dds_bench.txt. Nothing is left running.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
steps=${STEPS:-2000}
rt_seconds=${RT_SECONDS:-20}
domain=${DOMAIN:-228}
scenario=$root/deploy/scenarios/segregation-5x10.yaml
work=$build/dds_bench_work  # logs of the last run, kept for inspection
rm -rf "$work"
mkdir -p "$work"
report=$build/dds_bench.txt
export GRF_FASTDDS_PROFILES=${GRF_FASTDDS_PROFILES:-$root/deploy/fastdds}
pids=()

cleanup() {
  local p i killed=0
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for ((i = 0; i < 100; i++)); do  # up to 10 s for a clean exit (participants deleted, segments removed)
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null && killed=1; done
  wait 2>/dev/null || true
  if ((killed)); then
    # Shared-memory ports of this benchmark's domain left by killed processes (only this domain's:
    # `fastdds shm clean` would also take zombie ports of other runs still in progress).
    local first=$((7400 + 250 * domain)) f n
    for f in /dev/shm/fastrtps_port* /dev/shm/sem.fastrtps_port*; do
      [ -e "$f" ] || continue
      n=${f##*port}
      n=${n%%_*}
      ((n >= first && n < first + 250)) && ! grep -qF "$f" /proc/[0-9]*/maps 2>/dev/null && rm -f "$f"
    done
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

say() { echo "$*" | tee -a "$report"; }
: >"$report"

# Starts world (+ monitor) + n agents in lock-step or real time; sets world_pid, monitor_pid, agent_pids.
start_run() {
  local n=$1 mode=$2 dir=$3
  shift 3
  local g=$((n / 5))
  mkdir -p "$dir"
  pids=()
  agent_pids=()
  t_launch=$(date +%s.%N)
  "$build/world/grf-world" "$scenario" --set "run.domain=$domain" --set "groups.size=$g" --mode "$mode" \
    --wait-agents-s 120 --monitor "$@" >"$dir/world.log" 2>&1 &
  world_pid=$!
  pids+=("$world_pid")
  "$build/monitor/grf-monitor" --out "$dir/out" --quiet --set "run.domain=$domain" --set "groups.size=$g" \
    >"$dir/monitor.log" 2>&1 &
  monitor_pid=$!
  pids+=("$monitor_pid")
  local i
  for ((i = 0; i < n; i++)); do
    "$build/agent/grf-agent" --id "$i" --set "run.domain=$domain" --set "groups.size=$g" >"$dir/agent$i.log" 2>&1 &
    agent_pids+=($!)
    pids+=($!)
    # 20 ms apart: 50 participants creating their shared-memory ports at the same instant
    # contend for Fast DDS's port lock beyond its 2 s timeout on this 2-core machine (an agent
    # then aborts with boost interprocess_exception "Interprocess mutex timeout", seen once).
    sleep 0.02
  done
}

# Waits until the world's log (the argument) says every agent is present; sets t_present.
wait_present() {
  local log=$1 deadline=$((SECONDS + 120))
  until grep -q "present after" "$log" 2>/dev/null; do
    ((SECONDS < deadline)) || { echo "agents not all present after 120 s" >&2; tail "$log" >&2; exit 1; }
    sleep 0.05
  done
  t_present=$(date +%s.%N)
}

finish_run() {
  local p
  wait "$world_pid" || { echo "grf-world failed" >&2; tail "$1/world.log" >&2; exit 1; }
  for p in "$monitor_pid" "${agent_pids[@]}"; do wait "$p" || true; done
  pids=()
}

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null || echo 0; }
rss_kb() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }
hz=$(getconf CLK_TCK)

# Samples the CPU time of PIDS over RT_SECONDS: sets ticks0[pid] and window_s.
declare -A ticks0
measure_window() {
  local p t0 t1
  for p in "$@"; do ticks0[$p]=$(cpu_ticks "$p"); done
  t0=$(date +%s.%N)
  sleep "$rt_seconds"
  t1=$(date +%s.%N)
  window_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')
}
# Percent of a core PID used over the last window.
cpu_percent() { awk -v a="$(($(cpu_ticks "$1") - ${ticks0[$1]}))" -v hz="$hz" -v dt="$window_s" 'BEGIN {printf "%.1f", 100 * a / hz / dt}'; }
# Mean and max CPU and RSS of PIDS over the last window.
agent_stats() {
  local p
  for p in "$@"; do echo "$(($(cpu_ticks "$p") - ${ticks0[$p]})) $(rss_kb "$p")"; done |
    awk -v dt="$window_s" -v hz="$hz" '
      { cpu = 100 * $1 / hz / dt; sc += cpu; if (cpu > mc) mc = cpu; sr += $2; if ($2 > mr) mr = $2; n++ }
      END { printf "%d agents: mean %.2f %% max %.2f %% of a core; RSS mean %.1f MB max %.1f MB", n, sc / n, mc, sr / n / 1024, mr / 1024 }'
}

say "grf-swarm DDS benchmark, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $(uname -r)"
say "scenario: $(basename "$scenario") (5 groups, size varied), lock-step $steps steps, transport shm"
say "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
say ""
say "1. lock-step, world + monitor (--monitor: every step's metrics) + N agent processes"
say "   N   dist steps/s   grf-sim 1 thread   grf-sim 2 threads   ratio dist/sim(2t)   all present after launch"
for n in 10 25 50; do
  g=$((n / 5))
  sim1=$("$build/sim/grf-sim" "$scenario" --set "groups.size=$g" --steps "$steps" --threads 1 --out "" -q |
    grep -o '[0-9.e+]* robot-steps/s' | awk '{print $1}')
  sim2=$("$build/sim/grf-sim" "$scenario" --set "groups.size=$g" --steps "$steps" --threads 2 --out "" -q |
    grep -o '[0-9.e+]* robot-steps/s' | awk '{print $1}')
  dir=$work/lock$n
  start_run "$n" lockstep "$dir" --steps "$steps"
  wait_present "$dir/world.log"
  finish_run "$dir"
  rate=$(grep -o '[0-9.]* steps/s' "$dir/world.log" | tail -1 | awk '{print $1}')
  present=$(awk -v a="$t_launch" -v b="$t_present" 'BEGIN {printf "%.2f", b - a}')
  s1=$(awk -v r="$sim1" -v n="$n" 'BEGIN {printf "%.0f", r / n}')
  s2=$(awk -v r="$sim2" -v n="$n" 'BEGIN {printf "%.0f", r / n}')
  ratio=$(awk -v a="$rate" -v b="$s2" 'BEGIN {printf "%.3f", a / b}')
  printf -v line "   %-3s %-14s %-18s %-19s %-20s %s s" "$n" "$rate" "$s1" "$s2" "$ratio" "$present"
  say "$line"
  if ((n == 50)); then rate50=$rate; fi
done
say ""
verdict=$(awk -v r="$rate50" 'BEGIN {print (r >= 100) ? "yes" : "NO"}')
say "2. 50 agents with the monitor running sustain >= 100 steps/s: $verdict ($rate50 steps/s)"
say ""

say "3. real time at 10 Hz, 50 agents (+ world + monitor), CPU over a ${rt_seconds} s window after discovery"
dir=$work/rt50
start_run 50 realtime "$dir" --rate 10 --steps 100000
wait_present "$dir/world.log"
sleep 3
measure_window "${agent_pids[@]}" "$world_pid" "$monitor_pid"
stats=$(agent_stats "${agent_pids[@]}")
wcpu=$(cpu_percent "$world_pid")
mcpu=$(cpu_percent "$monitor_pid")
threads=$(ls "/proc/${agent_pids[0]}/task" | wc -l)
say "   per agent: $stats; $threads threads per agent"
say "   world $wcpu % of a core ($(($(rss_kb "$world_pid") / 1024)) MB), monitor $mcpu % ($(($(rss_kb "$monitor_pid") / 1024)) MB)"
kill -INT "$world_pid"
finish_run "$dir"
say "   $(grep -o 'tick [0-9]*/[0-9]*: [0-9.]* Hz[^,]*, [0-9/]* robots moving' "$dir/world.log" | tail -1)"
present=$(awk -v a="$t_launch" -v b="$t_present" 'BEGIN {printf "%.2f", b - a}')

# 3b. The same through grf-launch with run.transport=discovery: a Discovery Server and UDP on
# loopback, the setup for a LAN or for swarms past ~100 participants (discovery traffic stops
# growing with the square of the participants).
say "3b. the same with a Discovery Server (grf-launch, run.transport=discovery, UDP on loopback)"
ds_out=$work/rt50-discovery
"$build/launcher/grf-launch" "$scenario" --mode realtime --set run.rate_hz=10 \
  --set "run.domain=$domain" --set run.transport=discovery --steps 100000 --out "$ds_out" -q \
  --bin-dir "$build" >"$work/rt50-discovery.log" 2>&1 &
launch_pid=$!
pids=("$launch_pid")
wait_present "$ds_out/logs/world.log"
sleep 3
mapfile -t ds_agents < <(pgrep -P "$launch_pid" -f grf-agent)
measure_window "${ds_agents[@]}"
ds_stats=$(agent_stats "${ds_agents[@]}")
kill -INT "$launch_pid"
launch_rc=0
wait "$launch_pid" || launch_rc=$?
pids=()
((launch_rc == 130)) || { echo "grf-launch (discovery server) exited with $launch_rc" >&2; tail "$work/rt50-discovery.log" >&2; exit 1; }
say "   per agent: $ds_stats"
say "   $(grep -o 'tick [0-9]*/[0-9]*: [0-9.]* Hz[^,]*, [0-9/]* robots moving' "$ds_out/logs/world.log" | tail -1)"
say ""
say "4. discovery: all 50 agents and the monitor present $present s after launch (world's own count: $(grep -o 'present after [0-9.]* s' "$dir/world.log"))"
say "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "report written to $report"
