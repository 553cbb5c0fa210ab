# Helpers of the grf-launch system tests (sourced). A test sets `work` (its scratch folder) and
# `domain` (its own DDS domain), calls launch_test_init, and on exit everything it started is
# stopped and any shared-memory file its processes left is removed, even when it fails.

fail() {
  echo "FAIL: $*" >&2
  # Keep the failed run's files: a rerun (deploy/test.sh retries multi-process tests) starts by
  # deleting $work, and a failure seen once must stay diagnosable.
  if [ -n "${work:-}" ] && [ -d "$work" ]; then
    local keep
    keep="$work.failed-$(date +%Y%m%dT%H%M%S)"
    cp -a "$work" "$keep" 2>/dev/null && echo "FAIL: this run's files are kept in $keep" >&2
  fi
  exit 1
}
note() { echo "-- $*"; }

# wait_until SECONDS COMMAND...: polls COMMAND every 0.1 s; false if it never succeeds.
wait_until() {
  local limit=$1 start=$SECONDS
  shift
  while ! "$@"; do
    ((SECONDS - start < limit)) || return 1
    sleep 0.1
  done
}

# Live (not zombie) processes of a process group.
group_pids() {
  ps -e -o pid=,pgid=,stat= | awk -v g="$1" '$2 == g && $3 !~ /^Z/ {print $1}'
}
# Those of a list of pids that still live (not zombies).
live_pids() {
  local p st
  for p in "$@"; do
    st=$(awk '{print $3}' "/proc/$p/stat" 2>/dev/null) || continue
    [ "$st" != Z ] && echo "$p"
  done
  return 0
}
# A top-level value of OUT/launch.json.
launch_json() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1/launch.json" "$2"; }
# The pid of the run's process NAME ("world", "agent-4") from OUT/launch.json.
child_pid() {
  python3 -c 'import json, sys
for c in json.load(open(sys.argv[1]))["children"]:
    if c["name"] == sys.argv[2]: print(c["pid"])' "$1/launch.json" "$2"
}
children_of() { ps -o pid= --ppid "$1" | tr -d ' '; }

