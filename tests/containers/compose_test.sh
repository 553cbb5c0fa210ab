#!/usr/bin/env bash
# containers.compose: deploy/compose really run. The default scenario (3 x 6 robots, lock-step) as
# 20 containers of the grf-swarm image on the compose bridge network, over UDP:
#   docker-compose up --no-build --abort-on-container-exit --exit-code-from world
# must exit 0, every container must exit 0, and the monitor's trajectory.csv must be byte-identical
# to the host build's `grf-sim deploy/scenarios/default.yaml --trajectory`.
#
# The engine: the one that answers, else a dockerd this test starts (root only) and stops at the
# end, by its pid. The images: debian:12 from Debian packages when missing (base-image.sh), then
# grf-swarm:latest (image.sh), rebuilt only when the checkout's sources or the base changed (the
# image's labels), so a rerun costs the compose run alone. Removes what it made: the compose
# project (a name of its own: containers, network, volume: `down -v`), its work directory; the
# images stay, for the next run. One run at a time on a machine (a lock): the images and the
# engine are shared.
# Exit 77 (ctest SKIP_RETURN_CODE) where it cannot run: no docker or compose, no engine and none
# can be started, no base image and none can be made, not a git checkout.
# GRF_COMPOSE_VARIANT=bridge runs docker-compose.bridge.yml instead: the world as the bridge to
# emulated e-pucks (grf-robot-emu in a container of its own), in real time: the run must end well
# and the swarm segregate (the robots container is stopped by compose at the end: 130 is its
# good exit).
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN,
# GRF_COMPOSE_VARIANT (default or bridge); GRF_COMPOSE_TIMEOUT_S bounds the compose run (default 900).
set -euo pipefail
src=${GRF_SOURCE_DIR:?set GRF_SOURCE_DIR to the source tree}
build=${GRF_BUILD_DIR:?set GRF_BUILD_DIR to the host build}
domain=${GRF_TEST_DOMAIN:-180}
compose_dir=$src/deploy/compose
variant=${GRF_COMPOSE_VARIANT:-default}
case $variant in
  default) compose_file=docker-compose.yml scenario=deploy/scenarios/default.yaml ;;
  bridge) compose_file=docker-compose.bridge.yml scenario=deploy/scenarios/epuck-bridge-2x3.yaml ;;
  *) echo "FAIL: GRF_COMPOSE_VARIANT must be default or bridge, got '$variant'" >&2; exit 1 ;;
esac
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
say() { echo "-- $*"; }

command -v docker >/dev/null || skip "no docker client (apt-get install docker.io)"
if command -v docker-compose >/dev/null; then
  compose=(docker-compose)
elif docker compose version >/dev/null 2>&1; then
  compose=(docker compose)
else
  skip "neither docker-compose (v1) nor the docker compose plugin (v2) (apt-get install docker-compose)"
fi
git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1 || skip "$src is not a git checkout (image.sh builds from its tree)"
[ -x "$build/sim/grf-sim" ] || fail "no $build/sim/grf-sim (build the host project first)"

