#!/usr/bin/env bash
# The bridge at work (run.mode bridge, issue 10): a whole emulated e-puck swarm driven through
# grf-world --mode bridge by grf-launch, on this host, until it segregates (or the scenario's
# steps run out):
#   - the step at which the clusters first equal the groups, and the clusters at the end;
#   - CPU (% of one core) and RSS of every process (world, monitor, emulator, agents), over a
#     window after discovery;
#   - the world's report: pose-to-command latency, safety stops, poses taken.
# Usage: tests/bench/bridge_bench.sh [BUILD_DIR] [SCENARIO]  (default build,
# deploy/scenarios/epuck-bridge-5x6.yaml). Env: WINDOW (CPU window in s, 30), DOMAIN (150), EXTRA
# (more grf-launch arguments). Prints a report and writes it to BUILD_DIR/bridge_bench.txt.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
scenario=${2:-$root/deploy/scenarios/epuck-bridge-5x6.yaml}
window=${WINDOW:-30}
domain=${DOMAIN:-150}
work=$build/bridge_bench_work
report=$build/bridge_bench.txt
launch=$build/launcher/grf-launch
rm -rf "$work"
mkdir -p "$work"
: >"$report"
say() { echo "$*" | tee -a "$report"; }
lp=
cleanup() {
  [ -n "$lp" ] && kill -INT "$lp" 2>/dev/null
  return 0
}
trap cleanup EXIT

say "== bridge: $(basename "$scenario") through grf-launch --mode bridge (emulated robots), domain $domain"
out=$work/run
# shellcheck disable=SC2086
"$launch" "$scenario" --mode bridge --set "run.domain=$domain" --out "$out" --trajectory --quiet ${EXTRA:-} \
  >"$work/launch.out" 2>&1 &
lp=$!
for _ in $(seq 300); do grep -q 'present after' "$out/logs/world.log" 2>/dev/null && break; sleep 1; done
sleep 3
hz=$(getconf CLK_TCK)
say "CPU % of a core and RSS over ${window} s after discovery:"
python3 - "$out/launch.json" "$window" "$hz" <<'PY' | tee -a "$report"
import json, sys, time
l = json.load(open(sys.argv[1])); window = float(sys.argv[2]); hz = float(sys.argv[3])
kids = {c["name"]: c["pid"] for c in l["children"]}
def cpu(pid):
    f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(f[11]) + int(f[12])) / hz
def rss(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"): return int(line.split()[1]) / 1024.0
    return 0.0
c0 = {n: cpu(p) for n, p in kids.items()}; t0 = time.time()
rs = {n: [] for n in kids}
while time.time() - t0 < window:
    for n, p in kids.items(): rs[n].append(rss(p))
    time.sleep(1.0)
dt = time.time() - t0
use = {n: 100.0 * (cpu(p) - c0[n]) / dt for n, p in kids.items()}
agents = [n for n in kids if n.startswith("agent-")]
print("process | CPU % | RSS MB (max)")
for n in ("world", "monitor", "robots"):
    if n in use: print("%s | %.2f | %.1f" % (n, use[n], max(rs[n])))
a_cpu = [use[n] for n in agents]; a_rss = [max(rs[n]) for n in agents]
print("agents (%d), mean (max) | %.2f (%.2f) | %.1f (%.1f)" % (len(agents), sum(a_cpu) / len(a_cpu), max(a_cpu),
      sum(a_rss) / len(a_rss), max(a_rss)))
PY
set +e
wait "$lp"
code=$?
set -e
lp=
say "grf-launch exit $code"
python3 - "$out" <<'PY' | tee -a "$report"
import csv, json, sys
out = sys.argv[1]
s = json.load(open(f"{out}/summary.json"))
w = json.load(open(f"{out}/world.json"))
b = w["bridge"]; l = b["pose_to_command"]
rows = list(csv.DictReader(open(f"{out}/metrics.csv")))
print(f"steps {s['steps']}, groups {s['groups'] if 'groups' in s else '?'}: clusters first equal the groups at step "
      f"{s['first_step_at_groups']}, clusters at the end {rows[-1]['clusters']}, wall {w['wall_s']:.1f} s")
print(f"pose to command: mean {1e3 * l['mean_s']:.1f} ms, p50 {1e3 * l['p50_s']:.1f} ms, "
      f"p95 {1e3 * l['p95_s']:.1f} ms, max {1e3 * l['max_s']:.1f} ms ({l['count']} commands)")
print(f"poses accepted {b['poses_accepted']}, rejected {b['poses_rejected']}, out of order {b['poses_out_of_order']}; "
      f"commands sent {b['commands_sent']}")
print(f"safety stops: stale pose {b['stale_pose_stops']}, silent agent {b['silent_agent_stops']}, "
      f"arena {b['arena_stops']}, too close {b['proximity_stops']} ({b['stopped_robot_ticks']} robot-ticks stopped)")
PY
say "report: $report"
