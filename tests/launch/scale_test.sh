#!/usr/bin/env bash
# The distributed runtime at the paper's swarm sizes and on lossy links (issue 8). Each mode runs
# whole lock-step runs through grf-launch and requires trajectory.csv and metrics.csv to equal
# grf-sim's byte for byte:
#   swarm   150 agent processes on this host (segregation-15x10, 300 steps, the default
#           transport), and the time until every agent was present, printed (not asserted).
#   loss    the default scenario (18 agents) over UDP inside a network namespace whose input
#           hook drops 5 %, then 30 % of UDP datagrams at random (nftables): still identical.
#   hosts   four network namespaces on one bridge, each a "host" with its own address, world,
#           monitor and 38 agents on the first, 37 or 38 agents on each of the others (grf-launch
#           --only / --agents), 150 agents over UDP, 10 % loss on the last host's input.
# loss and hosts need root, `ip netns` and nft: otherwise exit 77 (ctest SKIP_RETURN_CODE). The
# namespaces (and their links) are removed on exit, whatever happens.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
mode=${1:?usage: scale_test.sh swarm|loss|hosts}
domain=${GRF_TEST_DOMAIN:-100}
work=${GRF_TEST_WORK:-/tmp/grf-launch-tests}/scale-$mode
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

skip() {
  echo "SKIP: $*"
  exit 77
}
needs_netns() {
  [ "$(id -u)" -eq 0 ] || skip "needs root (network namespaces)"
  command -v ip >/dev/null || skip "no ip command (iproute2)"
  command -v nft >/dev/null || skip "no nft command (nftables; deploy/setup.sh installs it)"
  ip netns list >/dev/null 2>&1 || skip "ip netns is not available"
}

launch_test_init
namespaces=()
side_pids=()
side_groups=()
cleanup_netns() {
  local rc=$? p ns
  set +e
  for p in "${side_pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  for p in $( (for g in "${side_groups[@]}"; do group_pids "$g"; done) | sort -u); do kill -KILL "$p" 2>/dev/null; done
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2>/dev/null; done
  (exit "$rc")
  launch_test_cleanup
}
trap cleanup_netns EXIT

# drop_rule NS PERCENT: random drop of that share of the UDP datagrams NS receives.
drop_rule() {
  ip netns exec "$1" nft flush ruleset
  ip netns exec "$1" nft add table inet grf_loss
  ip netns exec "$1" nft 'add chain inet grf_loss in { type filter hook input priority 0; }'
  ((${2} > 0)) && ip netns exec "$1" nft "add rule inet grf_loss in meta l4proto udp numgen random mod 100 < $2 drop"
  return 0
}

# same_as_sim DIR SCENARIO SEED STEPS
same_as_sim() {
  "$sim" "$2" --seed "$3" --steps "$4" --out "$work/sim" --trajectory --quiet >/dev/null
  cmp "$work/sim/trajectory.csv" "$1/trajectory.csv" || fail "trajectory.csv of $1 differs from grf-sim's"
  cmp "$work/sim/metrics.csv" "$1/metrics.csv" || fail "metrics.csv of $1 differs from grf-sim's"
}

world_report() { grep -h -o 'steps (lock-step).*\|re-sent samples.*' "$1/logs/world.log" | tr '\n' ' '; echo; }

case $mode in
swarm)
  scenario=$GRF_SOURCE_DIR/deploy/scenarios/segregation-15x10.yaml
  out=$work/out
  "$launch" "$scenario" --seed 777 --steps 300 --set "run.domain=$domain" --bin-dir "$GRF_BUILD_DIR" --out "$out" \
    --trajectory --quiet --timeout 400 >"$work/launch.out" 2>&1 || { tail -20 "$work/launch.out"; fail "grf-launch failed"; }
  python3 - "$out/launch.json" <<'EOF'
import json, sys
l = json.load(open(sys.argv[1]))
assert l["robots"] == 150 and l["agents_here"] == 150 and l["exit_code"] == 0, l
print("-- %d agents over '%s', all present after %.2f s" % (l["agents_here"], l["transport"], l["discovery_s"]))
EOF
  note "world: $(world_report "$out")"
  same_as_sim "$out" "$scenario" 777 300
  ;;
