#!/usr/bin/env bash
# System tests of grf-launch with the real processes (grf-world, grf-monitor, one grf-agent per
# robot) on this host over shared memory. Usage: launch_system_test.sh MODE, MODE one of
#   parity         a whole run exits 0, writes metrics.csv, summary.json, trajectory.csv, and the
#                  trajectory equals grf-sim's for the same scenario and seed, byte for byte;
#   sigint         SIGINT mid-run: exit 130 within seconds, no process or shared memory left,
#                  the outputs written so far valid;
#   kill-agent     kill -9 of one agent mid-run (real-time mode, 6 s): the run goes on to its
#                  end, the launcher exits non-zero, no process or shared memory left;
#   kill-launcher  kill -9 of the launcher: every child dies (PR_SET_PDEATHSIG) and removes its
#                  shared memory;
#   parity-minimal the same with the minimal baseline (deploy/scenarios/minimal-demo.yaml, 400
#                  steps): agents keep their robot's heading, the world gives them every robot;
#   parity-minimal-70  the same with 70 robots (5 x 14, arena half-width 3, 150 steps): each
#                  grf/sensing sample carries 69 neighbours, beyond the 64 one held before its
#                  neighbours' messages moved to one flat sequence;
#   parity-adaptive  the same with sampler.proposal adaptive: each agent keeps its robot's
#                  proposal sigma from step to step (grf-sim keeps one sampler per robot);
#   parity-pso     the same with pso-orca (tests/launch/pso-3x3.yaml): each agent's message
#                  (its PSO fitness and memory) reaches its neighbours' agents through the world;
#                  pso.update sequential (grf-sim only) is refused with an error naming the key;
#   discovery      run.transport discovery: the launcher starts a fast-discovery-server, every
#                  process is its client, the run exits 0 with grf-sim's trajectory, and nothing
#                  (server included) is left;
#   source-peer    --source peer --mode realtime: --source reaches every process (the world too,
#                  which then publishes poses instead of sensing), the run exits 0, every agent
#                  commanded its robot and the robots moved;
#   source-mismatch  the world, the monitor and agents 0-4 with --source peer, agent 5 started by
#                  hand with --source sensing (as on another host with other options): the agent
#                  exits 2 saying the world takes neighbours from peer, the world ends the run
#                  naming robot 5, and the launch fails with that message, without waiting for
#                  the discovery timeout.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
mode=${1:?usage: $0 parity|parity-adaptive|parity-minimal|parity-minimal-70|parity-pso|sigint|kill-agent|kill-launcher|discovery|source-peer|source-mismatch}
domain=${GRF_TEST_DOMAIN:-171}
work=${GRF_TEST_WORK:-/tmp/grf-launch-tests}/$mode
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
launch_test_init
out=$work/out
common=(--out "$out" --trajectory --quiet --bin-dir "$GRF_BUILD_DIR" --set "run.domain=$domain")

case $mode in
parity)
  seed=7
  start=$SECONDS
  rc=0
  "$launch" "$scenario" --seed $seed "${common[@]}" --timeout 150 >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc after $((SECONDS - start)) s"
  [ $rc -eq 0 ] || fail "grf-launch exited $rc"
  for f in metrics.csv summary.json trajectory.csv launch.json; do [ -s "$out/$f" ] || fail "$out/$f missing"; done
  check_csv "$out/metrics.csv"
  check_csv "$out/trajectory.csv"
  check_json "$out/summary.json"
  python3 - "$out/summary.json" "$out/launch.json" <<'EOF' || fail "summary.json or launch.json has wrong values"
import json, sys
s, l = (json.load(open(p)) for p in sys.argv[1:3])
assert s["steps"] == 200 and s["robots"] == 6 and s["groups"] == 2, s
assert l["exit_code"] == 0 and l["discovery_s"] is not None and not l["failures"], l
print("-- discovery after %.2f s, run %.2f s" % (l["discovery_s"], l["wall_s"]))
EOF
  "$sim" "$scenario" --seed $seed --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
  cmp -s "$work/sim/metrics.csv" "$out/metrics.csv" || note "(note: metrics.csv differs from grf-sim's)"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  ;;

