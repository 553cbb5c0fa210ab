#!/usr/bin/env bash
# security.credentials: security/grf-security makes a swarm's DDS-Security credentials that
# openssl verifies, with exactly the grants of security/README.md (the expected table below is
# written independently of the script), keeps its CA and keys on a rerun, and refuses bad input.
#   bash grf_security_test.sh SOURCE_DIR
set -euo pipefail

src="${1:?usage: grf_security_test.sh SOURCE_DIR}"
tool="$src/security/grf-security"
[ -f "$tool" ] || { echo "FAIL: no $tool" >&2; exit 1; }
command -v openssl >/dev/null || { echo "FAIL: openssl not found" >&2; exit 1; }
PY=/usr/bin/python3
[ -x "$PY" ] || PY="$(command -v python3)"

tmp="$(mktemp -d)"
trap 'rm -rf -- "$tmp"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
run() {  # the tool, its output in $tmp/out.txt and $tmp/err.txt
  bash "$tool" "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"
}
run_ok() {
  run "$@" || fail "grf-security $* exited $?: $(cat "$tmp/err.txt")"
}

fixed=(world monitor operator observer)
files=(identity_ca.pem permissions_ca.pem governance.p7s cert.pem key.pem permissions.xml permissions.p7s)

# Layout, certificates, keys and signatures of OUT_DIR with agents 0..robots-1.
check_tree() {  # out_dir robots
  local out="$1" robots="$2" name f r mode subj
  local names=("${fixed[@]}")
  for ((r = 0; r < robots; r++)); do names+=("agent-$r"); done
  for f in identity_ca.pem identity_ca.key permissions_ca.pem permissions_ca.key; do
    [ -s "$out/ca/$f" ] || fail "$out/ca/$f missing"
  done
  for f in identity_ca.key permissions_ca.key; do
    mode="$(stat -c %a "$out/ca/$f")"
    [ "$mode" = 600 ] || fail "$out/ca/$f has mode $mode, not 600"
  done
  [ -s "$out/governance.xml" ] || fail "$out/governance.xml missing"
  if compgen -G "$out/.grf-security.*" >/dev/null; then fail "temporary files left in $out"; fi
  for f in identity_ca permissions_ca; do
    openssl x509 -in "$out/ca/$f.pem" -noout -text | grep -q 'CA:TRUE' || fail "$out/ca/$f.pem is not a CA"
  done
  subj="$(openssl x509 -in "$out/ca/identity_ca.pem" -noout -subject -nameopt RFC2253)"
  [ "$subj" = "subject=CN=grf-swarm identity CA,O=grf-swarm" ] || fail "identity CA subject '$subj'"
  subj="$(openssl x509 -in "$out/ca/permissions_ca.pem" -noout -subject -nameopt RFC2253)"
  [ "$subj" = "subject=CN=grf-swarm permissions CA,O=grf-swarm" ] || fail "permissions CA subject '$subj'"

  for name in "${names[@]}"; do
    local d="$out/$name"
    for f in "${files[@]}"; do [ -s "$d/$f" ] || fail "$d/$f missing"; done
    cmp -s "$d/identity_ca.pem" "$out/ca/identity_ca.pem" || fail "$d/identity_ca.pem is not the identity CA"
    cmp -s "$d/permissions_ca.pem" "$out/ca/permissions_ca.pem" || fail "$d/permissions_ca.pem is not the permissions CA"
    mode="$(stat -c %a "$d/key.pem")"
    [ "$mode" = 600 ] || fail "$d/key.pem has mode $mode, not 600"
    grep -q -- '-----BEGIN PRIVATE KEY-----' "$d/key.pem" || fail "$d/key.pem is not an unencrypted PEM key"
    openssl pkey -in "$d/key.pem" -passin pass: -noout 2>/dev/null || fail "$d/key.pem does not load without a password"
    openssl pkey -in "$d/key.pem" -noout -text 2>/dev/null | grep -q 'ASN1 OID: prime256v1' ||
      fail "$d/key.pem is not an EC prime256v1 key"
    openssl verify -CAfile "$d/identity_ca.pem" "$d/cert.pem" >/dev/null 2>&1 ||
      fail "$d/cert.pem does not verify against its identity CA"
    openssl x509 -in "$d/cert.pem" -noout -text | grep -q 'Signature Algorithm: ecdsa-with-SHA256' ||
      fail "$d/cert.pem is not signed with ECDSA SHA-256"
    [ "$(openssl pkey -in "$d/key.pem" -pubout)" = "$(openssl x509 -in "$d/cert.pem" -noout -pubkey)" ] ||
      fail "$d/key.pem does not match $d/cert.pem"
    subj="$(openssl x509 -in "$d/cert.pem" -noout -subject -nameopt RFC2253)"
    [ "$subj" = "subject=CN=grf-$name,O=grf-swarm" ] || fail "$d/cert.pem subject '$subj', not CN=grf-$name,O=grf-swarm"
    local sn
    sn="$("$PY" -c 'import sys, xml.etree.ElementTree as E
print(E.parse(sys.argv[1]).getroot().find("permissions/grant/subject_name").text)' "$d/permissions.xml")"
    [ "subject=$sn" = "$subj" ] || fail "$d/permissions.xml subject_name '$sn' differs from the certificate's '$subj'"
    # Signed documents: verify with the permissions CA (as Fast DDS: PKCS7_TEXT), content = the .xml.
    local pair
    for pair in "permissions.p7s:$d/permissions.xml" "governance.p7s:$out/governance.xml"; do
      local p7s="$d/${pair%%:*}" xmlf="${pair#*:}"
      openssl smime -verify -text -CAfile "$d/permissions_ca.pem" -in "$p7s" -out "$tmp/content" 2>/dev/null ||
        fail "$p7s does not verify against the permissions CA"
      cmp -s <(tr -d '\r' <"$tmp/content") "$xmlf" || fail "$p7s content differs from $xmlf"
    done
  done
}

