#!/usr/bin/env bash
# Style checks of the project's own C++ files (the tracked *.cpp, *.hpp, *.h; never the fastddsgen
# output, which lives in the build tree only):
#   format  clang-format --dry-run --Werror with .clang-format: a file it would change is a finding;
#   tidy    clang-tidy with .clang-tidy over the tracked .cpp (tests/ only if given or GRF_TIDY_TESTS=1) in BUILD_DIR/compile_commands.json
#           (configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON, the default in CMakeLists.txt); the
#           project's headers are checked through the files that include them.
# Usage: deploy/check-style.sh [format|tidy|all] [FILE...]   (default all, every file)
# Environment: BUILD_DIR (default build), JOBS (default nproc), CLANG_FORMAT, CLANG_TIDY,
# GRF_TIDY_TESTS=1 (clang-tidy over tests/ too, when no FILE is given).
# Exit status: 0 no finding, 1 findings (listed, then counted per check), 2 cannot run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mode=${1:-all}
case $mode in
  format | tidy | all) shift || true ;;
  -h | --help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "usage: $0 [format|tidy|all] [FILE...]" >&2; exit 2 ;;
esac
build_dir=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}
clang_format=${CLANG_FORMAT:-clang-format}
clang_tidy=${CLANG_TIDY:-clang-tidy}