parity-adaptive)
  seed=7
  adaptive=(--set sampler.proposal=adaptive)
  rc=0
  "$launch" "$scenario" --seed $seed "${adaptive[@]}" "${common[@]}" --timeout 150 >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc"
  [ $rc -eq 0 ] || { cat "$work/launch.out" >&2; fail "grf-launch exited $rc"; }
  check_csv "$out/trajectory.csv"
  "$sim" "$scenario" --seed $seed "${adaptive[@]}" --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
  # The check can tell: the fixed step gives another run.
  "$sim" "$scenario" --seed $seed --out "$work/sim-fixed" --trajectory --quiet >/dev/null
  ! cmp -s "$work/sim/trajectory.csv" "$work/sim-fixed/trajectory.csv" ||
    fail "sampler.proposal adaptive makes no difference here"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  ;;

parity-minimal)
  # The minimal baseline: each agent keeps its robot's heading (one controller per process, as
  # grf-sim keeps one per robot), and the world gives every agent every robot (a global view).
  scenario=$GRF_SOURCE_DIR/deploy/scenarios/minimal-demo.yaml
  rc=0
  "$launch" "$scenario" --steps 400 "${common[@]}" --timeout 150 >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc"
  [ $rc -eq 0 ] || { cat "$work/launch.out" >&2; fail "grf-launch exited $rc"; }
  check_csv "$out/trajectory.csv"
  "$sim" "$scenario" --steps 400 --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
  # The check can tell: with the range limited to sensing, this run goes otherwise.
  "$sim" "$scenario" --steps 400 --set minimal.range=sensing --out "$work/sim-range" --trajectory --quiet >/dev/null
  ! cmp -s "$work/sim/trajectory.csv" "$work/sim-range/trajectory.csv" ||
    fail "minimal.range makes no difference here: a world without a global view would pass"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  ;;

parity-minimal-70)
  scenario=$GRF_SOURCE_DIR/deploy/scenarios/minimal-demo.yaml
  size=(--steps 150 --set groups.count=5 --set groups.size=14 --set arena.half_width=3)
  rc=0
  "$launch" "$scenario" "${size[@]}" "${common[@]}" --timeout 170 >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc"
  [ $rc -eq 0 ] || { cat "$work/launch.out" >&2; fail "grf-launch exited $rc"; }
  check_csv "$out/trajectory.csv"
  python3 - "$out/summary.json" <<'EOF' || fail "summary.json: not a 70-robot run"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["robots"] == 70 and s["steps"] == 150, s
EOF
  "$sim" "$scenario" "${size[@]}" --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
  "$sim" "$scenario" "${size[@]}" --set minimal.range=sensing --out "$work/sim-range" --trajectory --quiet >/dev/null
  ! cmp -s "$work/sim/trajectory.csv" "$work/sim-range/trajectory.csv" ||
    fail "minimal.range makes no difference here: a world without a global view would pass"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  ;;

parity-pso)
  scenario=$GRF_SOURCE_DIR/tests/launch/pso-3x3.yaml
  rc=0
  "$launch" "$scenario" "${common[@]}" --timeout 150 >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc"
  [ $rc -eq 0 ] || { cat "$work/launch.out" >&2; fail "grf-launch exited $rc"; }
  check_csv "$out/trajectory.csv"
  "$sim" "$scenario" --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
  # The check can tell: the order in which messages are seen changes this run.
  "$sim" "$scenario" --set pso.update=sequential --out "$work/sim-seq" --trajectory --quiet >/dev/null
  ! cmp -s "$work/sim/trajectory.csv" "$work/sim-seq/trajectory.csv" ||
    fail "pso.update makes no difference here: messages do not matter in this run"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  rc=0
  "$launch" "$scenario" --out "$work/out-seq" --quiet --bin-dir "$GRF_BUILD_DIR" --set "run.domain=$domain" \
    --set pso.update=sequential --timeout 30 >"$work/launch-seq.out" 2>&1 || rc=$?
  [ $rc -eq 2 ] || fail "grf-launch with pso.update=sequential exited $rc, not 2"
  grep -q "pso.update=sequential: pso.update: sequential runs only in grf-sim" "$work/launch-seq.out" ||
    { cat "$work/launch-seq.out" >&2; fail "no error naming pso.update"; }
  ;;

discovery)
  command -v fast-discovery-server >/dev/null || { note "skipped: fast-discovery-server is not installed"; exit 77; }
  seed=3
  rc=0
  env -u ROS_DISCOVERY_SERVER "$launch" "$scenario" --seed $seed "${common[@]}" --set run.transport=discovery \
    --timeout 150 >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc"
  [ $rc -eq 0 ] || { cat "$work/launch.out" >&2; fail "grf-launch exited $rc"; }
  ls "$out"/logs/discovery* >/dev/null 2>&1 || fail "no discovery-server log: was the server started?"
  python3 - "$out/launch.json" <<'EOF' || fail "launch.json has wrong values"
