#!/usr/bin/env bash
# Benchmarks of the distributed runtime at the paper's swarm sizes and on lossy links (issue 8),
# through grf-launch with the default transport (star), on this host:
#   1. lock-step steps/s and the time from launch until every agent is present, for 10, 50, 150
#      and 300 agents, against grf-sim (2 threads) on the same scenario in the same run;
#   2. lock-step steps/s of the default scenario (18 agents) at 0, 5, 10 and 30 % random UDP
#      loss (nftables in a network namespace; needs root), as a ratio to lossless in the same run;
#   3. CPU (% of one core) and RSS per agent in real time at 10 Hz with 50 and 150 agents.
# Every lock-step run is also checked byte-identical to grf-sim (trajectory.csv).
# Usage: tests/bench/scale_bench.sh [BUILD_DIR]  (default build). Env: SIZES (default
# "10 50 150 300"), LOSSES ("0 5 10 30"), RT_SIZES ("50 150"), RT_SECONDS (window, 20); " "
# skips a part,
# DOMAIN (first domain, 120). Prints a report and writes it to BUILD_DIR/scale_bench.txt.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
sizes=${SIZES:-10 50 150 300}
losses=${LOSSES:-0 5 10 30}
rt_sizes=${RT_SIZES:-50 150}
rt_seconds=${RT_SECONDS:-20}
domain=${DOMAIN:-120}
work=$build/scale_bench_work
report=$build/scale_bench.txt
launch=$build/launcher/grf-launch
sim=$build/sim/grf-sim
rm -rf "$work"
mkdir -p "$work"
: >"$report"
say() { echo "$*" | tee -a "$report"; }
ns=
cleanup() {
  pkill -INT -f "$launch" 2>/dev/null || true
  [ -n "$ns" ] && ip netns del "$ns" 2>/dev/null
  return 0
}
trap cleanup EXIT

