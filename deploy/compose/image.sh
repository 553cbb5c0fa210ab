#!/usr/bin/env bash
# Builds the grf-swarm image docker-compose.yml runs (deploy/compose/Dockerfile), from the files of
# this git checkout as they are in the working tree (tracked ones and new ones git does not ignore;
# not tests/ nor the experiments' results and report, which the image's build does not use), and
# makes the debian:12 base image first if it is missing (base-image.sh). Reuses the image when
# nothing it is made of has changed: the image carries the git tree id of those files and the id
# of its base image as labels, and a build happens only when one of them differs.
#
#   deploy/compose/image.sh [--force]             # then: cd deploy/compose && docker-compose up --no-build ...
#
# The build context is exactly that tree (`git archive`), so no .dockerignore is needed and the
# build tree, runs and outputs of the checkout never reach the image.
# Environment: GRF_IMAGE (default grf-swarm:latest), GRF_IMAGE_NICE (niceness of the build inside
# the image, default 10), GRF_IMAGE_JOBS (build jobs, default: the machine's cores),
# GRF_IMAGE_LOG (a file for docker build's output; default: the terminal).
# Exit codes: 0 the image is there and current, 1 a build failed, 2 it cannot be built here
# (no engine, not a git checkout, the base image cannot be made).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
image=${GRF_IMAGE:-grf-swarm:latest}
base=debian:12
label_tree=org.grf-swarm.source-tree
label_base=org.grf-swarm.base-image
force=0
case "${1:-}" in
  --force) force=1 ;;
  "") ;;
  *) echo "usage: $0 [--force]" >&2; exit 2 ;;
esac
say() { echo "image: $*"; }
unmet() { echo "image: cannot build $image here: $*" >&2; exit 2; }
fail() { echo "image: FAIL: $*" >&2; exit 1; }

command -v docker >/dev/null || unmet "no docker client (apt-get install docker.io)"
command -v git >/dev/null || unmet "no git (the image is built from the git tree)"
git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1 || unmet "$root is not a git checkout"
grep -q '^FROM debian:12' "$here/Dockerfile" || fail "deploy/compose/Dockerfile no longer starts FROM $base"

"$here/base-image.sh" "$base"
base_id=$(docker image inspect -f '{{.Id}}' "$base")

# The tree the image is made of: the index with the working tree's content and its new files added,
# in a copy of the index (the checkout's own index is left alone), without what the image's build
# never reads: the tests (it builds with GRF_BUILD_TESTS=OFF), the experiments' committed results
# and report, and deploy/compose/runs (a compose run's outputs). Editing those rebuilds nothing.
excluded=(tests experiments/results experiments/report deploy/compose/runs)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/grf-image.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
index=$(git -C "$root" rev-parse --path-format=absolute --git-path index)
if [ -f "$index" ]; then cp "$index" "$tmp/index"; fi
export GIT_INDEX_FILE=$tmp/index
git -C "$root" add -A -- . ':(exclude)deploy/compose/runs' || fail "git add into a temporary index failed"
git -C "$root" rm -r -q --cached --ignore-unmatch -- "${excluded[@]}" >/dev/null ||
  fail "git rm --cached of ${excluded[*]} in the temporary index failed"
tree=$(git -C "$root" write-tree)
unset GIT_INDEX_FILE

have_tree=$(docker image inspect -f "{{index .Config.Labels \"$label_tree\"}}" "$image" 2>/dev/null || true)
have_base=$(docker image inspect -f "{{index .Config.Labels \"$label_base\"}}" "$image" 2>/dev/null || true)
if [ $force = 0 ] && [ "$have_tree" = "$tree" ] && [ "$have_base" = "$base_id" ]; then
  say "$image is current (source tree $tree, base $base_id): reused"
  exit 0
fi
old=$(docker image inspect -f '{{.Id}}' "$image" 2>/dev/null || true)
if [ -z "$old" ]; then
  say "$image is missing: building it"
elif [ $force = 1 ]; then
  say "--force: rebuilding $image"
elif [ "$have_base" != "$base_id" ]; then
  say "$image was built on another $base (${have_base:-unknown}): rebuilding"
else
  say "$image was built from source tree ${have_tree:-unknown}, the checkout is now $tree: rebuilding"
fi

jobs=${GRF_IMAGE_JOBS:-$(nproc)}
niceness=${GRF_IMAGE_NICE:-10}
say "docker build -f deploy/compose/Dockerfile -t $image (context: git tree $tree; JOBS=$jobs, nice $niceness)"
t0=$SECONDS
build() {
  git -C "$root" archive --format=tar "$tree" |
    nice docker build -f deploy/compose/Dockerfile -t "$image" \
      --build-arg "JOBS=$jobs" --build-arg "NICE=$niceness" \
      --label "$label_tree=$tree" --label "$label_base=$base_id" -
}
if [ -n "${GRF_IMAGE_LOG:-}" ]; then
  if ! build >"$GRF_IMAGE_LOG" 2>&1; then
    tail -n 30 "$GRF_IMAGE_LOG" >&2
    fail "docker build failed (the lines above; all of it in $GRF_IMAGE_LOG)"
  fi
else
  build || fail "docker build failed"
fi
new=$(docker image inspect -f '{{.Id}}' "$image")
say "built $image ($new) in $((SECONDS - t0)) s"
# The image it replaces, if nothing else uses it (its layers would otherwise stay, untagged).
if [ -n "$old" ] && [ "$old" != "$new" ]; then
  if docker image rm "$old" >/dev/null 2>&1; then
    say "removed the image it replaces ($old)"
  else
    say "kept the image it replaces ($old): still in use"
  fi
fi