import json, sys
l = json.load(open(sys.argv[1]))
assert l["exit_code"] == 0 and l["discovery_s"] is not None and not l["failures"], l
print("-- discovery through the server after %.2f s" % l["discovery_s"])
EOF
  "$sim" "$scenario" --seed $seed --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  ;;

source-peer)
  rc=0
  "$launch" "$scenario" --source peer --mode realtime --set run.rate_hz=50 --steps 150 "${common[@]}" --timeout 150 \
    >"$work/launch.out" 2>&1 || rc=$?
  note "grf-launch exit $rc"
  [ $rc -eq 0 ] || { cat "$work/launch.out" >&2; fail "grf-launch --source peer --mode realtime exited $rc"; }
  grep -q 'neighbours from peer' "$out/logs/world.log" || fail "the world did not take run.source peer from --source"
  for i in 0 1 2 3 4 5; do
    grep -q 'neighbours from peer' "$out/logs/agent-$i.log" || fail "agent $i is not in peer mode"
    commands=$(sed -n 's/.*summary: id [0-9]* last_step [0-9a-z]* commands \([0-9]*\).*/\1/p' "$out/logs/agent-$i.log")
    [ "${commands:-0}" -gt 0 ] || fail "agent $i commanded nothing (summary: ${commands:-none})"
  done
  check_csv "$out/trajectory.csv"
  python3 - "$out" <<'EOF3' || fail "the real-time peer-mode run did not move the robots to its end"
import csv, json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
assert s["steps"] == 150 and not s["interrupted"], s
rows = list(csv.DictReader(open(os.path.join(out, "trajectory.csv"))))
first = {r["id"]: (float(r["x"]), float(r["y"])) for r in rows if r["step"] == "0"}
last = {r["id"]: (float(r["x"]), float(r["y"])) for r in rows if r["step"] == "150"}
# How far each robot travelled over the run (not start to end, where a robot may come back).
path, at = {}, {}
for r in sorted(rows, key=lambda r: int(r["step"])):
    p = (float(r["x"]), float(r["y"]))
    if r["id"] in at:
        path[r["id"]] = path.get(r["id"], 0.0) + ((p[0] - at[r["id"]][0]) ** 2 + (p[1] - at[r["id"]][1]) ** 2) ** 0.5
    at[r["id"]] = p
moved = [i for i in first if path.get(i, 0.0) > 1e-3]
assert len(first) == 6 and len(last) == 6 and len(moved) == 6, (first, last, path)
print("-- 150 real-time ticks in peer mode, every robot moved")
EOF3
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  check_no_shm_left
  ;;

source-mismatch)
  # Lock-step: the world waits for all six agents, so without the check it would wait for the
  # discovery timeout (120 s) and fail differently ("started without every agent").
  start_launcher "$scenario" --source peer --agents 0-4 "${common[@]}" --timeout 60
  "$GRF_BUILD_DIR/agent/grf-agent" --id 5 --scenario "$scenario" --source sensing --set "run.domain=$domain" \
    >"$work/agent-5.log" 2>&1 &
  stray=$!
  run_pids="$run_pids $stray"
  rc=0
  wait "$launcher_pid" || rc=$?
  launcher_pid=
  # Bounded: an agent that never hears the world (gone before the agent's grf/world reader
  # matched it) would wait for a world for ever; then this fails with the logs, not by ctest's
  # timeout without them.
  if ! wait_until 30 test -z "$(live_pids "$stray")"; then
    cat "$work/agent-5.log" >&2
    tail -n 20 "$out/logs/world.log" >&2
    fail "the agent with --source sensing did not exit within 30 s of the launcher"
  fi
  arc=0
  wait "$stray" || arc=$?
  note "grf-launch exit $rc, the stray agent's exit $arc"
  [ $rc -eq 1 ] || fail "grf-launch exited $rc, expected 1 (a failed world)"
  grep -q "robot 5's agent takes neighbours from sensing, this world from peer" "$work/launch.out" ||
    fail "the launcher did not report the world's error naming robot 5"
  grep -q "world .*failed: exit" "$work/launch.out" || fail "the launcher did not report the world's failure"
  ! grep -q 'without everyone' "$out/logs/world.log" || fail "the world waited for the discovery timeout"
  [ $arc -eq 2 ] || { cat "$work/agent-5.log" >&2; fail "the agent with --source sensing exited $arc, expected 2"; }
  grep -q 'the world takes neighbours from peer, this agent from sensing' "$work/agent-5.log" ||
    fail "the agent did not say the world takes neighbours from elsewhere"
  pgid=$(launch_json "$out" process_group)
  check_no_run_processes
  ;;