loss)
  needs_netns
  scenario=$GRF_SOURCE_DIR/deploy/scenarios/default.yaml
  ns=grf-loss-$$
  ip netns add "$ns" 2>/dev/null || skip "cannot create a network namespace here"
  namespaces+=("$ns")
  ip -n "$ns" link set lo up
  for percent in 5 30; do
    drop_rule "$ns" "$percent"
    out=$work/loss-$percent
    ip netns exec "$ns" "$launch" "$scenario" --seed 5 --steps 300 --set run.transport=star \
      --set "run.domain=$domain" --bin-dir "$GRF_BUILD_DIR" --out "$out" --trajectory --quiet --timeout 400 \
      >"$work/launch-$percent.out" 2>&1 || { tail -20 "$work/launch-$percent.out"; fail "the run at $percent % loss failed"; }
    note "$percent % loss: $(world_report "$out")"
    grep -q "timeouts 0," "$out/logs/world.log" || fail "a robot was stopped at $percent % loss (a lost sample is not a dead agent)"
    same_as_sim "$out" "$scenario" 5 300
    note "$percent % loss: identical to grf-sim"
  done
  ;;
hosts)
  needs_netns
  scenario=$GRF_SOURCE_DIR/deploy/scenarios/segregation-15x10.yaml
  sw=grf-sw-$$
  ip netns add "$sw" 2>/dev/null || skip "cannot create a network namespace here"
  namespaces+=("$sw")
  ip -n "$sw" link add br0 type bridge
  ip -n "$sw" link set br0 up
  for h in 0 1 2 3; do
    ns=grf-h$h-$$
    ip netns add "$ns"
    namespaces+=("$ns")
    ip link add "grfh$h-$$" netns "$ns" type veth peer name "p$h" netns "$sw"
    ip -n "$ns" addr add "10.232.0.$((h + 1))/24" dev "grfh$h-$$"
    ip -n "$ns" link set lo up
    ip -n "$ns" link set "grfh$h-$$" up
    ip -n "$sw" link set "p$h" master br0
    ip -n "$sw" link set "p$h" up
  done
  link_up() { ip -n "$1" link show dev "$2" | grep -q 'state UP'; }
  for h in 0 1 2 3; do wait_until 5 link_up "grf-h$h-$$" "grfh$h-$$" || fail "host $h's link did not come up"; done
  sleep 1  # a participant created right after the link comes up may never discover anything (notes)
  drop_rule "grf-h3-$$" 10
  # The world's host address: agents announce themselves there (run.transport star).
  export GRF_WORLD_HOST=10.232.0.1
  common=(--seed 777 --steps 300 --set "run.domain=$domain" --bin-dir "$GRF_BUILD_DIR" --quiet --timeout 500)
  ranges=("0-37" "38-75" "76-112" "113-149")
  ip netns exec "grf-h0-$$" "$launch" "$scenario" "${common[@]}" --only world,monitor,agents --agents "${ranges[0]}" \
    --out "$work/h0" --trajectory >"$work/h0.out" 2>&1 &
  side_pids+=($!)
  for h in 1 2 3; do
    ip netns exec "grf-h$h-$$" "$launch" "$scenario" "${common[@]}" --only agents --agents "${ranges[$h]}" \
      --out "$work/h$h" >"$work/h$h.out" 2>&1 &
    side_pids+=($!)
  done
  for h in 0 1 2 3; do
    wait_until 30 test -s "$work/h$h/launch.json" || fail "host $h did not start"
    side_groups+=("$(launch_json "$work/h$h" process_group)")
  done
  for h in 0 1 2 3; do
    rc=0
    wait "${side_pids[$h]}" || rc=$?
    [ $rc -eq 0 ] || { tail -20 "$work/h$h.out"; fail "host $h's grf-launch exited $rc"; }
  done
  side_pids=()
  note "world (host 0): $(world_report "$work/h0")"
  grep -q "timeouts 0," "$work/h0/logs/world.log" || fail "a robot was stopped (10 % loss on host 3 is not a dead agent)"
  same_as_sim "$work/h0" "$scenario" 777 300
  note "150 agents on 4 hosts, 10 % loss on host 3: identical to grf-sim"
  ;;
*) fail "unknown mode $mode" ;;
esac
check_no_shm_left
note "ok"
