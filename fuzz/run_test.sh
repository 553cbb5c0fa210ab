#!/usr/bin/env bash
# The ctest runs of one fuzz target (fuzz/CMakeLists.txt, label fuzz):
#   run_test.sh short EXE SRC_DIR BIN_DIR [SECONDS]   fuzz for SECONDS (default 15) from a copy of
#                                                     SRC_DIR/corpus/NAME (the committed corpus is
#                                                     never written); passes when libFuzzer exits 0
#   run_test.sh regressions EXE SRC_DIR BIN_DIR       every file of SRC_DIR/regressions/NAME and
#                                                     SRC_DIR/corpus/NAME once; passes when none crashes
#   run_test.sh known EXE SRC_DIR BIN_DIR             every SRC_DIR/regressions/NAME/known-* with
#                                                     GRF_FUZZ_STRICT=1; passes while each still crashes
# NAME is EXE's file name. A crash's input goes to BIN_DIR/artifacts/NAME/ (its path is printed):
# minimise it with `EXE -minimize_crash=1 -runs=100000 FILE` and add it to SRC_DIR/regressions/NAME.
set -euo pipefail
mode=$1 exe=$2 src=$3 bin=$4
name=$(basename "$exe")
corpus=$src/corpus/$name
regressions=$src/regressions/$name
artifacts=$bin/artifacts/$name
mkdir -p "$artifacts"
dict=()
[ -f "$src/$name.dict" ] && dict=("-dict=$src/$name.dict")
limits=(-timeout=10 -rss_limit_mb=2048)

case $mode in
  short)
    seconds=${5:-15}
    work=$(mktemp -d "${TMPDIR:-/tmp}/grf-$name-short.XXXXXX")
    trap 'rm -rf "$work"' EXIT
    mkdir -p "$work/corpus"
    cp -r "$corpus/." "$work/corpus/"
    # -close_fd_mask=1: the targets' own stdout (none expected) does not flood the log.
    "$exe" -max_total_time="$seconds" "${limits[@]}" "${dict[@]}" -print_final_stats=1 -close_fd_mask=1 \
      -artifact_prefix="$artifacts/" "$work/corpus"
    ;;
  regressions)
    [ -d "$regressions" ] || { echo "no $regressions" >&2; exit 1; }
    "$exe" -runs=0 "${limits[@]}" -artifact_prefix="$artifacts/" "$regressions" "$corpus"
    echo "$name: every input of regressions/$name ($(find "$regressions" -type f | wc -l) files) and corpus/$name ($(find "$corpus" -type f | wc -l) files) ran without a finding"
    ;;
  known)
    status=0
    for f in "$regressions"/known-*; do
      [ -f "$f" ] || continue
      if GRF_FUZZ_STRICT=1 "$exe" "${limits[@]}" -artifact_prefix="$artifacts/known-" "$f" >"$artifacts/known.log" 2>&1; then
        echo "$(basename "$f"): no longer a finding with GRF_FUZZ_STRICT=1: the fix has landed? Remove its tolerance in fuzz/$name.cpp and rename the file (fuzz/README.md)"
        status=1
      else
        echo "$(basename "$f"): still reproduces (tolerated: see fuzz/README.md)"
      fi
    done
    exit $status
    ;;
  *)
    echo "usage: $0 short|regressions|known EXE SRC_DIR BIN_DIR [SECONDS]" >&2
    exit 2
    ;;
esac
