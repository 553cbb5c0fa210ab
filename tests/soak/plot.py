#!/usr/bin/env python3
"""Plot a soak's samples (proc_sampler.py's CSV) and state the memory trend.

Writes OUT.svg (RSS, CPU and open file descriptors of every process over time: the world, the
monitor, the launcher or grf-sim each as a line, the agents as their median and maximum) and
OUT.json: per role, the RSS at the end of the warm-up and at the end, the slope of a least-squares
line through the RSS after the warm-up (kB per hour; for the agents the median and the largest
of their slopes), the mean CPU (% of one core) and the range of open descriptors.
Needs python3-matplotlib (Debian).
"""
import argparse
import csv
import json
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def slope_per_hour(points):
    if len(points) < 2:
        return 0.0
    ts = [p[0] for p in points]
    vs = [p[1] for p in points]
    mt, mv = statistics.fmean(ts), statistics.fmean(vs)
    den = sum((t - mt) ** 2 for t in ts)
    if den == 0:
        return 0.0
    return sum((t - mt) * (v - mv) for t, v in zip(ts, vs)) / den * 3600.0


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("samples")
    parser.add_argument("out", help="output path without extension")
    parser.add_argument("--title", default="soak")
    parser.add_argument("--warmup-fraction", type=float, default=0.2,
                        help="leading part of the run left out of the slopes (default 0.2)")
    args = parser.parse_args()

    series = defaultdict(list)  # pid -> [(t, rss_kb, cpu_s, fds)]
    role = {}
    with open(args.samples) as f:
        for row in csv.DictReader(f):
            pid = int(row["pid"])
            role[pid] = row["role"]
            series[pid].append((float(row["t_s"]), int(row["rss_kb"]), float(row["cpu_s"]), int(row["fds"])))
    if not series:
        print(f"{args.samples}: no samples", file=sys.stderr)
        return 1
    end = max(s[-1][0] for s in series.values())
    warm = end * args.warmup_fraction

    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    summary = {"title": args.title, "duration_s": end, "warmup_s": warm, "samples": sum(map(len, series.values())),
               "processes": len(series), "roles": {}}
    by_role = defaultdict(list)
    for pid, s in series.items():
        by_role[role[pid]].append(pid)

    for r, pids in sorted(by_role.items()):
        slopes, cpus, fds, first, last = [], [], [], [], []
        for pid in pids:
            s = series[pid]
            after = [(t, rss) for t, rss, _, _ in s if t >= warm]
            slopes.append(slope_per_hour(after))
            if len(s) >= 2 and s[-1][0] > s[0][0]:
                cpus.append(100.0 * (s[-1][2] - s[0][2]) / (s[-1][0] - s[0][0]))
            fds += [x[3] for x in s]
            if after:
                first.append(after[0][1])
                last.append(after[-1][1])
        entry = {"processes": len(pids),
                 "rss_kb_after_warmup_median": statistics.median(first) if first else None,
                 "rss_kb_at_end_median": statistics.median(last) if last else None,
                 "rss_slope_kb_per_h_median": statistics.median(slopes),
                 "rss_slope_kb_per_h_max": max(slopes),
                 "cpu_percent_mean": statistics.fmean(cpus) if cpus else None,
                 "fds_min": min(fds), "fds_max": max(fds)}
        summary["roles"][r] = entry

        def draw(ax, index, scale, label):
            if len(pids) == 1:
                s = series[pids[0]]
                ax.plot([x[0] / 60 for x in s], [x[index] * scale for x in s], label=label)
                return
            times = sorted({x[0] for pid in pids for x in series[pid]})
            at = {pid: {x[0]: x for x in series[pid]} for pid in pids}
            med, top = [], []
            for t in times:
                vals = [at[pid][t][index] * scale for pid in pids if t in at[pid]]
                med.append(statistics.median(vals))
                top.append(max(vals))
            ax.plot([t / 60 for t in times], med, label=f"{label} (median of {len(pids)})")
            ax.plot([t / 60 for t in times], top, linestyle="--", label=f"{label} (max)")

        draw(axes[0], 1, 1 / 1024, r)
        draw(axes[2], 3, 1, r)
        # CPU: per-interval % of one core
        if len(pids) == 1:
            s = series[pids[0]]
            axes[1].plot([b[0] / 60 for b in s[1:]],
                         [100 * (b[2] - a[2]) / (b[0] - a[0]) for a, b in zip(s, s[1:])], label=r)
        else:
            per = defaultdict(list)
            for pid in pids:
                s = series[pid]
                for a, b in zip(s, s[1:]):
                    per[b[0]].append(100 * (b[2] - a[2]) / (b[0] - a[0]))
            ts = sorted(per)
            axes[1].plot([t / 60 for t in ts], [statistics.median(per[t]) for t in ts], label=f"{r} (median)")

    axes[0].set_ylabel("RSS (MiB)")
    axes[1].set_ylabel("CPU (% of a core)")
    axes[2].set_ylabel("open fds")
    axes[2].set_xlabel("minutes")
    axes[0].set_title(args.title)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(args.out + ".svg")
    with open(args.out + ".json", "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    print(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
