#!/usr/bin/python3
"""Turns grf-experiment results into a Markdown report with SVG figures.

    make_report.py --out REPORT_DIR [--segregation RESULTS_DIR]... [--noise RESULTS_DIR]
                   [--snapshots RESULTS_DIR] [--discussion FILE]

Each RESULTS_DIR is a grf-experiment output folder (aggregate.json, timing.json,
<config>/<method>/curve.csv, <config>/<method>/seed-N/); results from before timing.json existed
keep their times in aggregate.json, which is read instead. Writes REPORT_DIR/README.md and
REPORT_DIR/figures/*.svg.
Runs with Debian's python3 and python3-matplotlib (deploy/setup.sh installs them).
"""
import argparse
import csv
import json
import os
import shutil
import sys

import matplotlib

matplotlib.use("svg")
# Same results, same bytes: no date in the files and fixed element ids.
matplotlib.rcParams["svg.hashsalt"] = "grf-swarm"
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

# The published code's cost, measured on this machine (top-level README, Performance: its GRF,
# 150 robots, 20 000 steps, one thread, 2026-12-24): 25.0 us per robot-step at -O3, 28.0 at -O2.
PUBLISHED_US = (25.0, 28.0)
METHOD_LABELS = {"grf": "GRF", "gradient": "gradient descent (potential)",
                 "gradient-energy": "gradient descent (whole energy)", "global-potential": "global potential",
                 "minimal": "minimal ternary sensor (Mitrano)", "pso-orca": "PSO + ORCA (Inacio)"}
COLOURS = {"grf": "#1f77b4", "gradient": "#d62728", "gradient-energy": "#ff7f0e", "global-potential": "#2ca02c",
           "minimal": "#9467bd", "pso-orca": "#8c564b"}
CONTROLLER_LABELS = {"grf": "GRF sampler", "gradient": "gradient descent", "global-potential": "global potential",
                     "minimal": "minimal (Mitrano et al.)", "pso-orca": "PSO with ORCA (Inacio et al.)"}


def published_cost_line(robot_steps):
    """What a batch's robot-steps would cost the published code on one core."""
    return (f"Robot-steps in this batch: {robot_steps:.3g}; at the published code's {PUBLISHED_US[0]:.1f} to "
            f"{PUBLISHED_US[1]:.1f} us per robot-step on one core (measured here) that is "
            f"{fmt_duration(robot_steps * PUBLISHED_US[0] * 1e-6)} to {fmt_duration(robot_steps * PUBLISHED_US[1] * 1e-6)}.\n")


def load_aggregate(folder):
    path = os.path.join(folder, "aggregate.json")
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        sys.exit(f"make_report: {path}: not found (run grf-experiment first)")
    except json.JSONDecodeError as e:
        sys.exit(f"make_report: {path}:{e.lineno}: invalid JSON: {e.msg}")


def load_timing(folder, agg):
    """The batch's measured times: timing.json (batch wall time, invocations, hosts, and per
    (configuration, method) run time and us per robot-step), or, in results from before it
    existed, the same fields of aggregate.json."""
    path = os.path.join(folder, "timing.json")
    if not os.path.exists(path):
        return {"batch_wall_s": agg["batch_wall_s"], "invocations": agg.get("invocations") or [], "hosts": [],
                "methods": {(c["name"], m["method"]): m for c in agg["configurations"] for m in c["methods"]}}
    try:
        with open(path) as f:
            t = json.load(f)
    except json.JSONDecodeError as e:
        sys.exit(f"make_report: {path}:{e.lineno}: invalid JSON: {e.msg}")
    return {"batch_wall_s": t["batch_wall_s"], "invocations": t["invocations"], "hosts": t.get("hosts", []),
            "methods": {(c["name"], m["method"]): m for c in t["configurations"] for m in c["methods"]}}


