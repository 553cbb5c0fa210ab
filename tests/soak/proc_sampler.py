#!/usr/bin/env python3
"""Record the RSS, CPU time and open file descriptors of a process and all its descendants.

Every PERIOD seconds one row per live process goes to OUT (CSV): the wall time since the start,
pid, name (the program's comm), role (world, monitor, agent, launcher, sim, other), VmRSS in kB,
the CPU time used so far (user + system, seconds) and the number of open file descriptors.
The sampler stops when the root process is gone. It reads only /proc; it needs no package.
"""
import argparse
import os
import sys
import time

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def read_stat(pid):
    with open(f"/proc/{pid}/stat") as f:
        text = f.read()
    # comm may hold spaces and parentheses: split at the last ')'
    comm = text[text.index("(") + 1:text.rindex(")")]
    rest = text[text.rindex(")") + 2:].split()
    ppid = int(rest[1])
    utime, stime = int(rest[11]), int(rest[12])
    return comm, ppid, (utime + stime) / CLOCK_TICKS


def read_rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0  # a zombie has no VmRSS


def role_of(comm):
    for prefix, role in (("grf-world", "world"), ("grf-monitor", "monitor"), ("grf-agent", "agent"),
                         ("grf-launch", "launcher"), ("grf-sim", "sim")):
        if comm.startswith(prefix[:15]):  # comm is at most 15 characters
            return role
    return "other"


def descendants(root):
    parent = {}
    info = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        pid = int(entry)
        try:
            comm, ppid, cpu = read_stat(pid)
        except (FileNotFoundError, ProcessLookupError, ValueError):
            continue
        parent[pid] = ppid
        info[pid] = (comm, cpu)
    tree = {root} if root in info else set()
    grew = True
    while grew:
        grew = False
        for pid, ppid in parent.items():
            if ppid in tree and pid not in tree:
                tree.add(pid)
                grew = True
    return {pid: info[pid] for pid in tree}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--root", type=int, required=True, help="pid of the process tree's root")
    parser.add_argument("--period", type=float, default=60.0, help="seconds between samples")
    parser.add_argument("--out", required=True, help="CSV file to write")
    args = parser.parse_args()
    start = time.monotonic()
    with open(args.out, "w") as out:
        out.write("t_s,pid,name,role,rss_kb,cpu_s,fds\n")
        next_at = start
        while True:
            procs = descendants(args.root)
            if not procs:
                break
            now = time.monotonic() - start
            for pid, (comm, cpu) in sorted(procs.items()):
                try:
                    rss = read_rss_kb(pid)
                    fds = len(os.listdir(f"/proc/{pid}/fd"))
                except (FileNotFoundError, ProcessLookupError, PermissionError):
                    continue
                out.write(f"{now:.1f},{pid},{comm},{role_of(comm)},{rss},{cpu:.2f},{fds}\n")
            out.flush()
            next_at += args.period
            while time.monotonic() < next_at:
                time.sleep(min(1.0, max(0.0, next_at - time.monotonic())))
                if not os.path.exists(f"/proc/{args.root}"):
                    break
            if not os.path.exists(f"/proc/{args.root}"):
                break
    return 0


if __name__ == "__main__":
    sys.exit(main())
