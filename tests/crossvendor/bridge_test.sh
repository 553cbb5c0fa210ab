#!/usr/bin/env bash
# crossvendor.bridge: the swarm of tests/crossvendor/bridge-2x4.yaml run by grf-launch --mode
# bridge --robots external (grf-world bridging, the agents, the monitor: Fast DDS over UDP) with
# the robots played by grf-cyclone-robots (Cyclone DDS, ROS 2 topics and types). It checks that
# - the robots start exactly where the scenario's initial state puts them (the initial CSV, taken
#   from grf-sim's trajectory at step 0) and the world sees them there, bit for bit;
# - Twists reach every robot every tick and poses reach the world at the mocap rate;
# - every robot moved, and the world's last view of the robots is where Cyclone says they are;
# - the swarm started mixed and is segregated at the end (metrics.csv: clusters == groups).
# Nothing waits a fixed time: each step waits for its condition, with a generous limit.
#
# Usage: bridge_test.sh  (environment: GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK,
# GRF_TEST_DOMAIN). Exit 0 pass, 1 fail (the run's files are kept), 77 skipped.
set -euo pipefail
build=${GRF_BUILD_DIR:?GRF_BUILD_DIR not set}
src=${GRF_SOURCE_DIR:?GRF_SOURCE_DIR not set}
domain=${GRF_TEST_DOMAIN:-165}
scenario=$src/tests/crossvendor/bridge-2x4.yaml
robots_bin=$build/tests/crossvendor/grf-cyclone-robots
for b in "$robots_bin" "$build/sim/grf-sim" "$build/launcher/grf-launch"; do
  [ -x "$b" ] || { echo "FAIL: $b is not built" >&2; exit 1; }
done

mkdir -p "${GRF_TEST_WORK:?GRF_TEST_WORK not set}"
work=$(mktemp -d "$GRF_TEST_WORK/bridge.XXXXXX")
robots_pid=""
launch_pid=""
passed=0
cleanup() {
  local p
  for p in $launch_pid $robots_pid; do
    if kill -0 "$p" 2>/dev/null; then
      kill -TERM "$p" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$p" 2>/dev/null || true
    fi
  done
  wait 2>/dev/null || true
  if [ $passed = 1 ]; then
    rm -rf "$work"
  else
    echo "FAIL: this run's files are kept in $work" >&2
  fi
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
note() { echo "-- $*"; }
# wait_until SECONDS COMMAND...: polls COMMAND every 0.1 s; false if it never succeeds in time.
wait_until() {
  local limit=$1 start=$SECONDS
  shift
  while ! "$@"; do
    ((SECONDS - start < limit)) || return 1
    sleep 0.1
  done
}

# The robots' namespace is this test's own (its pid), so that no other run on this host and
# domain shares a topic with it.
ns="xv$$_robot_{id}"
sets=(--set "run.domain=$domain" --set "robots.namespace=$ns")
export GRF_FASTDDS_PROFILES=$src/deploy/fastdds

# 1. The scenario's initial state: grf-sim's trajectory at step 0 (the initializer the world
#    and grf-robot-emu use), as id,x,y.
"$build/sim/grf-sim" "$scenario" --steps 1 --trajectory --out "$work/sim" -q "${sets[@]}" >"$work/sim.log" 2>&1 ||
  fail "grf-sim: $(cat "$work/sim.log")"
awk -F, 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next} $c["step"] == 0 {print $c["id"] "," $c["x"] "," $c["y"]}' \
  "$work/sim/trajectory.csv" >"$work/initial.csv"
robots=$(wc -l <"$work/initial.csv")
[ "$robots" -ge 2 ] || fail "no initial positions in $work/sim/trajectory.csv"
note "$robots robots from $work/initial.csv"

# 2. The robots first (the world waits for every robot's pose before it starts).
"$robots_bin" "$work/initial.csv" --domain "$domain" --namespace "$ns" --out "$work/final.csv" \
  >"$work/robots.log" 2>&1 &
robots_pid=$!
robots_up() { grep -q "robots on domain" "$work/robots.log"; }
wait_until 30 robots_up || fail "grf-cyclone-robots did not come up: $(cat "$work/robots.log")"
note "$(head -1 "$work/robots.log")"

# 3. The run. --timeout bounds it (400 ticks at 20 Hz are 20 s).
start=$SECONDS
"$build/launcher/grf-launch" "$scenario" --mode bridge --robots external --out "$work/run" --trajectory \
  --discovery-timeout 60 --timeout 300 "${sets[@]}" >"$work/launch.out" 2>"$work/launch.err" &