# The grants of every identity against the table (security/README.md), written out here.
check_grants() {  # out_dir robots monitor_control(0|1) domain_lo domain_hi days
  "$PY" - "$@" <<'EOF'
import datetime, os, sys
import xml.etree.ElementTree as ET

out, robots, monitor_control, lo, hi, days = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1", sys.argv[4], sys.argv[5], int(sys.argv[6])
D, ROBOTS, ROBOT = "", "grf.robots.*", "grf.robot.*"
def pub(part, *topics): return {("publish", t, part) for t in topics}
def sub(part, *topics): return {("subscribe", t, part) for t in topics}
expected = {
    "world": pub(D, "grf/world", "grf/swarm") | pub(ROBOTS, "grf/sensing", "grf/pose")
             | sub(D, "grf/control", "grf/metrics") | sub(ROBOT, "grf/cmd", "grf/status", "grf/state"),
    "monitor": pub(D, "grf/metrics") | (pub(D, "grf/control") if monitor_control else set())
               | sub(D, "grf/world", "grf/swarm", "grf/metrics") | sub(ROBOTS, "grf/pose")
               | sub(ROBOT, "grf/state", "grf/status"),
    "operator": pub(D, "grf/control") | sub(D, "grf/world", "grf/metrics") | sub(ROBOT, "grf/status"),
    "observer": sub(D, "grf/world", "grf/swarm", "grf/metrics", "grf/control")
                | sub(ROBOTS, "grf/sensing", "grf/pose") | sub(ROBOT, "grf/cmd", "grf/state", "grf/status"),
}
for r in range(robots):
    expected[f"agent-{r}"] = (pub(f"grf.robot.{r}", "grf/cmd", "grf/state", "grf/status")
                              | sub(D, "grf/world") | sub(ROBOTS, "grf/sensing", "grf/pose") | sub(ROBOT, "grf/state"))

errors = []
def check(cond, what):
    if not cond: errors.append(what)
def children(e): return [c.tag for c in e]
def domains_ok(e, where):
    check(e is not None and children(e) == ["id_range"], f"{where}: <domains> is not one <id_range>")
    if e is not None and children(e) == ["id_range"]:
        r = e[0]
        check(children(r) == ["min", "max"] and r[0].text == lo and r[1].text == hi,
              f"{where}: domains {[c.text for c in r]}, not {lo}-{hi}")

# Governance: the element order Fast DDS 2.9's GovernanceParser requires, and the values.
g = ET.parse(os.path.join(out, "governance.xml")).getroot()
check(g.tag == "dds" and children(g) == ["domain_access_rules"], "governance: <dds> must hold one <domain_access_rules>")
rules = g.find("domain_access_rules")
check(children(rules) == ["domain_rule"], "governance: not one <domain_rule>")
rule = rules.find("domain_rule")
check(children(rule) == ["domains", "allow_unauthenticated_participants", "enable_join_access_control",
                         "discovery_protection_kind", "liveliness_protection_kind", "rtps_protection_kind",
                         "topic_access_rules"], f"governance: domain_rule children {children(rule)}")
domains_ok(rule.find("domains"), "governance")
for tag, value in [("allow_unauthenticated_participants", "false"), ("enable_join_access_control", "true"),
                   ("discovery_protection_kind", "ENCRYPT"), ("liveliness_protection_kind", "ENCRYPT"),
                   ("rtps_protection_kind", "SIGN")]:
    check(rule.findtext(tag) == value, f"governance: {tag} is {rule.findtext(tag)!r}, not {value}")
topics = rule.findall("topic_access_rules/topic_rule")
check(len(topics) == 1 and children(rule.find("topic_access_rules")) == ["topic_rule"], "governance: not one topic_rule")
tr = topics[0]
tr_expected = [("topic_expression", "grf/*"), ("enable_discovery_protection", "true"),
               ("enable_liveliness_protection", "true"), ("enable_read_access_control", "true"),
               ("enable_write_access_control", "true"), ("metadata_protection_kind", "ENCRYPT"),
               ("data_protection_kind", "ENCRYPT")]
check([(c.tag, c.text) for c in tr] == tr_expected, f"governance: topic_rule {[(c.tag, c.text) for c in tr]}")

fmt = "%Y-%m-%dT%H:%M:%S"
now = datetime.datetime.now(datetime.timezone.utc).replace(tzinfo=None)
for name, want in expected.items():
    p = ET.parse(os.path.join(out, name, "permissions.xml")).getroot()
    where = f"{name}/permissions.xml"
    check(p.tag == "dds" and children(p) == ["permissions"], f"{where}: <dds> must hold one <permissions>")
    grants = p.findall("permissions/grant")
    check(len(grants) == 1, f"{where}: {len(grants)} grants, not 1")
    grant = grants[0]
    check(grant.get("name") == f"grf-{name}", f"{where}: grant name {grant.get('name')!r}")
    check(children(grant) == ["subject_name", "validity", "allow_rule", "default"], f"{where}: grant children {children(grant)}")
    check(grant.findtext("default") == "DENY", f"{where}: default is not DENY")
    check(children(grant.find("validity")) == ["not_before", "not_after"], f"{where}: validity children")
    nb = datetime.datetime.strptime(grant.findtext("validity/not_before"), fmt)
    na = datetime.datetime.strptime(grant.findtext("validity/not_after"), fmt)
    # not_before a day back (Fast DDS reads the dates as local time), not_after D days on.
    check(abs((now - nb).total_seconds() - 86400) < 600, f"{where}: not_before {nb} is not a day before now (UTC {now})")
    check(abs((na - now).total_seconds() - days * 86400) < 600, f"{where}: not_after {na} is not {days} days from now (UTC {now})")
    allow = grant.find("allow_rule")
    check(allow[0].tag == "domains", f"{where}: allow_rule does not start with <domains>")
    domains_ok(allow.find("domains"), where)
    got = set()
    for crit in allow[1:]:
        check(crit.tag in ("publish", "subscribe"), f"{where}: unexpected <{crit.tag}>")
        check(set(children(crit)) <= {"topics", "partitions"}, f"{where}: criteria children {children(crit)}")
        ts = [t.text for t in crit.findall("topics/topic")]
        check(ts, f"{where}: a <{crit.tag}> without topics")
        ps = [q.text or "" for q in crit.findall("partitions/partition")] if crit.find("partitions") is not None else [D]
        got |= {(crit.tag, t, q) for t in ts for q in ps}
    if got != want:
        errors.append(f"{where}: grants differ: extra {sorted(got - want)}, missing {sorted(want - got)}")
for e in errors:
    print("FAIL:", e, file=sys.stderr)
sys.exit(1 if errors else 0)
EOF
}

