#!/usr/bin/env bash
# DDS-Security end to end (run.transport secure, credentials from security/grf-security): a
# lock-step run of 6 agents, world and monitor started first (grf-launch --only world,monitor),
# the agents once four outsiders are in place, each calling the world's and the monitor's
# participants as a tool of the run would (unicast, at their ports):
#   plain     a participant without credentials (run.transport star: the same discovery, no
#             security) reading grf/pose, grf/swarm (every robot's pose) and grf/world and writing
#             robot 0's commands: receives nothing, matches nothing;
#   rogue     a participant whose certificate is signed by another CA (a second grf-security
#             tree): its authentication fails, it receives nothing and matches nothing;
#   observer  the swarm's read-only identity: receives grf/swarm and grf/world (the control: the
#             same readers work);
#   impostor  agent 1's identity writing, in its own partition, commands that claim robot 0: the
#             world matches it (authenticated, allowed) and drops every such command
#             (foreign-writer in its log).
# The trajectory must still equal grf-sim's byte for byte. Then, with no run: an agent identity may
# not create a writer on grf/pose, grf/world, or grf/cmd in another robot's partition (and may in
# its own); the observer may write nothing; the world may write grf/world.
# Nothing here waits a fixed time: each step waits for the state it needs.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
domain=${GRF_TEST_DOMAIN:-112}
work=${GRF_TEST_WORK:-/tmp/grf-security-tests}/access
# shellcheck source=../launch/lib.sh
source "$GRF_SOURCE_DIR/tests/launch/lib.sh"
launch_test_init
probe=$GRF_BUILD_DIR/tests/system/grf-probe
[ -x "$probe" ] || fail "$probe is not built"
tool=$GRF_SOURCE_DIR/security/grf-security

"$tool" "$work/creds" --robots 6 --domains "$domain" >/dev/null
"$tool" "$work/rogue" --robots 1 --domains "$domain" >/dev/null

probe_pids=()
world_side=
agent_side=
stop_probes() {
  local p
  for p in "${probe_pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for p in "${probe_pids[@]}"; do wait "$p" 2>/dev/null || true; done
  probe_pids=()
}
cleanup_all() {
  local rc=$?
  set +e
  for p in "${probe_pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  for p in $world_side $agent_side; do kill -KILL "$p" 2>/dev/null; done
  for g in $( [ -s "$work/out/launch.json" ] && launch_json "$work/out" process_group) \
           $( [ -s "$work/agents/launch.json" ] && launch_json "$work/agents" process_group); do
    for p in $(group_pids "$g"); do kill -KILL "$p" 2>/dev/null; done
  done
  remove_leftover_shm
  [ "$rc" -eq 0 ] && rm -rf "$work"
  exit "$rc"
}
trap cleanup_all EXIT

common=(--set "run.domain=$domain" --timeout-s 300)
# start_probe NAME TRANSPORT [ENV=VALUE...] -- EAVESDROP-ARGS...
start_probe() {
  local name=$1 transport=$2
  shift 2
  local envs=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done
  shift
  env "${envs[@]}" "$probe" "${common[@]}" --set "run.transport=$transport" eavesdrop "$@" \
    >"$work/$name.out" 2>"$work/$name.err" &
  probe_pids+=($!)
  wait_until 30 grep -qsx listening "$work/$name.out" || { cat "$work/$name.err" >&2; fail "probe $name did not start"; }
}
said() { grep -qsx "$2" "$work/$1.out"; }
result() { tail -n 1 "$work/$1.out"; }
field() { python3 -c 'import json, sys; print(json.loads(sys.argv[1])[sys.argv[2]])' "$(result "$1")" "$2"; }

start_probe plain star -- --participant-id 100 --cmd 0
start_probe rogue secure "GRF_SECURITY_DIR=$work/rogue" GRF_SECURITY_IDENTITY=observer -- --participant-id 101
start_probe observer secure "GRF_SECURITY_DIR=$work/creds" GRF_SECURITY_IDENTITY=observer -- --participant-id 102
start_probe impostor secure "GRF_SECURITY_DIR=$work/creds" GRF_SECURITY_IDENTITY=agent-1 -- \
  --participant-id 103 --cmd 1 --claim 0

seed=11
run=("$scenario" --seed $seed --set run.transport=secure --set "run.domain=$domain"
     --security "$work/creds" --bin-dir "$GRF_BUILD_DIR" --quiet --timeout 200)