launch_pid=$!
rc=0
wait "$launch_pid" || rc=$?
launch_pid=""
note "grf-launch exited $rc after $((SECONDS - start)) s: $(cat "$work/launch.out")"
[ $rc = 0 ] || fail "grf-launch exit $rc: $(tail -20 "$work/launch.err")"

# 4. The robots stop on SIGINT (130), writing their final poses.
kill -INT "$robots_pid"
rc=0
wait "$robots_pid" || rc=$?
robots_pid=""
[ $rc = 130 ] || fail "grf-cyclone-robots exit $rc on SIGINT (expected 130): $(tail -5 "$work/robots.log")"
cat "$work/robots.log"

# 5. What happened.
python3 - "$work" "$robots" <<'EOF' || fail "the checks above"
import csv, json, math, re, sys
work, n = sys.argv[1], int(sys.argv[2])
failed = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failed.append(what)

def poses(path):  # id -> (x, y), from an id,x,y file
    out = {}
    with open(path) as f:
        for row in csv.reader(f):
            if row and row[0] != "id":
                out[int(row[0])] = (float(row[1]), float(row[2]))
    return out

initial, final = poses(f"{work}/initial.csv"), poses(f"{work}/final.csv")
summary = json.load(open(f"{work}/run/summary.json"))
scenario_steps = summary["steps"]
world = json.load(open(f"{work}/run/world.json"))
b = world["bridge"]
print(json.dumps(b, indent=1))
check(world["steps"] == scenario_steps, f"{world['steps']} ticks")
check(sorted(final) == sorted(initial) == list(range(n)), "Cyclone wrote the final pose of every robot")

# Every tick sends every robot a Twist; Cyclone took them all (plus the world's final stop, and
# the ones sent as commands came in).
twists = {int(m.group(1)): int(m.group(2))
          for m in re.finditer(r"robot (\d+): (\d+) Twists taken", open(f"{work}/robots.log").read())}
check(b["commands_sent"] >= scenario_steps * n, f"{b['commands_sent']} Twists sent")
check(sorted(twists) == list(range(n)) and min(twists.values()) >= scenario_steps,
      f"every robot took a Twist every tick at least ({min(twists.values())} the fewest)")
# Poses come at 50 Hz against 20 Hz ticks: more than one per tick and robot all along. A pose
# stream that stopped part way (the world stops that robot as stale) falls short of this.
check(b["poses_accepted"] >= scenario_steps * n, f"{b['poses_accepted']} poses accepted (>= {scenario_steps * n})")
check(b["poses_rejected"] == 0 and b["poses_out_of_order"] == 0, "no pose rejected or out of order")

# The world's view (the monitor's trajectory: the controlled point, the centre of a holonomic
# robot): at step 0 exactly the initial CSV, at the end where Cyclone's robots stopped.
steps = {}
with open(f"{work}/run/trajectory.csv") as f:
    for r in csv.DictReader(f):
        steps.setdefault(int(r["step"]), {})[int(r["id"])] = (float(r["x"]), float(r["y"]))
check(steps.get(0) == initial, "the world saw every robot start exactly where the CSV says")
last = steps[max(steps)]
for i in range(n):
    (xw, yw), (xc, yc) = last[i], final[i]
    check(abs(xw - xc) < 0.03 and abs(yw - yc) < 0.03,
          f"robot {i}: the world's last pose ({xw:.3f}, {yw:.3f}) is Cyclone's ({xc:.3f}, {yc:.3f})")
# How far each robot travelled along the world's view of it: a robot that came back near its
# start has still moved (start-to-end distance failed a run once here: 0.013 m after 400 ticks).
order = sorted(steps)
moved = [sum(math.hypot(steps[b][i][0] - steps[a][i][0], steps[b][i][1] - steps[a][i][1])
             for a, b in zip(order, order[1:])) for i in range(n)]
check(min(moved) > 0.02, f"every robot moved (travelled {min(moved):.3f} m at least, {max(moved):.3f} m at most)")

# Segregation.
rows = list(csv.DictReader(open(f"{work}/run/metrics.csv")))
groups = summary["groups"]
check(int(rows[0]["clusters"]) > groups, f"the swarm starts mixed ({rows[0]['clusters']} clusters, {groups} groups)")
check(int(rows[-1]["clusters"]) == groups, f"and ends segregated ({rows[-1]['clusters']} clusters at step {rows[-1]['step']})")
lat = b["pose_to_command"]
print(f"first step at groups: {summary['first_step_at_groups']}; pose to command {1e3 * lat['mean_s']:.1f} ms mean, "
      f"{1e3 * lat['p95_s']:.1f} ms p95 ({lat['count']} commands)")
sys.exit(1 if failed else 0)
EOF
passed=1
echo "PASS"
