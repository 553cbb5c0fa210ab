#!/usr/bin/env bash
# The Debian package in a fresh Debian 12 root: debootstrap makes a minimal bookworm tree, apt
# installs the .deb there with the dependencies dpkg-shlibdeps listed (from Debian's archive, as
# this machine's apt reaches it), and the default scenario runs from the installed paths inside
# the chroot, distributed and byte-identical to the installed grf-sim. Needs root, debootstrap
# and the archive: otherwise exit 77 (ctest SKIP_RETURN_CODE). Removes everything it made: the
# mounts, the tree, the package.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_TEST_WORK, GRF_TEST_DOMAIN.
set -euo pipefail
build=${GRF_BUILD_DIR:?}
work=${GRF_TEST_WORK:?}/fresh-root
domain=${GRF_TEST_DOMAIN:-179}
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (chroot, mounts)"
command -v debootstrap >/dev/null || skip "no debootstrap (deploy/setup.sh installs it)"
mirror=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
[ -n "$mirror" ] || skip "no Debian archive configured in /etc/apt/sources.list.d/debian.sources"

root=$work/root
mounts=()
cleanup() {
  local rc=$? m
  set +e
  for ((m = ${#mounts[@]} - 1; m >= 0; m--)); do umount -l "${mounts[$m]}"; done
  [ $rc -eq 0 ] && rm -rf "$work"
  exit $rc
}
trap cleanup EXIT
rm -rf "$work"
mkdir -p "$work"

(cd "$build" && cpack -G DEB -B "$work/pkg" >"$work/cpack.out" 2>&1) || { tail -20 "$work/cpack.out"; fail "cpack failed"; }
deb=$(ls "$work"/pkg/grf-swarm_*.deb | head -1)

t0=$SECONDS
debootstrap --variant=minbase bookworm "$root" "$mirror" >"$work/debootstrap.out" 2>&1 ||
  { tail -5 "$work/debootstrap.out"; skip "debootstrap could not reach $mirror"; }
echo "-- debootstrap: $((SECONDS - t0)) s"
cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
mount -t proc proc "$root/proc" && mounts+=("$root/proc")
mount --bind /dev "$root/dev" && mounts+=("$root/dev")
cp "$deb" "$root/tmp/grf-swarm.deb"
t0=$SECONDS
chroot "$root" /bin/sh -c 'apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends /tmp/grf-swarm.deb' \
  >"$work/apt.out" 2>&1 || { tail -20 "$work/apt.out"; fail "apt could not install the package in a fresh root"; }
echo "-- apt install of $(basename "$deb") with its dependencies: $((SECONDS - t0)) s"
chroot "$root" grf-launch --version

scenario=/usr/share/grf-swarm/scenarios/default.yaml
chroot "$root" grf-launch "$scenario" --seed 4 --steps 40 --set "run.domain=$domain" --out /tmp/run --trajectory --quiet \
  --timeout 120 >"$work/launch.out" 2>&1 || { tail -20 "$work/launch.out"; fail "the default scenario failed in the fresh root"; }
chroot "$root" grf-sim "$scenario" --seed 4 --steps 40 --trajectory --out /tmp/sim --quiet >/dev/null
cmp -s "$root/tmp/run/trajectory.csv" "$root/tmp/sim/trajectory.csv" || fail "distributed run differs from grf-sim in the fresh root"
[ -s "$root/tmp/run/snapshot.svg" ] || fail "no snapshot.svg"
echo "-- the default scenario ran from /usr/bin and /usr/share/grf-swarm in a fresh Debian 12 root, identical to grf-sim"
echo "-- ok"