sigint)
  start_launcher "$scenario" --steps 10000000 "${common[@]}"
  wait_until 60 rows_at_least "$out/metrics.csv" 20 || fail "the run did not start stepping"
  record_shm $(group_pids "$pgid")
  [ -s "$work/shm-files" ] || fail "the run's processes use no shared memory (transport shm expected)"
  t0=$(date +%s%N)
  kill -INT "$launcher_pid"
  rc=0
  wait "$launcher_pid" || rc=$?
  ms=$((($(date +%s%N) - t0) / 1000000))
  launcher_pid=
  note "grf-launch exit $rc, $ms ms after SIGINT"
  [ $rc -eq 130 ] || fail "exit $rc after SIGINT, expected 130"
  ((ms < 8000)) || fail "took $ms ms to stop"
  check_no_run_processes
  check_no_shm_left
  check_csv "$out/metrics.csv"
  [ "$(rows "$out/metrics.csv")" -ge 20 ] || fail "metrics.csv lost rows"
  check_csv "$out/trajectory.csv"
  check_json "$out/summary.json"
  check_json "$out/launch.json"
  # What was written is a consistent prefix of the run: steps 0..S in metrics.csv, every robot
  # at every one of those steps in trajectory.csv, summary.json saying it was interrupted at S.
  python3 - "$out" <<'EOF2' || fail "the outputs of the interrupted run do not agree"
import csv, json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
m = [int(r["step"]) for r in csv.DictReader(open(os.path.join(out, "metrics.csv")))]
t = [(int(r["step"]), int(r["id"])) for r in csv.DictReader(open(os.path.join(out, "trajectory.csv")))]
assert s["interrupted"] is True, s
assert m == list(range(len(m))), "metrics.csv steps are not 0..n"
assert s["steps"] == m[-1], (s["steps"], m[-1])
assert t == [(k, i) for k in m for i in range(6)], "trajectory.csv is not every robot at every step"
print("-- interrupted at step %d: metrics.csv, trajectory.csv and summary.json agree" % s["steps"])
EOF2
  ;;

kill-agent)
  # Real time at 100 Hz for 600 steps: 6 s whatever the machine's speed, so the kill lands
  # mid-run; the world stops the silent robot after its command deadline and goes on to the end.
  start_launcher "$scenario" --mode realtime --set run.rate_hz=100 --steps 600 "${common[@]}" --timeout 150
  wait_until 60 rows_at_least "$out/metrics.csv" 20 || fail "the run did not start stepping"
  victim=$(child_pid "$out" agent-4)
  [ -n "$victim" ] || fail "agent 4 not found"
  record_shm "$victim"
  [ -s "$work/shm-files" ] || fail "agent 4 uses no shared memory (transport shm expected)"
  kill -KILL "$victim"
  note "killed agent 4 (pid $victim) at metrics row $(rows "$out/metrics.csv")"
  record_shm $(group_pids "$pgid")
  rc=0
  wait "$launcher_pid" || rc=$?
  launcher_pid=
  note "grf-launch exit $rc"
  [ $rc -ne 0 ] || fail "grf-launch exited 0 although an agent was killed"
  [ $rc -ne 130 ] && [ $rc -ne 143 ] || fail "exit $rc: the launcher was not interrupted"
  grep -q 'agent-4.*killed by SIGKILL' "$work/launch.out" || fail "the launcher did not report agent-4's death"
  check_no_run_processes
  check_no_shm_left
  check_csv "$out/metrics.csv"
  check_json "$out/launch.json"
  ;;

kill-launcher)
  start_launcher "$scenario" --steps 10000000 "${common[@]}"
  wait_until 60 rows_at_least "$out/metrics.csv" 20 || fail "the run did not start stepping"
  record_shm $(group_pids "$pgid")
  kill -KILL "$launcher_pid"
  wait "$launcher_pid" 2>/dev/null || true
  launcher_pid=
  note "killed grf-launch; waiting for its children: $run_pids"
  wait_until 15 no_run_processes_left || check_no_run_processes
  # They were told SIGTERM and exit cleanly, taking their shared memory with them.
  wait_until 5 no_shm_left || check_no_shm_left
  ;;

*)
  fail "unknown mode $mode"
  ;;
esac
note "ok"