mkdir -p "${GRF_TEST_WORK:-${TMPDIR:-/tmp}}"
work=$(mktemp -d "${GRF_TEST_WORK:-${TMPDIR:-/tmp}}/containers-compose.XXXXXX")
project=grfcompose$$$(od -An -N3 -tx1 /dev/urandom | tr -d ' \n')
dockerd_pid=""
compose_up=0
dc() { "${compose[@]}" -f "$compose_dir/$compose_file" -p "$project" "$@"; }
cleanup() {
  local rc=$? i
  set +e
  if [ $compose_up = 1 ]; then
    if ! dc down -v --remove-orphans --timeout 10 >"$work/down.log" 2>&1; then
      tail -n 10 "$work/down.log" >&2
      echo "WARNING: docker-compose down of project $project failed" >&2
      rc=1
    fi
  fi
  # The monitor wrote the runs as root: a non-root user (in the docker group) removes them through
  # a container.
  if ! rm -rf "$work/runs" 2>/dev/null && [ -d "$work/runs" ]; then
    docker run --rm -v "$work:/work" grf-swarm:latest rm -rf /work/runs >/dev/null 2>&1
  fi
  if [ -n "$dockerd_pid" ]; then
    say "stopping the dockerd this test started (pid $dockerd_pid)"
    kill -TERM "$dockerd_pid" 2>/dev/null
    for ((i = 0; i < 600; i++)); do kill -0 "$dockerd_pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$dockerd_pid" 2>/dev/null; then
      echo "WARNING: dockerd $dockerd_pid still running after 60 s: SIGKILL" >&2
      kill -KILL "$dockerd_pid" 2>/dev/null
    fi
    wait "$dockerd_pid" 2>/dev/null
  fi
  rm -rf "$work"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# One run at a time: two would share (and rebuild under each other) the images and the engine.
exec 9>"/tmp/grf-swarm-containers.lock"
if ! flock -n 9; then
  say "another containers test holds /tmp/grf-swarm-containers.lock: waiting"
  flock 9
fi

# ---- the engine
if docker info >/dev/null 2>&1; then
  say "docker engine: $(docker version -f '{{.Server.Version}}' 2>/dev/null) (already running)"
else
  [ -z "${DOCKER_HOST:-}" ] || [ "$DOCKER_HOST" = unix:///var/run/docker.sock ] ||
    skip "DOCKER_HOST=$DOCKER_HOST does not answer"
  [ "$(id -u)" -eq 0 ] || skip "no docker engine answers, and starting one needs root"
  command -v dockerd >/dev/null || skip "no docker engine answers and there is no dockerd (apt-get install docker.io)"
  say "no docker engine answers: starting dockerd --storage-driver=overlay2"
  dockerd --storage-driver=overlay2 >"$work/dockerd.log" 2>&1 9>&- &  # not holding the lock
  dockerd_pid=$!
  t0=$SECONDS
  until docker info >/dev/null 2>&1; do
    if ! kill -0 "$dockerd_pid" 2>/dev/null; then
      wait "$dockerd_pid" 2>/dev/null || true
      dockerd_pid=""
      tail -n 15 "$work/dockerd.log"
      skip "dockerd could not start here (its log above)"
    fi
    [ $((SECONDS - t0)) -lt 120 ] || { tail -n 15 "$work/dockerd.log"; skip "dockerd did not answer within 120 s"; }
    sleep 0.2
  done
  say "dockerd $(docker version -f '{{.Server.Version}}') (pid $dockerd_pid) answers after $((SECONDS - t0)) s"
fi

# ---- the images: debian:12 (base-image.sh, called by image.sh) and grf-swarm:latest
t0=$SECONDS
rc=0
GRF_IMAGE=grf-swarm:latest GRF_IMAGE_LOG=$work/image-build.log "$compose_dir/image.sh" || rc=$?
[ $rc = 2 ] && skip "the images cannot be made here (above)"
[ $rc = 0 ] || fail "image.sh failed (above)"
images_s=$((SECONDS - t0))

# ---- the run
mkdir -p "$work/runs"
export GRF_RUNS=$work/runs GRF_DOMAIN=$domain
say "$(dc version --short 2>/dev/null || dc version | head -1): project $project, domain $domain, runs in $GRF_RUNS"
compose_up=1
t0=$SECONDS
rc=0
timeout -k 30 "${GRF_COMPOSE_TIMEOUT_S:-900}" "${compose[@]}" -f "$compose_dir/$compose_file" -p "$project" \
  up --no-build --no-color --abort-on-container-exit --exit-code-from world >"$work/up.log" 2>&1 || rc=$?
run_s=$((SECONDS - t0))
# The world's run line and the monitor's summary (v1 prefixes world_1, v2 world-1).
grep -E '^(world[-_]1 +\|.*\] info: run |monitor[-_]1 +\|.*\] info: summary: )' "$work/up.log" | cut -c1-200 || true
if [ $rc != 0 ]; then
  tail -n 40 "$work/up.log"
  [ $rc = 124 ] && fail "docker-compose up did not end within ${GRF_COMPOSE_TIMEOUT_S:-900} s"
  fail "docker-compose up exited $rc (the world's exit code; the last lines of the containers' logs above)"
fi
say "docker-compose up: exit 0 in $run_s s"

# Every container ended by itself with 0 (service.sh: none was stopped while still leaving).
bad=0
n=0
for id in $(dc ps -a -q); do
  read -r name code <<<"$(docker inspect -f '{{.Name}} {{.State.ExitCode}}' "$id")"
  n=$((n + 1))
  if [ "$variant" = bridge ] && [[ $name == *robots* ]] && [ "$code" = 130 ]; then
    continue  # the emulated robots run until compose stops them
  fi
  if [ "$code" != 0 ]; then
    echo "container ${name#/} exited $code"
    bad=1
  fi
done
services=$(dc config --services | wc -l)
[ "$n" = "$services" ] || fail "expected a container per service ($services), found $n"
[ $bad = 0 ] || { tail -n 40 "$work/up.log"; fail "a container exited non-zero (above)"; }
say "all $n containers ended well"

if [ "$variant" = bridge ]; then
  grep -q '"interrupted": *false' "$work/runs/summary.json" ||
    fail "the monitor's summary.json does not say interrupted: false: $(tr -d '\n' <"$work/runs/summary.json" | cut -c1-400)"
  python3 - "$work/runs" <<'PY' || fail "the emulated swarm did not segregate through the bridge (above)"
import csv, json, sys
runs = sys.argv[1]
s = json.load(open(f"{runs}/summary.json"))
rows = list(csv.DictReader(open(f"{runs}/metrics.csv")))
b = json.load(open(f"{runs}/world.json"))["bridge"]
print(f"-- clusters {rows[0]['clusters']} at step 0, first at the groups at step {s['first_step_at_groups']}, "
      f"{rows[-1]['clusters']} at the end; poses accepted {b['poses_accepted']}, commands sent {b['commands_sent']}, "
      f"pose to command {1e3 * b['pose_to_command']['mean_s']:.1f} ms mean")
ok = int(rows[0]["clusters"]) > 2 and s["first_step_at_groups"] is not None and int(rows[-1]["clusters"]) == 2
ok = ok and b["poses_accepted"] > 0 and b["poses_rejected"] == 0
sys.exit(0 if ok else 1)
PY
  say "times: images $images_s s, compose run $run_s s"
  say "ok"
  exit 0
fi

# ---- the outputs against the host's grf-sim
traj=$work/runs/trajectory.csv
[ -s "$traj" ] || fail "no trajectory.csv in the runs directory (the monitor's outputs: $(cd "$work/runs" && echo *))"
grep -q '"interrupted": *false' "$work/runs/summary.json" ||
  fail "the monitor's summary.json does not say interrupted: false: $(tr -d '\n' <"$work/runs/summary.json" | cut -c1-400)"
(cd "$src" && "$build/sim/grf-sim" "$scenario" --trajectory --out "$work/sim" --quiet >"$work/sim.out" 2>&1) ||
  { cat "$work/sim.out"; fail "grf-sim $scenario failed"; }
if ! cmp "$traj" "$work/sim/trajectory.csv"; then
  diff "$traj" "$work/sim/trajectory.csv" | head -n 6
  fail "the compose run's trajectory.csv differs from grf-sim's ($(wc -l <"$traj") and $(wc -l <"$work/sim/trajectory.csv") lines)"
fi
say "trajectory.csv: $(wc -l <"$traj") lines, byte-identical to grf-sim $scenario --trajectory"
say "times: images $images_s s, compose run $run_s s"
say "ok"
