#!/usr/bin/env bash
# Style checks of the project's own C++ files (the tracked *.cpp, *.hpp, *.h; never the fastddsgen
# output, which lives in the build tree only):
#   format  clang-format --dry-run --Werror with .clang-format: a file it would change is a finding;
#   tidy    clang-tidy with .clang-tidy over the tracked .cpp (tests/ only if given or GRF_TIDY_TESTS=1) in BUILD_DIR/compile_commands.json
#           (configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON, the default in CMakeLists.txt); the
#           project's headers are checked through the files that include them.
# Usage: deploy/check-style.sh [format|tidy|all] [FILE...]   (default all, every file)
# Environment: BUILD_DIR (default build), JOBS (default nproc), CLANG_FORMAT, CLANG_TIDY,
# GRF_TIDY_TESTS=1 (clang-tidy over tests/ too, when no FILE is given), GRF_TIDY_CACHE=0 (no
# cache: clang-tidy over every unit, deploy/tidy-clean.txt neither read nor written).
# Exit status: 0 no finding, 1 findings (listed, then counted per check), 2 cannot run.
# Cache: deploy/tidy-clean.txt (committed) lists "KEY  UNIT" for the units clang-tidy found clean;
# a unit whose key is listed is skipped. After each check it is rewritten: the units of this run
# without a finding of their own, with their current keys, plus the listed units of other runs
# still in the build (a unit's findings depend on its key only, not on the other units).
# KEY = sha256 of the unit's path; its compile command without -c, -o and -MD/-MT/-MF; its output
# under g++ -E; the raw bytes of every file that output names (comments, macro definitions and
# NOLINTs, which -E drops, included); clang-tidy's version, binary and LLVM libraries; the
# .clang-tidy files; the header filter and options below; the GCC installations (clang-tidy takes
# libstdc++ from the newest). Paths under this tree and BUILD_DIR are keyed relative to them. So
# every byte clang-tidy reads through the preprocessor is in the key, system headers included (a
# Debian update of libstdc++ or Fast DDS changes the key). Not covered: what only clang includes
# or compiles (#ifdef __clang__, __has_include answered otherwise, clang's own stddef.h & co., a
# header that shadows another on clang's search path only), and a change of clang-tidy's behaviour
# that leaves its files unchanged (environment, a plugin). GRF_TIDY_CACHE=0 checks everything.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mode=${1:-all}
case $mode in
  format | tidy | all) shift || true ;;
  -h | --help) sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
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
  header_filter="^$root/(common|agent|world|monitor|view|emulator|sim|launcher|experiments|tests)/"
  # The cache (see the header): the units whose key deploy/tidy-clean.txt lists are not checked.
  clean_list=$root/deploy/tidy-clean.txt
  todo=("${units[@]}")
  cache=${GRF_TIDY_CACHE:-1}
  if [ "$cache" != 0 ] && ! command -v python3 >/dev/null; then
    echo "== clang-tidy cache: off (no python3)"
    cache=0
  fi
  if [ "$cache" != 0 ]; then
    tk=$(date +%s.%N)
    build_real=$(realpath -m "$build_dir")
    # What every key shares: clang-tidy (its version without the host CPU line, the binary and the
    # LLVM libraries it loads), how it is run, its configuration, the GCC installations.
    {
      echo "clang-tidy:"
      "$clang_tidy" --version | grep -v 'Host CPU'
      tidy_bin=$(realpath "$(command -v "$clang_tidy")")
      mapfile -t tidy_libs < <(ldd "$tidy_bin" 2>/dev/null | awk '$3 ~ /(LLVM|clang)/ {print $3}')
      sha256sum "$tidy_bin" "${tidy_libs[@]}" | cut -d' ' -f1
      echo "run: -p @BUILD@ --quiet --header-filter=${header_filter/#"^$root/"/^@ROOT@/}"
      echo "gcc installations:"
      ls -d /usr/lib/gcc/*/* /usr/include/c++/* 2>/dev/null || true
      # The .clang-tidy files of the tree (tracked or not), and above it if the tree's inherits.
      cfgs=$(git -C "$root" ls-files -co --exclude-standard -- .clang-tidy '*/.clang-tidy')
      for c in $cfgs; do echo "config $c:"; cat "$root/$c"; done
      if [ ! -f "$root/.clang-tidy" ] || grep -q InheritParentConfig "$root/.clang-tidy"; then
        d=$(dirname "$root")
        while :; do
          [ -f "$d/.clang-tidy" ] && { echo "config $d/.clang-tidy:"; cat "$d/.clang-tidy"; }
          [ "$d" = / ] && break
          d=$(dirname "$d")
        done
      fi
    } >"$tmp/tidy.fingerprint"
    printf '%s\n' "${units[@]}" >"$tmp/tidy.units"
    # One key per unit, "KEY  UNIT" (UNIT relative to the tree), "-" for a unit that does not
    # preprocess (checked, never listed). JOBS preprocessors at a time.
    python3 - "$root" "$build_real" "$db" "$jobs" "$tmp/tidy.fingerprint" "$tmp/tidy.units" >"$tmp/tidy.keys" <<'PY'