def read_curve(folder, config, method):
    path = os.path.join(folder, config, method, "curve.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"make_report: {path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def fmt_interval(d, centre, digits=1):
    if d is None:
        return "-"
    return f"{d[centre]:.{digits}f} [{d['ci_low']:.{digits}f}, {d['ci_high']:.{digits}f}]"


def fmt_duration(seconds):
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.1f} h"


def plot_band(ax, curve, quantity, level, label, colour):
    ax.plot(curve["step"], curve[f"{quantity}_mean"], label=label, color=colour, linewidth=1.2)
    ax.fill_between(curve["step"], curve[f"{quantity}_ci{level}_low"], curve[f"{quantity}_ci{level}_high"],
                    color=colour, alpha=0.25, linewidth=0)


def batch_time(timing):
    """The batch's wall time, with its invocations when it was resumed or run as shards."""
    inv = timing["invocations"]
    hosts = len(timing["hosts"])
    text = f"**{fmt_duration(timing['batch_wall_s'])}**"
    if hosts > 1:
        text += f" (the sum of {len(inv)} invocations on {hosts} hosts)"
    elif len(inv) > 1:
        parts = ", ".join(f"{fmt_duration(i['wall_s'])} ({i['runs_executed']} runs, {i['utc'][:10]})" for i in inv)
        text += f" over {len(inv)} invocations: {parts}"
    return text


def where_timed(timing):
    """Where the batch ran, for the sentence giving its wall time."""
    hosts = len(timing["hosts"])
    return f"on {hosts} hosts" if hosts > 1 else "on this machine (2 cores, 2 runs at a time)"


def parameters_section(agg, lines):
    """Every method's controller parameters, as the runs used them."""
    seen = {}
    for conf in agg["configurations"]:
        for m in conf["methods"]:
            if m.get("parameters") is not None and m["method"] not in seen:
                seen[m["method"]] = m
    if not seen:
        return
    lines.append("Methods and their parameters (the scenario keys each run used; `controller=`, plus the "
                 "method's own `--set` where given):\n")
    lines.append("| method | controller | overrides | parameters |")
    lines.append("|---|---|---|---|")
    for name, m in seen.items():
        params = ", ".join(f"`{kv}`" for kv in m["parameters"])
        overrides = ", ".join(f"`{o}`" for o in m.get("method_overrides", [])) or "-"
        lines.append(f"| {METHOD_LABELS.get(name, name)} | {CONTROLLER_LABELS.get(m['controller'], m['controller'])} | "
                     f"{overrides} | {params} |")
    lines.append("")


def rerun_line(folder, agg):
    """How to redo this batch: the experiment file beside the results, if it is there."""
    experiments = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if not os.path.exists(os.path.join(experiments, agg["experiment"] + ".yaml")):
        return ""
    experiment = f"experiments/{agg['experiment']}.yaml"
    return (f"To run this batch again: `build/experiments/grf-experiment {experiment} --out {folder} --jobs 2` "
            "(the per-run metrics.csv are not committed, so from a fresh clone every run is redone; "
            "an interrupted batch resumes where it stopped).\n")


def segregation_section(folder, figures, lines):
    agg = load_aggregate(folder)
    timing = load_timing(folder, agg)
    seeds = agg["seeds"]
    lines.append(f"## Segregation: {agg['experiment']}\n")
    lines.append(f"Seeds {seeds[0]} to {seeds[1]} for every method and configuration (the same initial state "
                 f"for every method of a seed); `stop_at_groups: {str(agg['stop_at_groups']).lower()}`. "
                 f"Batch wall time {where_timed(timing)}: {batch_time(timing)}.\n")
    lines.append(rerun_line(folder, agg))
    parameters_section(agg, lines)
    total_robot_steps = 0.0
    for conf in agg["configurations"]:
        name = conf["name"]
        methods = conf["methods"]
        robots = max(m["robots"] for m in methods)
        groups = max(m["groups"] for m in methods)
        lines.append(f"### {name}: {robots} robots, {groups} groups\n")
        lines.append("| method | runs | reached the number of groups | min clusters, mean [99 % CI] | "
                     "steps to minimum, median [99 % CI] | steps to the number of groups, median [99 % CI] | "
                     "us per robot-step |")
        lines.append("|---|---|---|---|---|---|---|")
        for m in methods:
            total_robot_steps += m["robot_steps"]
            lines.append(f"| {METHOD_LABELS.get(m['method'], m['method'])} | {m['runs']} | {m['reached_groups']} "
                         f"({100.0 * m['reached_groups'] / max(1, m['runs']):.0f} %) | "
                         f"{fmt_interval(m['min_clusters'], 'mean', 2)} | {fmt_interval(m['steps_to_min'], 'median', 0)} | "
                         f"{fmt_interval(m['steps_to_groups'], 'median', 0)} | "
                         f"{timing['methods'][(name, m['method'])]['us_per_robot_step']:.2f} |")
        cpu = sum(timing["methods"][(name, m["method"])]["run_wall_s_sum"] for m in methods)
        lines.append(f"\nSeeds {seeds[0]} to {seeds[1]} for each method. The runs of this table took "
                     f"{fmt_duration(cpu)} of run time in all (one thread each, two at a time: about "
                     f"{fmt_duration(cpu / 2)} of the batch's wall time); `us per robot-step` is run time over "
                     f"robot-steps, measured beside other work, so it is an upper bound.")
        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        curves = {m["method"]: read_curve(folder, name, m["method"]) for m in methods if m["runs"] > 0}
        last_step = max((c["step"][-1] for c in curves.values()), default=0)
        for m in methods:
            if m["method"] not in curves:
                continue
            curve = curves[m["method"]]
            # With stop_at_groups every run of a fast method may have ended long before the others:
            # its runs keep their last values (as in curve.csv), so its line goes on flat to the end.
            if curve["step"][-1] < last_step:
                curve = {k: v + [last_step if k == "step" else v[-1]] for k, v in curve.items()}
            plot_band(ax, curve, "clusters", 99, METHOD_LABELS.get(m["method"], m["method"]),
                      COLOURS.get(m["method"], "black"))
        ax.axhline(groups, color="grey", linestyle=":", linewidth=1, label="number of groups")
        ax.set_xlabel("step")
        ax.set_yscale("log")  # from N robots down to the number of groups: both ends stay readable
        ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FuncFormatter(
            lambda v, _: f"{v:.0f}" if str(int(round(v)))[0] in "25" else ""))
        ax.set_ylabel("clusters (mean, 99 % CI, log scale)")
        ax.set_title(f"{name}: {robots} robots, {groups} groups")
        ax.legend(fontsize=8)
        fig.tight_layout()
        figure = f"{agg['experiment']}-{name}-clusters.svg"
        fig.savefig(os.path.join(figures, figure), metadata={"Date": None})
        plt.close(fig)
        lines.append(f"\n![mean clusters over steps, {name}](figures/{figure})\n")
    lines.append(published_cost_line(total_robot_steps))


