#!/usr/bin/env bash
# Checks deploy/compose without a container engine: docker-compose.yml parses (python3's yaml
# module when present, else a line-based check) and describes a consistent run: a world, a monitor
# and one agent per robot of the scenario, ids 0..N-1 once each, all on the UDP profile and the same
# domain and scenario, the world waiting for the monitor, every program under service.sh with the
# shared sync volume; the Dockerfile builds on Debian 12 with deploy/setup.sh and deploy/build.sh.
# Exit 0 when all holds.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
exec python3 - "$here" "$root" <<'EOF'
import os, re, sys

here, root = sys.argv[1], sys.argv[2]
compose_path = os.path.join(here, "docker-compose.yml")
errors = []
def err(msg): errors.append(msg)

text = open(compose_path).read()
if "\t" in text:
    err("docker-compose.yml contains tabs (YAML forbids them in indentation)")

# .env supplies the defaults compose interpolates.
env = {}
env_path = os.path.join(here, ".env")
if os.path.exists(env_path):
    for line in open(env_path):
        line = line.strip()
        if line and not line.startswith("#") and "=" in line:
            k, v = line.split("=", 1)
            env[k.strip()] = v.strip()
def interpolate(s):
    def sub(m):
        name, default = m.group(1), m.group(3)
        return os.environ.get(name, env.get(name, default or ""))
    s = re.sub(r"(?<!\$)\$\{([A-Za-z_][A-Za-z0-9_]*)(:-([^}]*))?\}", sub, s)
    return s

try:
    import yaml
except ImportError:
    yaml = None

if yaml is not None:
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        print("FAIL: docker-compose.yml does not parse: %s" % e)
        sys.exit(1)
    if not isinstance(doc, dict) or not isinstance(doc.get("services"), dict):
        print("FAIL: docker-compose.yml has no services map")
        sys.exit(1)
    services = doc["services"]
    for name, svc in services.items():
        if not isinstance(svc, dict):
            err("service %s is not a map" % name); continue
        if svc.get("image") != "grf-swarm:latest":
            err("service %s: image %r, expected grf-swarm:latest" % (name, svc.get("image")))
        cmd = svc.get("command")
        if not isinstance(cmd, list) or not all(isinstance(c, str) for c in cmd):
            err("service %s: command must be a list of strings" % name); continue
        if svc.get("stop_signal") != "SIGINT":
            err("service %s: stop_signal should be SIGINT (the processes' clean stop)" % name)
        if "swarm" not in (svc.get("networks") or []):
            err("service %s is not on the swarm network" % name)
    if "swarm" not in (doc.get("networks") or {}):
        err("no top-level swarm network")
    def command_of(name):
        return " ".join(services[name].get("command") or [])
    def env_of(name):
        e = services[name].get("environment") or {}
        if isinstance(e, list):
            e = dict(x.split("=", 1) for x in e)
        return {k: interpolate(str(v)) for k, v in e.items()}
    names = list(services)
    world = [n for n in names if re.search(r"\bgrf-world\b", command_of(n))]
    monitor = [n for n in names if re.search(r"\bgrf-monitor\b", command_of(n))]
    agents = [n for n in names if re.search(r"\bgrf-agent\b", command_of(n))]
    if len(world) != 1: err("expected one grf-world service, found %s" % world)
    if len(monitor) != 1: err("expected one grf-monitor service, found %s" % monitor)
    if not any("build" in services[n] for n in names): err("no service builds the image")
    ids = []
    for a in agents:
        rid = env_of(a).get("GRF_ROBOT_ID")
        m = re.search(r"--id\s+\"?(\d+)", command_of(a))
        if m: rid = m.group(1)
        if rid is None or not str(rid).isdigit():
            err("agent service %s has no robot id" % a)
        else:
            ids.append(int(rid))
    scenarios = set()
    for n in names:
        c, e = command_of(n), env_of(n)
        if "run.transport=udp" not in c: err("service %s does not use the UDP profile (run.transport=udp)" % n)
        if 'run.domain="$$GRF_DOMAIN"' not in c and "run.domain=${GRF_DOMAIN" not in c:
            err("service %s does not take its domain from GRF_DOMAIN" % n)
        if not e.get("GRF_DOMAIN", "").isdigit(): err("service %s: GRF_DOMAIN %r is not a domain id" % (n, e.get("GRF_DOMAIN")))
        if e.get("GRF_FASTDDS_PROFILES") != "/opt/grf-swarm/deploy/fastdds":
            err("service %s: GRF_FASTDDS_PROFILES must name the image's deploy/fastdds" % n)
        scenarios.add(e.get("GRF_SCENARIO"))
    if world and "--monitor" not in command_of(world[0]): err("the world does not wait for the monitor (--monitor)")
    # service.sh: signals passed on, and no container leaves before the world and the monitor are
    # done (their marks in the shared sync volume).
    for role, group in (("world", world), ("monitor", monitor), ("agent", agents)):
        for n in group:
            if not re.search(r"/opt/grf-swarm/deploy/compose/service\.sh %s grf-%s\b" % (role, role), command_of(n)):
                err("service %s does not run grf-%s under deploy/compose/service.sh %s" % (n, role, role))
            if "sync:/sync" not in (services[n].get("volumes") or []):
                err("service %s does not mount the sync volume at /sync" % n)
    if "sync" not in (doc.get("volumes") or {}):
        err("no top-level sync volume")
    if monitor and "/runs" not in " ".join(services[monitor[0]].get("volumes") or []):
        err("the monitor's /runs is not a volume (the outputs would stay in the container)")
    if len(scenarios) != 1 or None in scenarios:
        err("services disagree on GRF_SCENARIO: %s" % scenarios)
    else:
        scen = scenarios.pop()
        prefix = "/opt/grf-swarm/"
        if not scen.startswith(prefix):
            err("scenario %s is not inside the image's /opt/grf-swarm" % scen)
        else:
            host = os.path.join(root, scen[len(prefix):])
            if not os.path.exists(host):
                err("scenario %s does not exist in the repository (%s)" % (scen, host))
            else:
                s = yaml.safe_load(open(host)) or {}
                g = s.get("groups", {}) or {}
                if "sizes" in g: robots = sum(int(x) for x in g["sizes"])
                else: robots = int(g.get("count", 5)) * int(g.get("size", 10))
                if sorted(ids) != list(range(robots)):
                    err("%d robots in %s, but the agent services have ids %s" % (robots, scen, sorted(ids)))
                profile = os.path.join(root, "deploy/fastdds/udp.xml")
                if not os.path.exists(profile): err("deploy/fastdds/udp.xml is missing")
    counts = {env_of(n).get("GRF_AGENTS") for n in names}
    if counts != {str(len(agents))}:
        err("GRF_AGENTS is %s, but there are %d agent services" % (sorted(c or "unset" for c in counts), len(agents)))
    summary = "%d services: %s, %s, %d agents" % (len(names), world, monitor, len(agents))