import concurrent.futures, hashlib, json, os, re, shlex, subprocess, sys

root, build, db_path, jobs, fingerprint_path, units_path = sys.argv[1:7]
# Paths under the tree and the build directory are keyed relative to them (longest first), so
# that a key does not depend on where the tree is checked out.
subst = {os.path.realpath(build): b"@BUILD@", build: b"@BUILD@",
         os.path.realpath(root): b"@ROOT@", root: b"@ROOT@"}
subst = [(k.encode(), v) for k, v in sorted(subst.items(), key=lambda kv: -len(kv[0]))]


def norm(data):
    for k, v in subst:
        data = data.replace(k, v)
    return data


with open(fingerprint_path, "rb") as f:
    fingerprint = f.read()
entries = {}
with open(db_path) as f:
    for e in json.load(f):
        entries.setdefault(os.path.realpath(os.path.join(e["directory"], e["file"])), e)
with open(units_path) as f:
    units = [line.rstrip("\n") for line in f if line.strip()]

# The compile command without its output: -c, -o OBJ and the dependency file (-MD -MT T -MF F).
with_arg = ("-o", "-MF", "-MT", "-MQ")


def preprocess_args(e):
    args = e["arguments"] if "arguments" in e else shlex.split(e["command"])
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
        elif a in with_arg:
            skip = True
        elif a in ("-c", "-MD", "-MMD", "-MP") or a.startswith(with_arg):
            continue
        else:
            out.append(a)
    return out + ["-E", "-o", "-"]


# Line markers name every file the preprocessor read: # LINE "FILE" FLAGS.
marker = re.compile(rb'^# \d+ "((?:[^"\\]|\\.)*)"', re.M)
file_hashes = {}


def file_hash(path):
    h = file_hashes.get(path)
    if h is None:
        with open(path, "rb") as f:
            h = hashlib.sha256(f.read()).hexdigest()
        file_hashes[path] = h
    return h


def key(unit):
    rel = os.path.relpath(unit, os.path.realpath(root))
    e = entries.get(unit)
    if e is None:
        return "-", rel
    args = preprocess_args(e)
    try:
        p = subprocess.run(args, cwd=e["directory"], stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    except OSError:
        return "-", rel
    if p.returncode != 0:
        return "-", rel
    h = hashlib.sha256(b"grf-tidy-key 1\0" + rel.encode() + b"\0" + fingerprint + b"\0")
    h.update(norm("\0".join(args).encode()) + b"\0")
    h.update(norm(p.stdout))
    seen = set()
    for m in marker.finditer(p.stdout):
        name = m.group(1)
        if name in seen or name.startswith(b"<"):
            continue
        seen.add(name)
        try:
            text = name.decode("unicode_escape") if b"\\" in name else name.decode()
            fh = file_hash(os.path.join(e["directory"], text))
        except (OSError, UnicodeDecodeError):
            return "-", rel
        h.update(b"\0" + norm(name) + b"\0" + fh.encode())
    return h.hexdigest(), rel


with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, int(jobs))) as pool:
    for k, rel in pool.map(key, units):
        print(f"{k}  {rel}")