# ---- the full layout for --robots 3 -----------------------------------------------------------
a="$tmp/a"
run_ok "$a" --robots 3
grep -q '7 identities' "$tmp/out.txt" || fail "summary does not say 7 identities: $(cat "$tmp/out.txt")"
check_tree "$a" 3
check_grants "$a" 3 0 0 232 3650 || fail "grants of $a"
[ ! -e "$a/agent-3" ] || fail "$a/agent-3 made for --robots 3"
echo "ok: layout, certificates, keys, signatures, subjects and grants (--robots 3)"

# ---- --monitor-control: exactly grf/control more for the monitor; --domains N; --days ---------
m="$tmp/m"
run_ok "$m" --robots 1 --monitor-control --domains 7 --days 30
check_tree "$m" 1
check_grants "$m" 1 1 7 7 30 || fail "grants with --monitor-control --domains 7 --days 30"
"$PY" - "$a/monitor/permissions.xml" "$m/monitor/permissions.xml" <<'EOF' || fail "--monitor-control does not add exactly publish grf/control"
import sys, xml.etree.ElementTree as ET
def grants(f):
    s = set()
    for c in ET.parse(f).getroot().find("permissions/grant/allow_rule"):
        if c.tag in ("publish", "subscribe"):
            ps = [p.text or "" for p in c.findall("partitions/partition")] or [""]
            s |= {(c.tag, t.text, p) for t in c.findall("topics/topic") for p in ps}
    return s
