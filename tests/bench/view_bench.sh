#!/usr/bin/env bash
# What watching costs (issue 11): lock-step steps/s and the CPU of the whole run (world, monitor
# and 18 agents: deploy/scenarios/default.yaml, 3000 steps) with the live view off, on with no
# viewer, with 1 and with 10 viewers reading /events, and with 1 slow viewer that reads nothing
# (a socket with a 4 KiB receive buffer, never read). Every configuration runs REPS times,
# interleaved, in this one session; ratios are against the view off.
# Usage: tests/bench/view_bench.sh [BUILD_DIR]   (default build). Env: REPS (default 3), STEPS
# (default 3000), DOMAIN (default 110), PORT (default 18130). Writes BUILD_DIR/view_bench.txt.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
reps=${REPS:-3}
steps=${STEPS:-3000}
domain=${DOMAIN:-110}
port=${PORT:-18130}
work=$build/view_bench_work
rm -rf "$work"
mkdir -p "$work"
report=$build/view_bench.txt
export GRF_FASTDDS_PROFILES=${GRF_FASTDDS_PROFILES:-$root/deploy/fastdds}
viewers=()
cleanup() {
  for p in "${viewers[@]}"; do kill "$p" 2>/dev/null || true; done
  viewers=()
}
trap cleanup EXIT

# A viewer that asks for the stream and never reads a byte of it.
slow_viewer() {
  /usr/bin/python3 - "$port" <<'PY' &
import socket, sys, time
while True:
    try:
        s = socket.socket()
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        s.connect(("127.0.0.1", int(sys.argv[1])))
        break
    except OSError:
        time.sleep(0.02)
s.sendall(b"GET /events HTTP/1.1\r\nHost: bench\r\n\r\n")
time.sleep(3600)
PY
  viewers+=($!)
}

reading_viewer() {
  curl -sN --retry 100 --retry-delay 0 --retry-connrefused --retry-max-time 30 "http://127.0.0.1:$port/events" \
    >/dev/null 2>&1 &
  viewers+=($!)
}

# One run: prints "steps_per_s cpu_s frames_sent": the world's steps/s (world.json), the CPU of
# grf-launch and all its children, the frames the monitor sent to viewers.
run_one() {
  local name=$1 k=$2 out=$work/$1-$k
  local http=()
  case $name in off) ;; *) http=(--http "$port" --http-max-viewers 10) ;; esac
  local t0 t1
  /usr/bin/time -f "%U %S" -o "$out.time" "$build/launcher/grf-launch" "$root/deploy/scenarios/default.yaml" \
    --out "$out" --steps "$steps" --set "run.domain=$domain" --quiet "${http[@]}" &
  local launch=$!
  case $name in
    one) reading_viewer ;;
    ten) for _ in $(seq 10); do reading_viewer; done ;;
    slow) slow_viewer ;;
  esac
  wait "$launch"
  cleanup
  local sps cpu sent
  sps=$(python3 -c "import json; s=json.load(open('$out/world.json')); print(s['steps']/s['wall_s'])")
  cpu=$(awk '{print $1 + $2}' "$out.time")
  sent=$(sed -n 's/.*live view: [0-9]* frames recorded, \([0-9]*\) sent.*/\1/p' "$out/logs/monitor.log")
  echo "$sps $cpu ${sent:-0}"
}

configs=(off none one ten slow)
declare -A sps_sum cpu_sum sent_sum
for c in "${configs[@]}"; do sps_sum[$c]=0; cpu_sum[$c]=0; sent_sum[$c]=0; done
for ((k = 1; k <= reps; k++)); do
  for c in "${configs[@]}"; do
    read -r sps cpu sent < <(run_one "$c" "$k")
    echo "rep $k $c: $sps steps/s, $cpu s CPU, $sent frames sent"
    sps_sum[$c]=$(python3 -c "print(${sps_sum[$c]} + $sps)")
    cpu_sum[$c]=$(python3 -c "print(${cpu_sum[$c]} + $cpu)")
    sent_sum[$c]=$((sent_sum[$c] + sent))
  done
done
{
  echo "view_bench: $(date -u +%FT%TZ), $(nproc) cores, default.yaml (18 agents, lock-step, star), $steps steps, $reps runs each"
  printf "%-8s %12s %8s %10s %10s %12s\n" config steps/s ratio cpu_s cpu_ratio frames_sent
  for c in "${configs[@]}"; do
    python3 - "$c" "${sps_sum[$c]}" "${cpu_sum[$c]}" "${sent_sum[$c]}" "${sps_sum[off]}" "${cpu_sum[off]}" "$reps" <<'PY'
import sys
c, sps, cpu, sent, sps0, cpu0, reps = sys.argv[1], *map(float, sys.argv[2:])
label = {"off": "off", "none": "0 view", "one": "1 viewer", "ten": "10 view", "slow": "1 slow"}[c]
print("%-8s %12.1f %8.3f %10.2f %10.3f %12.0f" % (label, sps / reps, sps / sps0, cpu / reps, cpu / cpu0, sent / reps))
PY
  done
} | tee "$report"