def noise_section(folder, figures, lines):
    agg = load_aggregate(folder)
    timing = load_timing(folder, agg)
    seeds = agg["seeds"]
    where = f"on {len(timing['hosts'])} hosts" if len(timing["hosts"]) > 1 else "(2 cores, 2 runs at a time)"
    lines.append(f"## Flocking under noise: {agg['experiment']}\n")
    lines.append(f"Seeds {seeds[0]} to {seeds[1]} per noise level; mean and 95 % CI over runs. Batch wall time "
                 f"{where}: {batch_time(timing)}.\n")
    lines.append(rerun_line(folder, agg))
    total_robot_steps = sum(c["methods"][0]["robot_steps"] for c in agg["configurations"])
    quantities = [("clusters", "clusters"), ("cohesion", "cohesion: mean same-group distance (m)"),
                  ("velocity_error", "velocity error (m/s)")]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    cmap = plt.get_cmap("viridis")
    confs = agg["configurations"]
    lines.append("| noise configuration | runs | reached the number of groups | final clusters | final cohesion | "
                 "final velocity error |")
    lines.append("|---|---|---|---|---|---|")
    for i, conf in enumerate(confs):
        m = conf["methods"][0]
        if m["runs"] == 0:
            continue
        curve = read_curve(folder, conf["name"], m["method"])
        colour = cmap(i / max(1, len(confs) - 1))
        for ax, (q, label) in zip(axes, quantities):
            plot_band(ax, curve, q, 95, conf["name"], colour)
            ax.set_xlabel("step")
            ax.set_ylabel(label)
        lines.append(f"| {conf['name']} | {m['runs']} | {m['reached_groups']} | {curve['clusters_mean'][-1]:.2f} | "
                     f"{curve['cohesion_mean'][-1]:.3f} | {curve['velocity_error_mean'][-1]:.3f} |")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    figure = f"{agg['experiment']}-noise.svg"
    fig.savefig(os.path.join(figures, figure), metadata={"Date": None})
    plt.close(fig)
    lines.append(f"\n![clusters, cohesion and velocity error per noise level](figures/{figure})\n")
    lines.append(published_cost_line(total_robot_steps))


