#!/usr/bin/env bash
# Makes the base image the Dockerfile starts from (`FROM debian:12`) out of Debian packages, for a
# machine that reaches Debian's archive but no container registry: debootstrap --variant=minbase
# bookworm into a temporary root, this machine's apt sources copied in, `docker import`. Does
# nothing when the image is already there (pulled or made before).
#
#   deploy/compose/base-image.sh [IMAGE]         # IMAGE: default debian:12
#
# Environment: GRF_DEBIAN_MIRROR (default: the first URIs: of /etc/apt/sources.list.d/debian.sources,
# else the first deb line of /etc/apt/sources.list, else http://deb.debian.org/debian),
# TMPDIR (where the root is made: about 210 MB, removed at the end).
# Exit codes: 0 the image is there, 1 making it failed, 2 it cannot be made here (no docker engine,
# not root, no debootstrap, the archive unreachable): the message says which.
set -euo pipefail
image=${1:-debian:12}
suite=bookworm
say() { echo "base-image: $*"; }
unmet() { echo "base-image: cannot make $image here: $*" >&2; exit 2; }
fail() { echo "base-image: FAIL: $*" >&2; exit 1; }

command -v docker >/dev/null || unmet "no docker client (apt-get install docker.io)"
docker info >/dev/null 2>&1 || unmet "no docker engine answers (start dockerd: dockerd --storage-driver=overlay2 &)"

if present=$(docker image inspect -f '{{.Id}}' "$image" 2>/dev/null); then
  say "$image is present ($present): nothing to do"
  exit 0
fi

[ "$(id -u)" -eq 0 ] || unmet "debootstrap needs root"
command -v debootstrap >/dev/null || unmet "no debootstrap (apt-get install debootstrap)"

sources=""
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  sources=/etc/apt/sources.list.d/debian.sources
  mirror=$(awk '/^URIs:/{print $2; exit}' "$sources")
elif [ -f /etc/apt/sources.list ]; then
  sources=/etc/apt/sources.list
  mirror=$(awk '$1 == "deb" {for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' "$sources")
fi
mirror=${GRF_DEBIAN_MIRROR:-${mirror:-http://deb.debian.org/debian}}

work=$(mktemp -d "${TMPDIR:-/var/tmp}/grf-base-image.XXXXXX")
cleanup() { rm -rf "$work"; }
trap cleanup EXIT
rootfs=$work/rootfs

say "$image is missing: making it from Debian packages (debootstrap --variant=minbase $suite, $mirror)"
t0=$SECONDS
if ! debootstrap --variant=minbase "$suite" "$rootfs" "$mirror" >"$work/debootstrap.log" 2>&1; then
  tail -n 15 "$work/debootstrap.log" >&2
  unmet "debootstrap $suite from $mirror failed (the lines above)"
fi
say "debootstrap: $((SECONDS - t0)) s, $(du -sm "$rootfs" | cut -f1) MB"

# The image's apt sees the archive as this machine does: its sources replace the single line
# debootstrap wrote (both would list the same suites twice).
if [ -n "$sources" ]; then
  if [ "$sources" = /etc/apt/sources.list.d/debian.sources ]; then
    cp "$sources" "$rootfs/etc/apt/sources.list.d/debian.sources"
    rm -f "$rootfs/etc/apt/sources.list"
  else
    cp "$sources" "$rootfs/etc/apt/sources.list"
  fi
  say "apt sources: copied $sources"
fi
# Nothing of the making kept in the image: package downloads and lists (apt-get update refetches).
rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/lib/apt/lists/* "$rootfs"/tmp/*

t0=$SECONDS
tar -C "$rootfs" --numeric-owner -c . |
  docker import --change 'CMD ["bash"]' --message "debootstrap --variant=minbase $suite $mirror" - "$image" >/dev/null ||
  fail "docker import of the root failed"
say "imported $image ($(docker image inspect -f '{{.Id}}' "$image")) in $((SECONDS - t0)) s"