d = grants(sys.argv[2]) - grants(sys.argv[1])
sys.exit(0 if d == {("publish", "grf/control", "")} and grants(sys.argv[1]) <= grants(sys.argv[2]) else 1)
EOF
echo "ok: --monitor-control, --domains 7, --days 30"

# ---- rerun with --robots 5 keeps the CA and the keys, adds agent-3 and agent-4 ----------------
cp -a "$a/ca" "$tmp/ca.before"
cp "$a/agent-0/key.pem" "$tmp/agent0.key.before"
cp "$a/world/cert.pem" "$tmp/world.cert.before"
run_ok "$a" --robots 5
for f in identity_ca.pem identity_ca.key permissions_ca.pem permissions_ca.key; do
  cmp -s "$a/ca/$f" "$tmp/ca.before/$f" || fail "rerun changed ca/$f"
done
cmp -s "$a/agent-0/key.pem" "$tmp/agent0.key.before" || fail "rerun changed agent-0/key.pem"
cmp -s "$a/world/cert.pem" "$tmp/world.cert.before" || fail "rerun changed world/cert.pem"
grep -q '2 made, 7 kept' "$tmp/out.txt" || fail "rerun summary: $(cat "$tmp/out.txt")"
check_tree "$a" 5
check_grants "$a" 5 0 0 232 3650 || fail "grants after the rerun with --robots 5"
echo "ok: rerun with --robots 5 keeps the CAs and keys, adds agent-3 and agent-4"

