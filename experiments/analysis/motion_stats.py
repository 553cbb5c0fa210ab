#!/usr/bin/python3
"""Motion statistics of grf-sim trajectories: how fast robots move, how often the box speed
limit binds, which directions their velocities and velocity changes take.

    motion_stats.py RUN_DIR [RUN_DIR ...]   (each with trajectory.csv from grf-sim --trajectory)

Prints one JSON object per run directory, and the mean over them, with, over every robot and
step (after the first 10 steps):
  speed            mean |v| (m/s)
  box_bound        fraction with max(|vx|, |vy|) >= 0.999 (at the box limit, vmax = 1)
  speed_over_1     fraction with |v| > 1 (only diagonal motion under the box limit gets there)
  cos4_velocity    mean cos(4 theta) of the velocity's direction: +1 along the axes, -1 along
                   the diagonals, 0 for no preference
  step_change      mean |v(t+1) - v(t)| (the length of the accepted move of the chain mean)
  cos4_change      mean cos(4 phi) of the change's direction
"""
import csv
import json
import math
import sys


def stats(run_dir):
    prev = {}
    n = 0
    acc = dict(speed=0.0, box_bound=0.0, speed_over_1=0.0, cos4_velocity=0.0)
    m = 0
    chg = dict(step_change=0.0, cos4_change=0.0)
    with open(f"{run_dir}/trajectory.csv") as f:
        for row in csv.DictReader(f):
            step = int(row["step"])
            rid = int(row["id"])
            vx, vy = float(row["vx"]), float(row["vy"])
            if step >= 10:
                s = math.hypot(vx, vy)
                n += 1
                acc["speed"] += s
                acc["box_bound"] += 1.0 if max(abs(vx), abs(vy)) >= 0.999 else 0.0
                acc["speed_over_1"] += 1.0 if s > 1.0 else 0.0
                if s > 1e-9:
                    acc["cos4_velocity"] += math.cos(4 * math.atan2(vy, vx))
                if rid in prev:
                    dx, dy = vx - prev[rid][0], vy - prev[rid][1]
                    d = math.hypot(dx, dy)
                    m += 1
                    chg["step_change"] += d
                    if d > 1e-9:
                        chg["cos4_change"] += math.cos(4 * math.atan2(dy, dx))
            prev[rid] = (vx, vy)
    out = {k: v / max(n, 1) for k, v in acc.items()}
    out.update({k: v / max(m, 1) for k, v in chg.items()})
    out["samples"] = n
    return out


def main():
    results = {d: stats(d) for d in sys.argv[1:]}
    for d, r in results.items():
        print(json.dumps({"run": d, **{k: round(v, 5) if isinstance(v, float) else v for k, v in r.items()}}))
    keys = [k for k in next(iter(results.values())) if k != "samples"]
    mean = {k: round(sum(r[k] for r in results.values()) / len(results), 5) for k in keys}
    print(json.dumps({"mean_over_runs": mean}))


if __name__ == "__main__":
    main()
