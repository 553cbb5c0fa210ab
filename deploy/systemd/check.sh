#!/usr/bin/env bash
# Checks the systemd units of deploy/systemd: `systemd-analyze verify` finds nothing wrong but
# the binaries not installed on this machine, and every ${VAR} a unit uses is set in the example
# environment file it reads. Exit 0 when all holds (the verify step is skipped without systemd-analyze).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
cp "$here"/*.service "$tmp/"
for t in "$tmp"/*@.service; do mv "$t" "${t%@.service}@3.service"; done  # verify needs an instance
if command -v systemd-analyze >/dev/null; then
  out=$(cd "$tmp" && systemd-analyze verify ./*.service 2>&1 || true)
  # The grf binaries are not installed here: that one complaint is expected.
  bad=$(grep -v -E '^grf-[a-z@0-9-]+\.service: Command /usr/local/bin/grf-(agent|world|monitor) is not executable' <<<"$out" | grep -v '^$' || true)
  if [ -n "$bad" ]; then
    echo "FAIL: systemd-analyze verify:"
    echo "$bad"
    status=1
  fi
else
  echo "(systemd-analyze not found: unit syntax not verified)"
fi
for unit in "$here"/*.service; do
  envfile=$(sed -n 's|^EnvironmentFile=-\{0,1\}/etc/grf-swarm/\(.*\)$|\1|p' "$unit")
  [ -n "$envfile" ] || continue
  envfile=${envfile/-%i/}  # one env file per instance (robot-%i.env): robot.env.example
  example="$here/$envfile.example"
  [ -f "$example" ] || { echo "FAIL: $(basename "$unit") reads /etc/grf-swarm/$envfile but $envfile.example is missing"; status=1; continue; }
  for var in $(grep -o '\${\{0,1\}GRF_[A-Z_]*' "$unit" | tr -d '${' | sort -u); do
    grep -q "^$var=" "$example" || { echo "FAIL: $(basename "$unit") uses $var, not set in $envfile.example"; status=1; }
  done
done
[ $status -eq 0 ] && echo "systemd units ok: $(cd "$here" && ls ./*.service | tr '\n' ' ')"
exit $status