# A rerun with other --domains would give the kept identities another governance: refused.
set +e
run "$a" --robots 5 --domains 1-2
rc=$?
set -e
if [ "$rc" != 2 ] || ! grep -q -- '--domains' "$tmp/err.txt"; then fail "rerun with other --domains: exit $rc, $(cat "$tmp/err.txt")"; fi

# ---- --force regenerates everything -----------------------------------------------------------
run_ok "$a" --robots 5 --force
for f in identity_ca.pem identity_ca.key permissions_ca.pem permissions_ca.key; do
  ! cmp -s "$a/ca/$f" "$tmp/ca.before/$f" || fail "--force kept ca/$f"
done
! cmp -s "$a/agent-0/key.pem" "$tmp/agent0.key.before" || fail "--force kept agent-0/key.pem"
check_tree "$a" 5
check_grants "$a" 5 0 0 232 3650 || fail "grants after --force"
echo "ok: --force makes new CAs and keys"

# ---- a second OUT_DIR has its own identity CA -------------------------------------------------
b="$tmp/b"
run_ok "$b" --robots 1
check_tree "$b" 1
! cmp -s "$a/ca/identity_ca.pem" "$b/ca/identity_ca.pem" || fail "two OUT_DIRs share an identity CA"
if openssl verify -CAfile "$a/ca/identity_ca.pem" "$b/world/cert.pem" >/dev/null 2>&1; then
  fail "$b/world/cert.pem verifies against $a's identity CA"
fi
if openssl verify -CAfile "$b/ca/identity_ca.pem" "$a/agent-0/cert.pem" >/dev/null 2>&1; then
  fail "$a/agent-0/cert.pem verifies against $b's identity CA"
fi
if openssl smime -verify -text -CAfile "$a/ca/permissions_ca.pem" -in "$b/world/permissions.p7s" >/dev/null 2>&1; then
  fail "$b/world/permissions.p7s verifies against $a's permissions CA"
fi
echo "ok: a second OUT_DIR has other CAs"

# ---- bad input: exit 2, a message naming the option -------------------------------------------
bad() {  # expected word in the message, arguments...
  local word="$1" rc
  shift
  set +e
  run "$@"
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "grf-security $* exited $rc, not 2"
  grep -q -- "$word" "$tmp/err.txt" || fail "grf-security $*: message '$(cat "$tmp/err.txt")' does not name $word"
  [ "$(wc -l <"$tmp/err.txt")" = 1 ] || fail "grf-security $*: message not one line: $(cat "$tmp/err.txt")"
}
bad --robots "$tmp/bad" --robots 0
bad --robots "$tmp/bad" --robots x
grep -q "'x'" "$tmp/err.txt" || fail "--robots x: message does not name the value"
bad --robots "$tmp/bad" --robots 10001
bad --robots "$tmp/bad" --robots -3
bad --robots "$tmp/bad"
bad --robots "$tmp/bad" --robots
bad --domains "$tmp/bad" --robots 3 --domains 5-2
grep -q "'5-2'" "$tmp/err.txt" || fail "--domains 5-2: message does not name the value"
bad --domains "$tmp/bad" --robots 3 --domains 0-233
bad --domains "$tmp/bad" --robots 3 --domains a-b
bad --days "$tmp/bad" --robots 3 --days 0
bad --swarm "$tmp/bad" --robots 3 --swarm 'a/b'
bad OUT_DIR --robots 3
bad --bogus "$tmp/bad" --robots 3 --bogus
bad "$tmp/c" "$tmp/bad" "$tmp/c" --robots 3
[ ! -e "$tmp/bad" ] || fail "a bad command line made $tmp/bad"
echo "ok: bad input exits 2 naming the option"

echo "PASS: security.credentials"