else:
    # No yaml module: a line-based check of the same essentials.
    lines = text.splitlines()
    if not any(l.startswith("services:") for l in lines): err("no top-level services:")
    svc, inside = [], False
    for l in lines:
        if re.match(r"^[A-Za-z]", l): inside = l.startswith("services:")
        m = re.match(r"^  ([A-Za-z0-9_.-]+):\s*$", l)
        if inside and m: svc.append(m.group(1))
    for need in ("world", "monitor"):
        if need not in svc: err("no %s service" % need)
    agents = [s for s in svc if s.startswith("agent-")]
    ids = sorted(int(s.split("-")[1]) for s in agents)
    if ids != list(range(len(ids))) or not ids: err("agent services are not agent-0..agent-N: %s" % ids)
    for l in lines:
        if l.strip() and not l.lstrip().startswith("#") and (len(l) - len(l.lstrip())) % 2:
            err("odd indentation: %r" % l)
            break
    if "run.transport=udp" not in text: err("the UDP profile is not used")
    summary = "%d services (line-based check, no yaml module)" % len(svc)

# The Dockerfile: Debian 12, the project's setup and build scripts.
df = open(os.path.join(here, "Dockerfile")).read()
if not re.search(r"^FROM\s+debian:(12|bookworm)\b", df, re.M): err("Dockerfile is not FROM debian:12")
for script in ("deploy/compose/service.sh", "deploy/compose/image.sh", "deploy/compose/base-image.sh"):
    if not os.access(os.path.join(root, script), os.X_OK): err("%s is not executable" % script)
for script in ("deploy/setup.sh", "deploy/build.sh"):
    if script not in df: err("Dockerfile does not run %s" % script)
    if not os.access(os.path.join(root, script), os.X_OK): err("%s is not executable" % script)

if errors:
    for e in errors: print("FAIL:", e)
    sys.exit(1)
print("compose ok:", summary)
EOF