given=0
if (($# > 0)); then
  files=("$@")
  given=1
else
  mapfile -t files < <(git -C "$root" ls-files '*.cpp' '*.hpp' '*.h')
fi
((${#files[@]} > 0)) || { echo "check-style: no C++ files" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=()

if [ "$mode" != tidy ]; then
  command -v "$clang_format" >/dev/null || { echo "check-style: no $clang_format (apt-get install clang-format)" >&2; exit 2; }
  echo "== clang-format ($("$clang_format" --version | sed 's/.*version \([0-9.]*\).*/\1/')): ${#files[@]} files"
  # One output per file, so that parallel runs do not interleave their lines.
  printf '%s\0' "${files[@]}" | xargs -0 -n 1 -P "$jobs" sh -c \
    '"$0" --dry-run --Werror "$2" 2>"$1/format.$(echo "$2" | md5sum | cut -c1-12).out"; true' "$clang_format" "$tmp"
  cat "$tmp"/format.*.out >"$tmp/format.out"
  # Each finding reads "FILE:LINE:COL: error: code should be clang-formatted [-Wclang-format-violations]".
  grep -E '^[^ ]+:[0-9]+:[0-9]+: error: ' "$tmp/format.out" | cut -d: -f1 | sort | uniq -c | sort -rn >"$tmp/format.files" || true
  if [ -s "$tmp/format.files" ]; then
    awk '{printf "  %-60s %d place(s)\n", $2, $1}' "$tmp/format.files"
    n=$(wc -l <"$tmp/format.files")
    places=$(awk '{s += $1} END {print s}' "$tmp/format.files")
    echo "== clang-format: $n of ${#files[@]} files need formatting ($places places): clang-format -i FILE"
    failed+=(format)
  elif grep -q . "$tmp/format.out"; then
    cat "$tmp/format.out" >&2
    echo "== clang-format failed" >&2
    exit 2
  else
    echo "== clang-format: all ${#files[@]} files formatted"
  fi
fi

if [ "$mode" != format ]; then
  command -v "$clang_tidy" >/dev/null || { echo "check-style: no $clang_tidy (apt-get install clang-tidy)" >&2; exit 2; }
  db=$build_dir/compile_commands.json
  [ -f "$db" ] || { echo "check-style: no $db (deploy/build.sh with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)" >&2; exit 2; }
  # The translation units: the given or tracked .cpp files that the build compiles. With no FILE
  # given, the programs' and libraries' sources only, not tests/ (clang-format still checks those):
  # tidy costs about 4 s per unit on 2 cores, and the 36 test units would add 3 minutes to every
  # deploy/test.sh. GRF_TIDY_TESTS=1 checks them too.
  mapfile -t units < <(for f in "${files[@]}"; do
    case $f in tests/*) ((given || ${GRF_TIDY_TESTS:-0})) || continue ;; esac
    case $f in *.cpp) p=$(realpath -m "$f"); grep -qF "\"file\": \"$p\"" "$db" && echo "$p" ;; esac
  done)
  ((${#units[@]} > 0)) || { echo "check-style: none of the files is in $db" >&2; exit 2; }
  echo "== clang-tidy ($("$clang_tidy" --version | sed -n 's/.*version \([0-9.]*\).*/\1/p' | head -1)): ${#units[@]} translation units, $jobs jobs"
  t0=$SECONDS
  # Only the project's headers, by absolute path (not /usr/include, not the generated IDL code).
  header_filter="^$root/(common|agent|world|monitor|sim|launcher|experiments|tests)/"
  # One output per unit (FILE.out) and clang-tidy's exit status (FILE.rc: not 0 on compile errors).
  printf '%s\0' "${units[@]}" | xargs -0 -n 1 -P "$jobs" sh -c \
    'o="$3/tidy.$(echo "$4" | md5sum | cut -c1-12)"; "$0" -p "$1" --quiet --header-filter="$2" "$4" >"$o.out" 2>&1; echo "$? $4" >"$o.rc"' \
    "$clang_tidy" "$build_dir" "$header_filter" "$tmp"
  n_rc=$(cat "$tmp"/tidy.*.rc 2>/dev/null | wc -l)
  ((n_rc == ${#units[@]})) || { echo "check-style: clang-tidy ran on $n_rc of ${#units[@]} units" >&2; exit 2; }
  # A unit that failed without a diagnostic to show (a crash, a bad command line) fails the check.
  broken=()
  for rc in "$tmp"/tidy.*.rc; do
    read -r status unit <"$rc"
    [ "$status" = 0 ] && continue
    grep -qE '^/[^ ]+:[0-9]+:[0-9]+: error: ' "${rc%.rc}.out" || { broken+=("$unit"); tail -5 "${rc%.rc}.out" >&2; }
  done
  ((${#broken[@]} == 0)) || { echo "check-style: clang-tidy failed on ${broken[*]}" >&2; exit 2; }
  # A header's finding is reported once per unit that includes it: each place is counted once.
  # Only places in this tree count. Errors clang reports inside other headers are listed apart:
  # clang 14 rejects, as C++20, an operator== template of Fast DDS 2.9 (fastrtps/types/TypesBase.h)
  # against fmt's headers (participant.cpp); gcc accepts it, and the rest of the unit is checked.
  cat "$tmp"/tidy.*.out | grep -E '^/[^ ]+:[0-9]+:[0-9]+: (warning|error): .*\[[a-z0-9.,-]+\]$' | sort -u >"$tmp/tidy.all" || true
  grep "^$root/" "$tmp/tidy.all" >"$tmp/tidy.findings" || true
  if grep -qv "^$root/" "$tmp/tidy.all"; then
    echo "== clang-tidy: not counted, outside this tree:"
    grep -v "^$root/" "$tmp/tidy.all" | sed 's/^/  /'
  fi
  if [ -s "$tmp/tidy.findings" ]; then
    sed "s|^$root/|  |" "$tmp/tidy.findings"
    echo "== clang-tidy findings per check:"
    sed 's/.*\[\([^]]*\)\]$/\1/' "$tmp/tidy.findings" | tr ',' '\n' | sort | uniq -c | sort -rn | awk '{printf "  %5d %s\n", $1, $2}'
    echo "== clang-tidy: $(wc -l <"$tmp/tidy.findings") findings in $(cut -d: -f1 "$tmp/tidy.findings" | sort -u | wc -l) files ($((SECONDS - t0)) s)"
    failed+=(tidy)
  else
    echo "== clang-tidy: no findings ($((SECONDS - t0)) s)"
  fi
fi

if ((${#failed[@]} > 0)); then
  echo "check-style: FAILED (${failed[*]})"
  exit 1
fi
echo "check-style: ok"
