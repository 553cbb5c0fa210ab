#!/usr/bin/env bash
# The cost of DDS-Security (issue 12): lock-step steps/s and discovery time (launch until the
# world sees every agent and the monitor) of run.transport secure against star, the same
# discovery and participants without security (UDPv4, unicast, agents meet only their block's
# world and monitor), in one run of this script, runs interleaved (star, secure, star, ...), as
# medians and ratios.
# Usage: tests/bench/security_bench.sh [BUILD_DIR]   Env: REPEATS (default 3), STEPS (default 2000),
# SCENARIO (default deploy/scenarios/default.yaml: 18 agents), DOMAIN (default 139).
# Prints a report and writes it to BUILD_DIR/security_bench.txt.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
repeats=${REPEATS:-3}
steps=${STEPS:-2000}
scenario=${SCENARIO:-$root/deploy/scenarios/default.yaml}
domain=${DOMAIN:-139}
work=$build/security_bench_work
rm -rf "$work"
mkdir -p "$work"
robots=$(/usr/bin/python3 -c 'import sys, yaml; g = yaml.safe_load(open(sys.argv[1]))["groups"]; print(g["count"] * g["size"])' \
  "$scenario")
"$root/security/grf-security" "$work/creds" --robots "$robots" --domains "$domain" >/dev/null
results=$work/results.csv
echo "transport,repeat,discovery_s,steps_per_s" >"$results"
for ((r = 1; r <= repeats; r++)); do
  for t in star secure; do
    out=$work/$t-$r
    extra=()
    [ $t = secure ] && extra=(--security "$work/creds")
    "$build/launcher/grf-launch" "$scenario" --steps "$steps" --set run.transport=$t --set "run.domain=$domain" \
      --out "$out" --quiet --timeout 600 "${extra[@]}" >"$work/$t-$r.out" 2>&1 ||
      { tail -n 20 "$work/$t-$r.out" >&2; echo "security_bench: the $t run $r failed" >&2; exit 1; }
    python3 - "$out" "$t" "$r" >>"$results" <<'EOF'
import json, os, sys
out, t, r = sys.argv[1:]
launch = json.load(open(os.path.join(out, "launch.json")))
summary = json.load(open(os.path.join(out, "summary.json")))
print(f"{t},{r},{launch['discovery_s']:.3f},{summary['steps'] / summary['wall_s']:.1f}")
EOF
  done
done
python3 - "$results" "$robots" "$steps" <<'EOF' | tee "$build/security_bench.txt"
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
robots, steps = sys.argv[2], sys.argv[3]
med = {}
print(f"DDS-Security cost: {robots} agents, lock-step, {steps} steps, {len(rows) // 2} runs of each, interleaved")
for t in ("star", "secure"):
    rs = [x for x in rows if x["transport"] == t]
    d = [float(x["discovery_s"]) for x in rs]
    s = [float(x["steps_per_s"]) for x in rs]
    med[t] = (statistics.median(d), statistics.median(s))
    print(f"  {t:7s} discovery s: median {med[t][0]:.2f} (runs {', '.join(f'{v:.2f}' for v in d)});"
          f" steps/s: median {med[t][1]:.0f} (runs {', '.join(f'{v:.0f}' for v in s)})")
print(f"  secure / star: discovery time x{med['secure'][0] / med['star'][0]:.2f}, steps/s x{med['secure'][1] / med['star'][1]:.2f}")
EOF