def snapshot_section(folder, figures, lines):
    agg = load_aggregate(folder)
    lines.append(f"## Snapshots: {agg['experiment']}\n")
    lines.append(rerun_line(folder, agg))
    for conf in agg["configurations"]:
        for m in conf["methods"]:
            run = os.path.join(folder, conf["name"], m["method"], f"seed-{agg['seeds'][0]}")
            shots = sorted((int(f[len("snapshot-"):-4]), f) for f in os.listdir(run)
                           if f.startswith("snapshot-") and f.endswith(".svg"))
            if not shots:
                sys.exit(f"make_report: {run}: no snapshot-<step>.svg (set snapshot_steps in the experiment)")
            lines.append(f"{conf['name']}, {METHOD_LABELS.get(m['method'], m['method'])}, seed {agg['seeds'][0]}, "
                         f"coloured by group:\n")
            cells = []
            for step, f in shots:
                target = f"{agg['experiment']}-{conf['name']}-{m['method']}-{f}"
                shutil.copyfile(os.path.join(run, f), os.path.join(figures, target))
                cells.append(f"![step {step}](figures/{target})")
            lines.append("| " + " | ".join(f"step {s}" for s, _ in shots) + " |")
            lines.append("|" + "---|" * len(shots))
            lines.append("| " + " | ".join(cells) + " |\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True)
    p.add_argument("--segregation", action="append", default=[])
    p.add_argument("--noise", action="append", default=[])
    p.add_argument("--snapshots", action="append", default=[])
    p.add_argument("--discussion", help="Markdown appended after the generated sections")
    p.add_argument("--title", default="grf-swarm: reproduction of Rezeck et al. (ICRA 2021)")
    a = p.parse_args()
    if not (a.segregation or a.noise or a.snapshots):
        p.error("nothing to report: give --segregation, --noise or --snapshots")
    figures = os.path.join(a.out, "figures")
    os.makedirs(figures, exist_ok=True)
    lines = [f"# {a.title}\n",
             "Generated by `experiments/report/make_report.py` from grf-experiment results; "
             "every number below comes from those files. "
             "`experiments/report/regenerate.sh` rebuilds this page and its figures from the committed results; "
             "each section says how to rerun its batch, and any single run is "
             "`build/sim/grf-sim SCENARIO --seed N --set controller=METHOD` (plus the configuration's and "
             "method's `--set` overrides listed).\n"]
    for folder in a.segregation:
        segregation_section(folder, figures, lines)
    for folder in a.noise:
        noise_section(folder, figures, lines)
    for folder in a.snapshots:
        snapshot_section(folder, figures, lines)
    if a.discussion:
        with open(a.discussion) as f:
            lines.append(f.read())
    with open(os.path.join(a.out, "README.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"report written to {os.path.join(a.out, 'README.md')}")


if __name__ == "__main__":
    main()