PY
    todo=()
    declare -A listed=()
    if [ -f "$clean_list" ]; then
      while read -r k u; do [ -n "$k" ] && listed[$k]=$u; done <"$clean_list"
    fi
    # The keys come in the order of the units.
    mapfile -t keys <"$tmp/tidy.keys"
    ((${#keys[@]} == ${#units[@]})) || { echo "check-style: ${#keys[@]} keys for ${#units[@]} units" >&2; exit 2; }
    n_nokey=0
    declare -A in_run=()
    for i in "${!units[@]}"; do
      read -r k u <<<"${keys[$i]}"
      in_run[$u]=1
      [ "$k" != - ] || n_nokey=$((n_nokey + 1))
      [ "$k" != - ] && [ "${listed[$k]:-}" = "$u" ] || todo+=("${units[$i]}")
    done
    nokey=""
    ((n_nokey == 0)) || nokey=" ($n_nokey without a key: they do not preprocess)"
    echo "== clang-tidy cache: ${#units[@]} keys in $(awk -v a="$tk" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}') s;" \
      "$((${#units[@]} - ${#todo[@]})) units already clean (deploy/tidy-clean.txt), ${#todo[@]} to check$nokey"
  else
    echo "== clang-tidy cache: off (GRF_TIDY_CACHE=0): ${#units[@]} units to check"
  fi
  tt=$(date +%s.%N)
  # One output per unit (FILE.out) and clang-tidy's exit status (FILE.rc: not 0 on compile errors).
  : >"$tmp/tidy.none.out"
  if ((${#todo[@]} > 0)); then
    printf '%s\0' "${todo[@]}" | xargs -0 -n 1 -P "$jobs" sh -c \
      'o="$3/tidy.$(echo "$4" | md5sum | cut -c1-12)"; "$0" -p "$1" --quiet --header-filter="$2" "$4" >"$o.out" 2>&1; echo "$? $4" >"$o.rc"' \
      "$clang_tidy" "$build_dir" "$header_filter" "$tmp"
  fi
  n_rc=$(find "$tmp" -name 'tidy.*.rc' | wc -l)
  ((n_rc == ${#todo[@]})) || { echo "check-style: clang-tidy ran on $n_rc of ${#todo[@]} units" >&2; exit 2; }
  echo "== clang-tidy: ${#todo[@]} units checked in $(awk -v a="$tt" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}') s, $((${#units[@]} - ${#todo[@]})) skipped as already clean"
  # A unit that failed without a diagnostic to show (a crash, a bad command line) fails the check.
  broken=()
  for rc in "$tmp"/tidy.*.rc; do
    [ -f "$rc" ] || continue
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
  # The clean units of this run with their keys: the skipped ones and those whose own output has
  # no finding (a unit is clean or not whatever the others are). Kept: the listed units of other
  # runs (tests/, a FILE list) still in the build. One line per unit, sorted by unit.
  if [ "$cache" != 0 ]; then
    declare -A dirty=()
    for rc in "$tmp"/tidy.*.rc; do
      [ -f "$rc" ] || continue
      read -r status unit <"$rc"
      if grep -qE "^$root/[^ ]+:[0-9]+:[0-9]+: (warning|error): .*\[[a-z0-9.,-]+\]\$" "${rc%.rc}.out"; then
        dirty[${unit#"$(realpath "$root")/"}]=1
      fi
    done
    {
      while read -r k u; do
        if [ "$k" != - ] && [ -z "${dirty[$u]:-}" ]; then echo "$k  $u"; fi
      done <"$tmp/tidy.keys"
      if [ -f "$clean_list" ]; then
        root_real=$(realpath "$root")
        while read -r k u; do
          [ -n "$k" ] && [ -z "${in_run[$u]:-}" ] || continue
          if grep -qF "\"file\": \"$root_real/$u\"" "$db" && git -C "$root" ls-files --error-unmatch -- "$u" >/dev/null 2>&1; then
            echo "$k  $u"
          fi
        done <"$clean_list"
      fi
    } | LC_ALL=C sort -t ' ' -k 3 >"$tmp/tidy.clean"
    if ! cmp -s "$tmp/tidy.clean" "$clean_list"; then
      cp "$tmp/tidy.clean" "$clean_list"
      echo "== clang-tidy cache: deploy/tidy-clean.txt now lists $(wc -l <"$clean_list") clean units"
    fi
  fi
fi

if ((${#failed[@]} > 0)); then
  echo "check-style: FAILED (${failed[*]})"
  exit 1
fi
echo "check-style: ok"