# The Fast DDS shared-memory files a set of processes has open or mapped (segments, lock files,
# port files, mutexes), appended to $work/shm-files: the files this run must not leave behind.
record_shm() {
  local p
  for p in "$@"; do
    { ls -l "/proc/$p/fd" 2>/dev/null | grep -o '/dev/shm/[^ ]*fastrtps[^ ]*' || true
      grep -o '/dev/shm/[^ ]*fastrtps[^ ]*' "/proc/$p/maps" 2>/dev/null || true; } >>"$work/shm-files"
  done
  sort -u -o "$work/shm-files" "$work/shm-files"
}
# Port files of this test's domain (7400 + 250 * domain ...), which only this test uses.
domain_port_files() {
  local first=$((7400 + 250 * domain)) last=$((7400 + 250 * domain + 249)) f n
  for f in /dev/shm/fastrtps_port* /dev/shm/sem.fastrtps_port*; do
    [ -e "$f" ] || continue
    n=${f##*fastrtps_port}
    n=${n%%_*}
    [[ $n =~ ^[0-9]+$ ]] && ((n >= first && n <= last)) && echo "$f"
  done
  return 0
}
# Shared-memory files of this run still present (recorded ones, and this domain's new ports).
leftover_shm() {
  local f
  if [ -s "$work/shm-files" ]; then
    while read -r f; do [ -e "$f" ] && echo "$f"; done <"$work/shm-files"
  fi
  domain_port_files | grep -vxF -f "$work/shm-before" || true
}
# Removes the leftovers nobody holds (a lock file held by a live process is kept, with its unit).
remove_leftover_shm() {
  local f base
  for f in $(leftover_shm); do
    base=${f%_el}
    base=${base%_sl}
    if [ -e "${base}_el" ] && ! flock -n -x "${base}_el" true; then continue; fi
    rm -f "$f"
  done
}

# Checks no process of the run lives: by process group and by the recorded pids.
check_no_run_processes() {
  local left
  left=$( (group_pids "$pgid"; live_pids $run_pids) | sort -u | tr '\n' ' ')
  [ -z "$left" ] || { ps -o pid,ppid,pgid,stat,etime,cmd -p "${left// /,}" >&2 || true; fail "processes of the run left: $left"; }
}
check_no_shm_left() {
  local left
  left=$(leftover_shm | tr '\n' ' ')
  [ -z "$left" ] || fail "shared-memory files left: $left"
}

# CSV sanity: every line has the header's number of fields and the file ends with a newline.
check_csv() {
  local f=$1
  [ -s "$f" ] || fail "$f missing or empty"
  [ -z "$(tail -c 1 "$f")" ] || fail "$f ends in the middle of a line"
  awk -F, 'NR == 1 {n = NF; next} NF != n {print FILENAME ":" NR ": " NF " fields, header has " n; bad = 1; exit}
           END {exit bad}' "$f" || fail "$f is malformed"
}
check_json() {
  python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$1" || fail "$1 is not valid JSON"
}
rows() { [ -f "$1" ] && echo $(($(wc -l <"$1") - 1)) || echo 0; }
# rows_at_least FILE N: FILE (a CSV with a header) has N data rows or more.
rows_at_least() { [ "$(rows "$1")" -ge "$2" ]; }
# no_run_processes_left: true once no process of the run lives.
no_run_processes_left() { [ -z "$( (group_pids "$pgid"; live_pids $run_pids) | tr -d '\n')" ]; }
no_shm_left() { [ -z "$(leftover_shm)" ]; }

# Starts grf-launch in the background with the given arguments (stdout+stderr in $work/launch.out,
# outputs in $out) and waits for its children: sets launcher_pid, pgid, run_pids.
start_launcher() {
  "$launch" "$@" >"$work/launch.out" 2>&1 &
  launcher_pid=$!
  # launch.json is written once every child is started (and rewritten at the end).
  wait_until 20 test -s "$out/launch.json" || { cat "$work/launch.out" >&2; fail "grf-launch did not start its processes"; }
  pgid=$(launch_json "$out" process_group)
  run_pids=$(children_of "$launcher_pid" | tr '\n' ' ')
  note "grf-launch pid $launcher_pid, process group $pgid, children: $run_pids"
}

launch_test_cleanup() {
  local rc=$?
  set +e
  if [ -n "${launcher_pid:-}" ] && kill -0 "$launcher_pid" 2>/dev/null; then
    kill -KILL "$launcher_pid" 2>/dev/null
  fi
  local left
  left=$( ([ -n "${pgid:-}" ] && group_pids "$pgid"; live_pids ${run_pids:-}) | sort -u)
  # shellcheck disable=SC2086
  [ -n "$left" ] && kill -KILL $left 2>/dev/null && sleep 0.5
  remove_leftover_shm
  if [ "$rc" -ne 0 ] && [ -f "$work/launch.out" ]; then
    echo "---- grf-launch output" >&2
    tail -n 30 "$work/launch.out" >&2
    echo "---- (logs kept in $work)" >&2
  elif [ "$rc" -eq 0 ]; then
    rm -rf "$work"
  fi
  exit "$rc"
}

launch_test_init() {
  : "${GRF_BUILD_DIR:?}" "${GRF_SOURCE_DIR:?}"
  launch=$GRF_BUILD_DIR/launcher/grf-launch
  sim=$GRF_BUILD_DIR/sim/grf-sim
  scenario=$GRF_SOURCE_DIR/tests/launch/launch-2x3.yaml
  local b
  for b in "$launch" "$sim" "$GRF_BUILD_DIR/world/grf-world" "$GRF_BUILD_DIR/agent/grf-agent" \
    "$GRF_BUILD_DIR/monitor/grf-monitor"; do
    [ -x "$b" ] || fail "$b is not built"
  done
  rm -rf "$work"
  mkdir -p "$work"
  : >"$work/shm-files"
  ls -d /dev/shm/*fastrtps* 2>/dev/null >"$work/shm-before" || true
  launcher_pid=
  pgid=
  run_pids=
  trap launch_test_cleanup EXIT
}
