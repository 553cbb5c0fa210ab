#!/usr/bin/python3
"""The proposal study (issue 13, point 8): how the proposals' draws change how fast GRF
segregates, from grf-experiment results folders (experiments/fig3-proposals.yaml and its
control, fig3-proposals-control.yaml); their configurations are put side by side.

    proposal_study.py RESULTS_DIR... [--markdown OUT.md] [--json OUT.json]

Per configuration and method, over its seeds:
  reached       runs reaching the number of groups G within the run's steps, with a Wilson
                95 % interval
  median_steps  median first step at G (a run that never got there counts as beyond every
                step), with a bootstrap 95 % interval (2000 resamples, fixed seed)
  early         median first step at 2G clusters (the gathering phase)
  late          median steps from the first step at G+1 clusters to the first at G (the last
                merge), over the runs that reached G
and, for every pair of methods of a configuration, a two-sided Mann-Whitney U test of the
steps to G (ties, and runs that never reached G, share ranks), with its normal approximation,
and, over the seeds both ran (the same seed is the same initial state), a sign test of which
reached G sooner and McNemar's exact test of the seeds where only one reached it.

Folders may hold the same configuration and method: their seeds are pooled (a seed in two
folders must have the same summary in both). The phases (2G, the last merge) are read from
the runs' metrics.csv, which is not committed: a method with a run without one shows "-".
"""
import argparse
import csv
import json
import math
import os
import random


def wilson(k, n, z=1.96):
    if n == 0:
        return (0.0, 0.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (c - h, c + h)


def median(xs):
    s = sorted(xs)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def bootstrap_median(xs, rng, reps=2000):
    meds = sorted(median([rng.choice(xs) for _ in xs]) for _ in range(reps))
    return (meds[int(0.025 * reps)], meds[int(0.975 * reps) - 1])


def mann_whitney(a, b):
    pooled = sorted([(x, 0) for x in a] + [(x, 1) for x in b])
    ranks = [0.0] * len(pooled)
    i = 0
    ties = 0.0
    while i < len(pooled):
        j = i
        while j + 1 < len(pooled) and pooled[j + 1][0] == pooled[i][0]:
            j += 1
        r = 0.5 * (i + j) + 1
        for k in range(i, j + 1):
            ranks[k] = r
        t = j - i + 1
        ties += t ** 3 - t
        i = j + 1
    n1, n2 = len(a), len(b)
    r1 = sum(r for r, (_, g) in zip(ranks, pooled) if g == 0)
    u1 = r1 - n1 * (n1 + 1) / 2
    mu = n1 * n2 / 2
    n = n1 + n2
    sigma = math.sqrt(n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))))
    z = (u1 - mu) / sigma if sigma > 0 else 0.0
    p = math.erfc(abs(z) / math.sqrt(2))
    return u1, z, p


def first_steps(metrics_csv, groups):
    """First step at <= 2G, <= G+1 and <= G clusters (None when never)."""
    at = {"early": None, "g1": None, "g": None}
    with open(metrics_csv) as f:
        for row in csv.DictReader(f):
            step, c = int(row["step"]), int(row["clusters"])
            if at["early"] is None and c <= 2 * groups:
                at["early"] = step
            if at["g1"] is None and c <= groups + 1:
                at["g1"] = step
            if at["g"] is None and c <= groups:
                at["g"] = step
                break
    return at


