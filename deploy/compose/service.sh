#!/usr/bin/env bash
# How every service of docker-compose.yml runs its program, inside the container:
#
#   service.sh world|monitor|agent PROGRAM [ARGS...]
#
# `docker-compose up --abort-on-container-exit --exit-code-from world` stops every container
# (SIGINT, their stop_signal) as soon as the first one exits. At the end of a run the world and the
# monitor leave and the agents after them, each process in its own time: whichever container
# exited first would have the others stopped while still leaving (the world would exit 130 instead
# of 0, the monitor would mark its outputs interrupted). So no container ends a run that went well
# before every program of the run has ended: the program runs with the container's stop signals
# passed on to it; when it ends, this script marks it in the volume the services share
# (GRF_SYNC_DIR: world.done, monitor.done, agent-<GRF_ROBOT_ID>.done) and, if it exited 0, waits
# until the world, the monitor and GRF_AGENTS agents have all ended, then exits with the
# program's exit code. Any other exit code ends the container at once, as a failure should. A stop
# signal during the wait ends it at once (the program is done already); GRF_LEAVE_WAIT_S (default
# 30) bounds it when a program never ends (killed). The world clears the marks when it starts.
# Without the shared directory (the image run on its own) the program just runs.
# Environment: GRF_SYNC_DIR (default /sync), GRF_AGENTS (default 0: wait for the world and the
# monitor only), GRF_ROBOT_ID (an agent's mark), GRF_LEAVE_WAIT_S.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 world|monitor|agent PROGRAM [ARGS...]" >&2; exit 2; }
role=$1
shift
case $role in
  world | monitor | agent) ;;
  *) echo "$0: unknown role '$role' (world, monitor or agent)" >&2; exit 2 ;;
esac
sync=${GRF_SYNC_DIR:-/sync}
[ -d "$sync" ] || exec "$@"
agents=${GRF_AGENTS:-0}
case $agents in '' | *[!0-9]*) echo "$0: GRF_AGENTS must be a count, got '$agents'" >&2; exit 2 ;; esac
if [ "$role" = agent ]; then mark=$sync/agent-${GRF_ROBOT_ID:-$(hostname)}.done; else mark=$sync/$role.done; fi
if [ "$role" = world ]; then rm -f "$sync"/*.done; fi

# The program in the background, so that this shell can pass the stop signals on (a background
# program in a shell without job control starts with SIGINT ignored; the grf programs install
# their own handlers). A signal that comes before the program has started is passed on after.
child=""
pending=""
# shellcheck disable=SC2317  # called from the traps
pass_on() { if [ -n "$child" ]; then kill -s "$1" "$child" 2>/dev/null || true; else pending=$1; fi; }
trap 'pass_on INT' INT
trap 'pass_on TERM' TERM
"$@" &
child=$!
[ -z "$pending" ] || kill -s "$pending" "$child" 2>/dev/null || true
# wait returns early when a trapped signal arrives; the last wait gives the program's status.
while kill -0 "$child" 2>/dev/null; do wait "$child" || true; done
rc=0
wait "$child" || rc=$?

echo "$rc" >"$mark"
# A program that failed or was stopped ends its container at once (compose then stops the others).
[ "$rc" -eq 0 ] || exit "$rc"
all_ended() {
  [ -e "$sync/world.done" ] && [ -e "$sync/monitor.done" ] || return 1
  local marks=("$sync"/agent-*.done)
  [ -e "${marks[0]}" ] || marks=()
  [ ${#marks[@]} -ge "$agents" ]
}
stop=0
trap 'stop=1' INT TERM
limit=$((SECONDS + ${GRF_LEAVE_WAIT_S:-30}))
until all_ended; do
  [ $stop = 0 ] || break
  if [ $SECONDS -ge $limit ]; then
    echo "service.sh: $role: not every program of the run ended within ${GRF_LEAVE_WAIT_S:-30} s; leaving anyway" >&2
    break
  fi
  sleep 0.1
done
exit "$rc"
