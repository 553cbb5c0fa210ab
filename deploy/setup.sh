#!/usr/bin/env bash
# Installs every Debian 12 package grf-swarm needs to build, test and run.
# Idempotent: when everything is present it only checks (no apt-get update).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  cyclonedds-dev cyclonedds-tools
  python3 python3-matplotlib python3-numpy procps iproute2 nftables debootstrap
  clang-format clang-tidy openssl
)
# deploy/test.sh (setup.sh --tests): the browser tests of the view (tests/browser): Debian's
# Chromium, driven headless through Selenium and ChromeDriver from Debian's Python.
# The fuzz targets (fuzz/, a clang build with libFuzzer) and the security tests' capture
# (tests/security: tcpdump in a network namespace).
if [ "${1:-}" = --tests ]; then
  PACKAGES+=(chromium chromium-driver python3-selenium clang libclang-rt-14-dev tcpdump)
fi
# The container test (tests/containers, GRF_CONTAINER_TESTS=1): an engine, compose v1 and git (the
# image is built from the git tree; debootstrap, above, makes its debian:12 base).
if [ "${GRF_CONTAINER_TESTS:-0}" = 1 ]; then
  PACKAGES+=(docker.io docker-compose git)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