def binomial_two_sided(k, n):
    """Exact two-sided p of k successes in n fair trials (the sign test, McNemar's test)."""
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(0, min(k, n - k) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def paired(a, b):
    """Seed by seed (the same initial state): on how many seeds a reached G sooner than b and
    the reverse (a run that never got there counts as later than any that did; two that never
    did, or the same step, are a tie), with the sign test's p; and the seeds where only one
    reached G, with McNemar's exact p."""
    common = sorted(set(a) & set(b))
    a_first = sum(1 for s in common if a[s] < b[s])
    b_first = sum(1 for s in common if b[s] < a[s])
    only_a = sum(1 for s in common if a[s][0] == 0 and b[s][0] == 1)
    only_b = sum(1 for s in common if b[s][0] == 0 and a[s][0] == 1)
    return {
        "seeds": len(common),
        "a_sooner": a_first,
        "b_sooner": b_first,
        "sign_p": binomial_two_sided(a_first, a_first + b_first),
        "only_a_reached": only_a,
        "only_b_reached": only_b,
        "mcnemar_p": binomial_two_sided(only_a, only_a + only_b),
    }


def configurations(folders):
    """(name, [folders]) of every configuration in the results folders, in name order."""
    found = {}
    for results in folders:
        for conf in sorted(os.listdir(results)):
            cdir = os.path.join(results, conf)
            if not os.path.isdir(cdir) or conf == "batches":
                continue
            found.setdefault(conf, []).append(cdir)
    return sorted(found.items())


def method_runs(cdirs, method):
    """seed -> run folder of a method over every results folder. A seed run in two folders
    (a batch repeating another's seeds) must have the same summary there: the same bits."""
    runs = {}
    for cdir in cdirs:
        mdir = os.path.join(cdir, method)
        if not os.path.isdir(mdir):
            continue
        for d in os.listdir(mdir):
            if not d.startswith("seed-") or d.endswith(".partial"):
                continue
            seed = int(d[len("seed-"):])
            path = os.path.join(mdir, d)
            if seed in runs:
                mine, theirs = (json.load(open(os.path.join(p, "summary.json"))) for p in (path, runs[seed]))
                for k in ("steps", "first_step_at_groups", "final"):
                    if mine.get(k) != theirs.get(k):
                        raise SystemExit(f"proposal_study.py: {method} seed {seed} differs between {path} and "
                                         f"{runs[seed]} ({k})")
                continue
            runs[seed] = path
    return runs


def study(folders):
    rng = random.Random(13)
    out = {}
    for conf, cdirs in configurations(folders):
        out[conf] = {}
        steps_by_method, keyed_by_method = {}, {}
        methods = sorted({m for c in cdirs for m in os.listdir(c) if os.path.isdir(os.path.join(c, m))})
        for method in methods:
            runs = method_runs(cdirs, method)
            steps, early, late, reached = [], [], [], 0
            keyed = {}
            limit = None
            # The phases need every run's metrics.csv (not committed): without them, only the
            # steps to G, from the summaries.
            with_metrics = all(os.path.exists(os.path.join(p, "metrics.csv")) for p in runs.values())
            for seed in sorted(runs):
                path = runs[seed]
                summary = json.load(open(os.path.join(path, "summary.json")))
                if summary.get("interrupted"):
                    continue
                groups = summary["groups"]
                first = summary.get("first_step_at_groups")
                if first is not None:
                    reached += 1
                    steps.append(first)
                    keyed[seed] = (0, first)
                else:
                    # A run that never got there ran to the scenario's step limit.
                    limit = summary["steps"]
                    steps.append(limit + 1)
                    keyed[seed] = (1, 0)
                if with_metrics:
                    at = first_steps(os.path.join(path, "metrics.csv"), groups)
                    early.append(at["early"] if at["early"] is not None else summary["steps"] + 1)
                    if first is not None and at["g1"] is not None:
                        late.append(first - at["g1"])
            n = len(steps)
            if n == 0:
                continue
            steps_by_method[method] = steps
            keyed_by_method[method] = keyed
            lo, hi = wilson(reached, n)
            mlo, mhi = bootstrap_median(steps, rng)
            out[conf][method] = {
                "runs": n,
                "seeds": [min(keyed), max(keyed)],
                "reached": reached,
                "reached_fraction": reached / n,
                "reached_ci95": [lo, hi],
                "median_steps": median(steps),
                "median_steps_ci95": [mlo, mhi],
                "median_early_2g": median(early) if early else None,
                "median_late_merge": median(late) if late else None,
                "step_limit": limit,
            }
        names = sorted(steps_by_method)
        tests, pairs = [], []
        for i in range(len(names)):
            for j in range(i + 1, len(names)):
                u, z, p = mann_whitney(steps_by_method[names[i]], steps_by_method[names[j]])
                tests.append({"a": names[i], "b": names[j], "u": u, "z": z, "p": p})
                pairs.append({"a": names[i], "b": names[j], **paired(keyed_by_method[names[i]], keyed_by_method[names[j]])})
        out[conf]["_mann_whitney"] = tests
        out[conf]["_paired"] = pairs
    return out


def late(r):
    return "-" if r["median_late_merge"] is None else f"{r['median_late_merge']:.0f}"


def early(r, fmt):
    return "-" if r["median_early_2g"] is None else fmt(r["median_early_2g"])


def markdown(res):
    lines = []
    for conf, methods in res.items():
        lines.append(f"### {conf}\n")
        lines.append("| method | runs | reached G | 95 % CI | median steps to G | 95 % CI | median steps to 2G | median last merge (G+1 to G) |")
        lines.append("|---|---:|---:|---|---:|---|---:|---:|")
        for m, r in methods.items():
            if m.startswith("_"):
                continue
            lim = r["step_limit"]
            fmt = lambda s: f"> {lim}" if lim is not None and s > lim else f"{s:.0f}"
            lines.append(
                f"| {m} | {r['runs']} | {r['reached']} ({100 * r['reached_fraction']:.0f} %) | "
                f"{100 * r['reached_ci95'][0]:.0f}-{100 * r['reached_ci95'][1]:.0f} % | {fmt(r['median_steps'])} | "
                f"{fmt(r['median_steps_ci95'][0])}-{fmt(r['median_steps_ci95'][1])} | {early(r, fmt)} | "
                f"{late(r)} |")
        for t in methods.get("_mann_whitney", []):
            lines.append(f"\nMann-Whitney, steps to G, {t['a']} vs {t['b']}: z = {t['z']:.2f}, p = {t['p']:.3f}")
        for t in methods.get("_paired", []):
            lines.append(
                f"\nSeed by seed ({t['seeds']} common seeds), {t['a']} vs {t['b']}: sooner at G on {t['a_sooner']} "
                f"against {t['b_sooner']} (sign test p = {t['sign_p']:.3f}); only one reached G on {t['only_a_reached']} "
                f"against {t['only_b_reached']} (McNemar p = {t['mcnemar_p']:.3f})")
        lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results", nargs="+")
    ap.add_argument("--markdown")
    ap.add_argument("--json")
    a = ap.parse_args()
    res = study(a.results)
    md = markdown(res)
    print(md)
    if a.markdown:
        open(a.markdown, "w").write(md + "\n")
    if a.json:
        json.dump(res, open(a.json, "w"), indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
