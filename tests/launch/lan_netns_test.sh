#!/usr/bin/env bash
# A LAN run across two network namespaces joined by a veth pair (10.231.0.1/24 <-> 10.231.0.2/24):
# grf-world and grf-monitor in one (grf-launch --only world,monitor), the six agents in the other
# (grf-launch --only agents), over the UDP profile (run.transport=udp, multicast discovery). The
# lock-step run must complete and its trajectory.csv equal grf-sim's byte for byte.
# Needs root and `ip netns`: otherwise exits 77 (ctest SKIP_RETURN_CODE). The namespaces (and the
# veth pair with them) are removed on exit, whatever happens.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
domain=${GRF_TEST_DOMAIN:-175}
work=${GRF_TEST_WORK:-/tmp/grf-launch-tests}/lan-netns
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

skip() {
  echo "SKIP: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root (network namespaces)"
command -v ip >/dev/null || skip "no ip command (iproute2)"
ip netns list >/dev/null 2>&1 || skip "ip netns is not available"

launch_test_init
ns_a=grf-lan-a-$$
ns_b=grf-lan-b-$$
veth_a=grfla$$
veth_b=grflb$$
veth_a=${veth_a:0:15}
veth_b=${veth_b:0:15}
pid_a=
pid_b=
pg_a=
pg_b=

cleanup() {
  local rc=$?
  set +e
  local p
  for p in $pid_a $pid_b; do kill -KILL "$p" 2>/dev/null; done
  for p in $( (for g in $pg_a $pg_b; do group_pids "$g"; done) | sort -u); do kill -KILL "$p" 2>/dev/null; done
  ip netns del "$ns_a" 2>/dev/null
  ip netns del "$ns_b" 2>/dev/null
  remove_leftover_shm
  if [ "$rc" -ne 0 ]; then
    for f in "$work/world-side.out" "$work/agent-side.out"; do
      [ -f "$f" ] && { echo "---- $f" >&2; tail -n 20 "$f" >&2; }
    done
    echo "---- (logs kept in $work)" >&2
  else
    rm -rf "$work"
  fi
  exit "$rc"
}
trap cleanup EXIT

ip netns add "$ns_a" 2>/dev/null || skip "cannot create a network namespace here"
ip netns add "$ns_b"
ip link add "$veth_a" netns "$ns_a" type veth peer name "$veth_b" netns "$ns_b"
ip -n "$ns_a" addr add 10.231.0.1/24 dev "$veth_a"
ip -n "$ns_b" addr add 10.231.0.2/24 dev "$veth_b"
for ns_dev in "$ns_a:$veth_a" "$ns_b:$veth_b"; do
  ns=${ns_dev%%:*}
  dev=${ns_dev#*:}
  ip -n "$ns" link set lo up
  ip -n "$ns" link set "$dev" up
  # Multicast discovery (239.255.0.1) leaves through the veth.
  ip -n "$ns" route add 224.0.0.0/4 dev "$dev"
done
link_up() { ip -n "$1" link show dev "$2" | grep -q 'state UP'; }
wait_until 5 link_up "$ns_a" "$veth_a" || fail "the veth pair did not come up"
wait_until 5 link_up "$ns_b" "$veth_b" || fail "the veth pair did not come up"
# A participant created right after the link comes up may never discover anything (notes).
sleep 1

seed=7
run=(--seed $seed --set run.transport=udp --set "run.domain=$domain" --bin-dir "$GRF_BUILD_DIR" --quiet --timeout 150)
ip netns exec "$ns_a" "$launch" "$scenario" "${run[@]}" --only world,monitor --out "$work/out" --trajectory \
  >"$work/world-side.out" 2>&1 &
pid_a=$!
ip netns exec "$ns_b" "$launch" "$scenario" "${run[@]}" --only agents --out "$work/agents" \
  >"$work/agent-side.out" 2>&1 &
pid_b=$!
note "world side: grf-launch pid $pid_a in $ns_a; agent side: pid $pid_b in $ns_b"
wait_until 20 test -s "$work/out/launch.json" || fail "the world side did not start"
wait_until 20 test -s "$work/agents/launch.json" || fail "the agent side did not start"
pg_a=$(launch_json "$work/out" process_group)
pg_b=$(launch_json "$work/agents" process_group)

rc_a=0
rc_b=0
wait "$pid_a" || rc_a=$?
wait "$pid_b" || rc_b=$?
pid_a=
pid_b=
note "world side exit $rc_a, agent side exit $rc_b"
[ $rc_a -eq 0 ] || fail "the world side exited $rc_a"
[ $rc_b -eq 0 ] || fail "the agent side exited $rc_b"
python3 - "$work/out/launch.json" <<'EOF' || fail "the world did not see all six agents"
import json, sys
l = json.load(open(sys.argv[1]))
assert l["transport"] == "udp" and l["discovery_s"] is not None, l
print("-- all agents discovered across the veth after %.2f s" % l["discovery_s"])
EOF
for f in metrics.csv summary.json trajectory.csv; do [ -s "$work/out/$f" ] || fail "$f missing"; done
"$sim" "$scenario" --seed $seed --out "$work/sim" --trajectory --quiet >/dev/null
cmp "$work/sim/trajectory.csv" "$work/out/trajectory.csv" || fail "trajectory.csv differs from grf-sim's"
pgid=$pg_a
check_no_run_processes
pgid=$pg_b
check_no_run_processes
check_no_shm_left
note "ok"
