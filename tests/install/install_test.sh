#!/usr/bin/env bash
# The Debian package (deploy/install.cmake): cpack -G DEB builds it from this build tree; its
# dependencies come from dpkg-shlibdeps; unpacked into an empty folder (dpkg -x), the installed
# programs find the installed profiles (grf/install_paths.hpp), run the default scenario
# distributed and byte-identical to the installed grf-sim, and print their version.
# (Not a fresh Debian root: the unpacked programs use this machine's libraries.)
# Environment (set by ctest): GRF_BUILD_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
build=${GRF_BUILD_DIR:?}
work=${GRF_TEST_WORK:?}/install
domain=${GRF_TEST_DOMAIN:-178}
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
trap '[ $? -eq 0 ] && rm -rf "$work"' EXIT

(cd "$build" && cpack -G DEB -B "$work/pkg" >"$work/cpack.out" 2>&1) || { tail -20 "$work/cpack.out"; fail "cpack failed"; }
deb=$(ls "$work"/pkg/grf-swarm_*.deb 2>/dev/null | head -1)
[ -f "$deb" ] || fail "no grf-swarm_*.deb in $work/pkg"
echo "-- package: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB"

depends=$(dpkg-deb -f "$deb" Depends)
echo "-- Depends: $depends"
for lib in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libspdlog1.10 libstdc++6; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib (dpkg-shlibdeps)"
done

contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/grf-world ./usr/bin/grf-agent ./usr/bin/grf-monitor ./usr/bin/grf-launch ./usr/bin/grf-sim \
  ./usr/bin/grf-experiment ./usr/share/grf-swarm/fastdds/star.xml ./usr/share/grf-swarm/scenarios/default.yaml \
  ./usr/lib/systemd/system/grf-agent@.service ./usr/share/grf-swarm/systemd/agent.env.example \
  ./usr/lib/systemd/system/grf-onboard@.service ./usr/share/grf-swarm/systemd/robot.env.example \
  ./usr/share/doc/grf-swarm/LICENSE; do
  grep -qxF "$f" <<<"$contents" || fail "$f is not in the package"
done

root=$work/root
dpkg -x "$deb" "$root"
grep -q '^ExecStart=/usr/bin/grf-agent ' "$root/usr/lib/systemd/system/grf-agent@.service" ||
  fail "the agent unit does not start /usr/bin/grf-agent: $(grep ExecStart "$root/usr/lib/systemd/system/grf-agent@.service")"
grep -q '^ExecStart=/usr/bin/grf-agent --onboard ' "$root/usr/lib/systemd/system/grf-onboard@.service" ||
  fail "the onboard unit does not start /usr/bin/grf-agent --onboard"
! grep -rq /usr/local "$root/usr/lib/systemd/system" "$root/usr/share/grf-swarm/systemd" || fail "a unit still names /usr/local"
for p in grf-world grf-agent grf-monitor grf-launch grf-sim grf-experiment grf-robot-emu grf-view; do
  v=$("$root/usr/bin/$p" --version)
  [[ $v =~ ^$p\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "$p --version printed '$v'"
done

# The installed programs, with nothing pointing them at this source tree.
unset GRF_FASTDDS_PROFILES
scenario=$root/usr/share/grf-swarm/scenarios/default.yaml
"$root/usr/bin/grf-launch" "$scenario" --seed 3 --steps 40 --set "run.domain=$domain" --out "$work/run" --trajectory \
  --quiet --timeout 120 >"$work/launch.out" 2>&1 || { tail -20 "$work/launch.out"; fail "the installed grf-launch failed"; }
"$root/usr/bin/grf-sim" "$scenario" --seed 3 --steps 40 --trajectory --out "$work/sim" --quiet >/dev/null
cmp -s "$work/run/trajectory.csv" "$work/sim/trajectory.csv" || fail "installed distributed run differs from installed grf-sim"
echo "-- the installed default scenario ran distributed, identical to the installed grf-sim"

# They read the installed profiles (not the source tree's): without the installed star.xml the
# world fails, naming it.
rm "$root/usr/share/grf-swarm/fastdds/star.xml"
if "$root/usr/bin/grf-world" "$scenario" --steps 1 --set "run.domain=$domain" >"$work/world.out" 2>&1; then
  fail "grf-world ran without the installed star.xml"
fi
grep -qF "$root/usr/share/grf-swarm/fastdds/star.xml" "$work/world.out" ||
  fail "grf-world's error does not name the installed profile: $(tail -2 "$work/world.out")"
echo "-- ok"
