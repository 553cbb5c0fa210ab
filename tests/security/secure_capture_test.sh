#!/usr/bin/env bash
# What a secure run puts on the wire, and that outsiders change nothing. In a network namespace of
# its own (only lo, multicast routed to it), tcpdump captures every UDP datagram of two lock-step
# runs of 6 agents (neighbours from sensing), each with a run id made of a fresh random token:
#   1. run.transport udp (the control): the capture holds the run id in plain text (grf/world
#      carries it), so the search below can find it;
#   2. run.transport secure (credentials from security/grf-security): the capture holds RTPS
#      messages but neither the run id nor its token. Meanwhile a participant without
#      credentials (run.transport star, calling the world as a tool would) writes robot 0's
#      commands, and agent 1's identity writes commands claiming
#      robot 0; the trajectory must still equal grf-sim's byte for byte.
# Needs root, ip netns and tcpdump: otherwise exits 77 (ctest SKIP_RETURN_CODE). The namespace is
# removed on exit, whatever happens.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
domain=${GRF_TEST_DOMAIN:-113}
work=${GRF_TEST_WORK:-/tmp/grf-security-tests}/capture
# shellcheck source=../launch/lib.sh
source "$GRF_SOURCE_DIR/tests/launch/lib.sh"
skip() {
  echo "SKIP: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root (network namespaces)"
command -v ip >/dev/null || skip "no ip command (iproute2)"
command -v tcpdump >/dev/null || skip "no tcpdump"
launch_test_init
probe=$GRF_BUILD_DIR/tests/system/grf-probe
[ -x "$probe" ] || fail "$probe is not built"
"$GRF_SOURCE_DIR/security/grf-security" "$work/creds" --robots 6 --domains "$domain" >/dev/null

ns=grf-cap-$$
dump_pid=
probe_pids=()
cleanup_all() {
  local rc=$?
  set +e
  for p in "${probe_pids[@]}" $dump_pid; do kill -KILL "$p" 2>/dev/null; done
  if [ -s "$work/out/launch.json" ]; then
    for p in $(group_pids "$(launch_json "$work/out" process_group)"); do kill -KILL "$p" 2>/dev/null; done
  fi
  ip netns del "$ns" 2>/dev/null
  remove_leftover_shm
  [ "$rc" -eq 0 ] && rm -rf "$work"
  exit "$rc"
}
trap cleanup_all EXIT
ip netns add "$ns" 2>/dev/null || skip "cannot create a network namespace here"
ip -n "$ns" link set lo up
ip -n "$ns" link set lo multicast on
ip -n "$ns" route add 224.0.0.0/4 dev lo
in_ns() { ip netns exec "$ns" "$@"; }

# capture_run NAME TRANSPORT RUN_ID [grf-launch options...]: the run's datagrams in $work/NAME.pcap.
capture_run() {
  local name=$1 transport=$2 run_id=$3
  shift 3
  # Not through in_ns (a function: `&` would fork a subshell, and the signal would stop that).
  ip netns exec "$ns" tcpdump -i lo -U -Z root -w "$work/$name.pcap" udp >"$work/$name.tcpdump" 2>&1 &
  dump_pid=$!
  wait_until 10 grep -q 'listening on' "$work/$name.tcpdump" || fail "tcpdump did not start: $(cat "$work/$name.tcpdump")"
  local rc=0
  in_ns "$launch" "$scenario" --seed 13 --set "run.transport=$transport" --set "run.domain=$domain" --run-id "$run_id" \
    --bin-dir "$GRF_BUILD_DIR" --quiet --timeout 200 --out "$work/out" --trajectory "$@" >"$work/$name.out" 2>&1 || rc=$?
  kill -INT "$dump_pid"
  wait "$dump_pid" || true
  dump_pid=
  [ $rc -eq 0 ] || { tail -n 20 "$work/$name.out" >&2; fail "the $transport run exited $rc"; }
}
# occurrences FILE TEXT: how many times TEXT's bytes occur in FILE.
occurrences() { python3 -c 'import sys; print(open(sys.argv[1], "rb").read().count(sys.argv[2].encode()))' "$1" "$2"; }

plain_token=$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')
capture_run plain udp "grf-capture-$plain_token"
n=$(occurrences "$work/plain.pcap" "$plain_token")
[ "$n" -gt 0 ] || fail "the control failed: the plain run's capture does not hold its run id"
note "udp run: its run id's token occurs $n times in the capture (the search works)"
"$sim" "$scenario" --seed 13 --out "$work/sim" --trajectory --quiet >/dev/null
cmp "$work/sim/trajectory.csv" "$work/out/trajectory.csv" || fail "the udp run's trajectory.csv differs from grf-sim's"
rm -rf "$work/out"

# The outsiders of the secure run, in the namespace too.
start_probe() {  # NAME TRANSPORT [ENV=VALUE...] -- EAVESDROP-ARGS...
  local name=$1 transport=$2
  shift 2
  local envs=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done
  shift
  ip netns exec "$ns" env "${envs[@]}" "$probe" --set "run.domain=$domain" --timeout-s 300 --set "run.transport=$transport" \
    eavesdrop "$@" >"$work/$name.probe" 2>"$work/$name.err" &
  probe_pids+=($!)
  wait_until 30 grep -qsx listening "$work/$name.probe" || { cat "$work/$name.err" >&2; fail "probe $name did not start"; }
}
start_probe plain star -- --participant-id 100 --cmd 0
start_probe impostor secure "GRF_SECURITY_DIR=$work/creds" GRF_SECURITY_IDENTITY=agent-1 -- \
  --participant-id 103 --cmd 1 --claim 0
secret_token=$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')
secret_id="grf-capture-$secret_token"
capture_run secure secure "$secret_id" --security "$work/creds"
for p in "${probe_pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
for p in "${probe_pids[@]}"; do wait "$p" || true; done
probe_pids=()
note "plain outsider: $(tail -n 1 "$work/plain.probe")"
note "impostor: $(tail -n 1 "$work/impostor.probe")"
grep -q "$secret_id" "$work/out/logs/world.log" || fail "the secure run did not take the run id $secret_id"
rtps=$(occurrences "$work/secure.pcap" RTPS)
[ "$rtps" -gt 1000 ] || fail "the secure capture holds only $rtps RTPS messages: it did not capture the run"
for text in "$secret_id" "$secret_token"; do
  n=$(occurrences "$work/secure.pcap" "$text")
  [ "$n" = 0 ] || fail "the secure run's capture holds '$text' in plain text $n times"
done
note "secure run: $rtps RTPS messages captured, none holds the run id or its token"
python3 - "$work/plain.probe" "$work/impostor.probe" <<'EOF' || fail "the outsiders did not do what this test needs"
import json, sys
plain = json.loads(open(sys.argv[1]).read().split("\n")[-2])
impostor = json.loads(open(sys.argv[2]).read().split("\n")[-2])
assert plain["commands_written"] > 0 and plain["cmd_readers_matched_ever"] == 0, plain
assert impostor["commands_written"] > 0 and impostor["cmd_readers_matched_ever"] > 0, impostor
EOF
cmp "$work/sim/trajectory.csv" "$work/out/trajectory.csv" ||
  fail "the secure run's trajectory.csv differs from grf-sim's (the outsiders' commands changed it?)"
note "the secure run's trajectory equals grf-sim's byte for byte; world: $(grep -o 'commands: [^;]*' "$work/out/logs/world.log")"
note "ok"