# scenario_for N: a scenario file and overrides giving N robots.
scenario_for() {
  case $1 in
    10) echo "$root/deploy/scenarios/segregation-5x10.yaml --set groups.size=2" ;;
    50) echo "$root/deploy/scenarios/segregation-5x10.yaml" ;;
    150) echo "$root/deploy/scenarios/segregation-15x10.yaml" ;;
    300) echo "$root/deploy/scenarios/segregation-5x60.yaml" ;;
    *) echo "unknown size $1" >&2; exit 2 ;;
  esac
}
world_steps_per_s() { grep -h -o '[0-9.]* steps/s' "$1/logs/world.log" | tail -1 | cut -d' ' -f1; }
discovery() { python3 -c 'import json,sys; print("%.1f" % json.load(open(sys.argv[1]))["discovery_s"])' "$1/launch.json"; }
sim_steps_per_s() { python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("%.0f" % (s["steps"]/s["wall_s"]))' "$1/summary.json"; }

say "== 1. lock-step, one process per robot (grf-launch, transport star), against grf-sim, $(date -u +%F)"
say "agents | steps | distributed steps/s | grf-sim steps/s (2 threads) | ratio | all present after (s) | per agent (ms) | identical"
for n in $sizes; do
  read -r -a sc <<<"$(scenario_for "$n")"
  steps=$((n <= 50 ? 2000 : 300))
  out=$work/lock-$n
  "$launch" "${sc[@]}" --seed 11 --steps $steps --set "run.domain=$domain" --out "$out" --trajectory --quiet \
    --timeout 1200 >"$work/lock-$n.out" 2>&1 || { say "$n agents: grf-launch failed (see $work/lock-$n.out)"; continue; }
  "$sim" "${sc[@]}" --seed 11 --steps $steps --threads 2 --trajectory --out "$work/sim-$n" --quiet >/dev/null
  same=no
  cmp -s "$out/trajectory.csv" "$work/sim-$n/trajectory.csv" && same=yes
  d=$(world_steps_per_s "$out")
  s=$(sim_steps_per_s "$work/sim-$n")
  t=$(discovery "$out")
  say "$n | $steps | $d | $s | $(python3 -c "print('%.4f' % ($d / $s))") | $t | $(python3 -c "print('%.0f' % (1000 * $t / $n))") | $same"
done

say ""
say "== 2. lock-step under random UDP loss (default scenario, 18 agents, 300 steps, ratio to lossless in this run)"
if [ "$(id -u)" -eq 0 ] && command -v nft >/dev/null && ip netns add grf-bench-$$ 2>/dev/null; then
  ns=grf-bench-$$
  ip -n "$ns" link set lo up
  ip netns exec "$ns" nft add table inet grf_loss
  ip netns exec "$ns" nft 'add chain inet grf_loss in { type filter hook input priority 0; }'
  "$sim" "$root/deploy/scenarios/default.yaml" --seed 5 --steps 300 --trajectory --out "$work/sim-loss" --quiet >/dev/null
  say "loss % | steps/s | ratio to lossless | resend rounds | identical"
  base=
  for p in $losses; do
    ip netns exec "$ns" nft flush chain inet grf_loss in
    ((p > 0)) && ip netns exec "$ns" nft "add rule inet grf_loss in meta l4proto udp numgen random mod 100 < $p drop"
    out=$work/loss-$p
    ip netns exec "$ns" "$launch" "$root/deploy/scenarios/default.yaml" --seed 5 --steps 300 --set "run.domain=$domain" \
      --out "$out" --trajectory --quiet --timeout 600 >"$work/loss-$p.out" 2>&1 || { say "$p %: failed"; continue; }
    d=$(world_steps_per_s "$out")
    [ -z "$base" ] && base=$d
    rounds=$(grep -h -o 'in [0-9]* rounds' "$out/logs/world.log" | grep -o '[0-9]*')
    same=no
    cmp -s "$out/trajectory.csv" "$work/sim-loss/trajectory.csv" && same=yes
    say "$p | $d | $(python3 -c "print('%.2f' % ($d / $base))") | $rounds | $same"
  done
  ip netns del "$ns"
  ns=
else
  say "(skipped: needs root, nft and ip netns)"
fi

say ""
say "== 3. real time at 10 Hz: per agent process, over a ${rt_seconds} s window after discovery"
say "agents | CPU % of a core, mean (max) | RSS MB, mean (max) | world CPU % | monitor CPU %"
hz=$(getconf CLK_TCK)
for n in $rt_sizes; do
  read -r -a sc <<<"$(scenario_for "$n")"
  out=$work/rt-$n
  "$launch" "${sc[@]}" --seed 11 --mode realtime --set run.rate_hz=10 --steps 100000 --set "run.domain=$domain" \
    --out "$out" --quiet >"$work/rt-$n.out" 2>&1 &
  lp=$!
  # launch.json has the discovery time only at the end: the world's log says when all are present.
  for _ in $(seq 300); do grep -q 'present after' "$out/logs/world.log" 2>/dev/null && break; sleep 1; done
  sleep 3
  python3 - "$out/launch.json" "$rt_seconds" "$hz" <<'EOF' | tee -a "$report"
import json, sys, time
l = json.load(open(sys.argv[1])); window = float(sys.argv[2]); hz = float(sys.argv[3])
kids = {c["name"]: c["pid"] for c in l["children"]}
def cpu(pid):
    f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(f[11]) + int(f[12])) / hz
def rss(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"): return int(line.split()[1]) / 1024.0
c0 = {n: cpu(p) for n, p in kids.items()}; t0 = time.time()
rs = {n: [] for n in kids}
while time.time() - t0 < window:
    for n, p in kids.items(): rs[n].append(rss(p))
    time.sleep(1.0)
dt = time.time() - t0
use = {n: 100.0 * (cpu(p) - c0[n]) / dt for n, p in kids.items()}
agents = [n for n in kids if n.startswith("agent-")]
a_cpu = [use[n] for n in agents]; a_rss = [max(rs[n]) for n in agents]
print("%d | %.2f (%.2f) | %.1f (%.1f) | %.1f | %.1f" % (len(agents), sum(a_cpu) / len(a_cpu), max(a_cpu),
      sum(a_rss) / len(a_rss), max(a_rss), use.get("world", 0), use.get("monitor", 0)))
EOF
  kill -INT $lp
  wait $lp || true
done
say ""
say "report: $report"