"$launch" "${run[@]}" --only world,monitor --out "$work/out" --trajectory >"$work/world-side.out" 2>&1 &
world_side=$!
# The world's endpoints exist from its start: the observer matches them, the impostor's commands
# reach the world's reader, the rogue meets the world and fails to authenticate.
wait_until 60 said observer matched || fail "the observer never matched the world's writers"
wait_until 60 said impostor "cmd matched" || fail "the impostor's command writer never matched the world's reader"
wait_until 60 said rogue unauthorized || fail "the rogue participant was never refused authentication"
"$launch" "${run[@]}" --only agents --out "$work/agents" >"$work/agent-side.out" 2>&1 &
agent_side=$!
rc=0
wait "$world_side" || rc=$?
world_side=
[ $rc -eq 0 ] || { tail -n 20 "$work/world-side.out" >&2; fail "the world side exited $rc"; }
rc=0
wait "$agent_side" || rc=$?
agent_side=
[ $rc -eq 0 ] || { tail -n 20 "$work/agent-side.out" >&2; fail "the agent side exited $rc"; }
stop_probes
for p in plain rogue observer impostor; do note "$p: $(result $p)"; done

for k in pose_samples swarm_samples world_samples writers_matched_ever cmd_readers_matched_ever; do
  [ "$(field plain $k)" = 0 ] || fail "the participant without credentials got $k = $(field plain $k)"
  [ "$(field rogue $k)" = 0 ] || fail "the other CA's participant got $k = $(field rogue $k)"
done
[ "$(field plain commands_written)" -gt 0 ] || fail "the participant without credentials wrote no command"
[ "$(field rogue authorized)" = 0 ] || fail "the other CA's participant authenticated $(field rogue authorized) participant(s)"
[ "$(field observer swarm_samples)" -gt 0 ] || fail "the observer read no grf/swarm: the negative results prove nothing"
[ "$(field observer world_samples)" -gt 0 ] || fail "the observer read no grf/world sample"
[ "$(field impostor cmd_readers_matched_ever)" -gt 0 ] || fail "the impostor's writer matched nothing"
# (The world's own listener is not asserted on: in one run of several it heard nothing of the
# refusal, which seems to depend on which side starts the handshake, i.e. on the GUIDs; not
# confirmed in Fast DDS's sources. The rogue's own report above came in every run.)
grep -Eq 'commands: .*foreign-writer [1-9]' "$work/out/logs/world.log" ||
  fail "the world did not drop the impostor's commands as foreign-writer: $(grep 'commands:' "$work/out/logs/world.log")"
note "world: $(grep -o 'commands: .*' "$work/out/logs/world.log" | head -n 1)"

"$sim" "$scenario" --seed $seed --out "$work/sim" --trajectory --quiet >/dev/null
cmp "$work/sim/trajectory.csv" "$work/out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
note "trajectory equals grf-sim's byte for byte"

# Least privilege at endpoint creation (the local access-control check of Fast DDS).
try_write() {  # IDENTITY TOPIC PARTITION EXPECTED(created|refused)
  local out rc=0
  # Fast DDS prints its own errors on stdout too, from its logging thread: the probe flushes
  # that log before its verdict, "created" or "refused: ..." (found even inside another line).
  GRF_SECURITY_DIR="$work/creds" GRF_SECURITY_IDENTITY=$1 "$probe" "${common[@]}" --set run.transport=secure \
    try-write --topic "$2" ${3:+--partition "$3"} >"$work/try-write.out" 2>/dev/null || rc=$?
  out=$(grep -oE '(^created$|refused: .*)' "$work/try-write.out" | tail -n 1)
  case $4 in
    created) [ $rc -eq 0 ] && [ "$out" = created ] || fail "$1 could not create a writer on $2 ${3:+in $3}: $out" ;;
    refused) [ $rc -eq 1 ] && [[ $out == refused:* ]] || fail "$1 was let create a writer on $2 ${3:+in $3} (rc $rc: $out)" ;;
  esac
  note "$1 writer on $2${3:+ in $3}: $4"
}
try_write agent-0 grf/pose grf.robots.0 refused
try_write agent-0 grf/world "" refused
try_write agent-0 grf/cmd grf.robot.1 refused
try_write agent-0 grf/cmd "" refused
try_write agent-0 grf/cmd grf.robot.0 created
try_write observer grf/cmd grf.robot.0 refused
try_write operator grf/control "" created
try_write monitor grf/control "" refused
try_write world grf/world "" created
note "ok"
