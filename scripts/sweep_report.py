#!/usr/bin/env python3
"""The sweep section of an mrpb report: per configuration, the Pareto front, sensitivity.

Usage: sweep_report.py DB --out DIR [--objectives success,T,p_o,C] [--bench-json FILE] [--no-plots]

A planner with several configurations (config_id) in the results database is a sweep. For each,
this writes into DIR: tables/sweep_<planner>.md (success rate and metric means per configuration,
Pareto front, best configuration per objective), csv/sweep_<planner>.csv, one parameter file per
configuration in params/<planner>@<config_id>.yaml (what `mrpb run/suite --params FILE` reads),
plots/sweep_<planner>_<param>.png (each metric against each swept parameter) and
plots/sweep_<planner>_front.png. With --bench-json (Google Benchmark JSON of mrpb_bench's
param_scaling benchmarks) it also writes tables/param_scaling.md, csv/param_scaling.csv and
plots/param_scaling.png: plan() time per call (median and p95) against each cost-driving parameter.

Metrics are the keys of each episode's metrics_json; their units and which way is better (what
the front maximises) come from the database's metric_info table. `report.py` calls write() when
the database holds a sweep; this file can also run on its own.
"""
import argparse
import itertools
import json
import math
import os
import re
import sys

from report_common import load, write_csv
from report_tables import Figure, Part, Table, fmt, markdown, safe_name, write_table_files

DEFAULT_OBJECTIVES = ["success", "T", "p_o", "C"]


class Directions:
    """Units and which way is better, from the database's metric_info; "success" (the share of
    successful episodes, %) is the sweep's own objective."""

    def __init__(self, metrics):
        self.units = {m["name"]: m["unit"] for m in metrics} | {"success": "%"}
        self.maximised = {m["name"] for m in metrics if m["better"] == "higher"} | {"success"}


def metric_of(e, name):
    """A metric of one episode, from its metrics_json (units of metric_info)."""
    v = e["metrics"].get(name)
    return v if isinstance(v, (int, float)) and math.isfinite(v) else None


def mean(vals):
    vals = [v for v in vals if v is not None]
    return sum(vals) / len(vals) if vals else None


def configurations(episodes, planner, metrics):
    """Per config_id: parameters, episode count, success rate (%) and means over successes."""
    by_id = {}
    for e in episodes:
        if e["planner_id"] == planner:
            by_id.setdefault(e["config_id"], []).append(e)
    out = []
    for cid, eps in sorted(by_id.items()):
        ok = [e for e in eps if e["outcome"] == "success"]
        row = {"id": cid, "params": json.loads(eps[0]["params_json"]), "episodes": len(eps),
               "success": 100.0 * len(ok) / len(eps)}
        for m in metrics:
            if m != "success":
                row[m] = mean(metric_of(e, m) for e in ok)
        out.append(row)
    return out


def swept_keys(configs):
    keys = sorted({k for c in configs for k in c["params"]})
    return [k for k in keys if len({c["params"].get(k) for c in configs}) > 1]


def cost(c, objective, directions):
    """What the front minimises: maximised objectives negated, a missing value worst."""
    v = c.get(objective)
    if v is None:
        return math.inf
    return -v if objective in directions.maximised else v


def pareto_front(configs, objectives, directions):
    """The configurations no other one dominates (as good in every objective, better in one)."""
    costs = [[cost(c, o, directions) for o in objectives] for c in configs]

    def dominates(a, b):
        return all(x <= y for x, y in zip(a, b)) and any(x < y for x, y in zip(a, b))

    return [c for c, k in zip(configs, costs) if not any(dominates(o, k) for o in costs if o is not k)]


def best_per_objective(configs, objectives, directions):
    best = {}
    for o in objectives:
        ranked = sorted((c for c in configs if c.get(o) is not None), key=lambda c: (cost(c, o, directions), c["id"]))
        if ranked:
            best[o] = ranked[0]
    return best


def params_file(out, planner, c):
    """A JSON document is YAML: loadParamFile reads {planner, params} as `mrpb sweep` exports it."""
    os.makedirs(os.path.join(out, "params"), exist_ok=True)
    name = safe_name(f"{planner}@{c['id']}") + ".yaml"
    with open(os.path.join(out, "params", name), "w") as f:
        json.dump({"planner": planner, "params": dict(sorted(c["params"].items()))}, f, indent=2)
        f.write("\n")
    return "params/" + name


def as_number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def save_figure(plt, fig, out, name, title, fontsize):
    """Titles, lays out and writes a figure to out/plots/name, then frees it."""
    fig.suptitle(title, fontsize=fontsize)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", name), dpi=100)
    plt.close(fig)


def sensitivity_plots(plt, out, planner, configs, keys, metrics, units):
    """One figure per swept parameter: each metric's configuration means against its values."""
    names = []
    for key in keys:
        values = [c["params"].get(key) for c in configs]
        numeric = all(as_number(v) is not None for v in values)
        levels = sorted(set(values), key=as_number if numeric else str)
        xs = [as_number(v) if numeric else levels.index(v) for v in values]
        cols = min(4, len(metrics))
        rows = math.ceil(len(metrics) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(3.0 * cols, 2.6 * rows), squeeze=False)
        for ax in list(axes.flat)[len(metrics):]:
            ax.axis("off")
        for ax, m in zip(axes.flat, metrics):
            ys = [c.get(m) for c in configs]
            ax.scatter([x for x, y in zip(xs, ys) if y is not None], [y for y in ys if y is not None], s=14, alpha=0.6)
            marginal = [mean(y for v, y in zip(values, ys) if v == level) for level in levels]
            lx = [as_number(l) if numeric else i for i, l in enumerate(levels)]
            ax.plot([x for x, y in zip(lx, marginal) if y is not None], [y for y in marginal if y is not None], "-o",
                    color="C3", ms=3, label="mean per value")
            ax.set_xlabel(key)
            ax.set_title(f"{m} ({units.get(m, '')})", fontsize=9)
            if not numeric:
                ax.set_xticks(range(len(levels)), levels, rotation=30, fontsize=7)
        axes[0][0].legend(fontsize=7)
        name = safe_name(f"sweep_{planner}_{re.sub(r'[^A-Za-z0-9_.-]', '_', key)}") + ".png"
        save_figure(plt, fig, out, name, f"{planner}: sensitivity to {key}", 10)
        names.append(name)
    return names


def front_plot(plt, out, planner, configs, front, objectives, units):
    """Every pair of objectives, the front's configurations highlighted."""
    pairs = list(itertools.combinations(objectives, 2))
    cols = min(3, len(pairs))
    rows = math.ceil(len(pairs) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 3.0 * rows), squeeze=False)
    on_front = {c["id"] for c in front}
    for ax, (a, b) in zip(axes.flat, pairs):
        for group, style in ((False, dict(color="0.6", s=14)), (True, dict(color="C3", s=26, marker="D"))):
            pts = [(c[a], c[b]) for c in configs
                   if (c["id"] in on_front) == group and c.get(a) is not None and c.get(b) is not None]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], label="front" if group else "others", **style)
        ax.set_xlabel(f"{a} ({units.get(a, '')})")
        ax.set_ylabel(f"{b} ({units.get(b, '')})")
    for ax in list(axes.flat)[len(pairs):]:
        ax.axis("off")
    axes[0][0].legend(fontsize=7)
    name = safe_name(f"sweep_{planner}_front") + ".png"
    save_figure(plt, fig, out, name, f"{planner}: Pareto front over {', '.join(objectives)}", 10)
    return name


def sweep_tables(out, planner, configs, keys, metrics, objectives, front, directions):
    files = {c["id"]: params_file(out, planner, c) for c in configs}
    on_front = {c["id"] for c in front}
    header = ["config"] + keys + ["episodes", "success %"] + [f"mean {m}" for m in metrics if m != "success"] + \
             ["front", "params file"]
    body = [[c["id"]] + [str(c["params"].get(k)) for k in keys] + [str(c["episodes"]), fmt(c["success"], 1)] +
            [fmt(c.get(m)) for m in metrics if m != "success"] + ["yes" if c["id"] in on_front else "", files[c["id"]]]
            for c in configs]
    front_body = [r for r in body if r[-2] == "yes"]
    best = best_per_objective(configs, objectives, directions)
    best_header = ["objective", "best", "value"] + keys + ["params file"]
    best_body = [[o, c["id"], fmt(c.get(o))] + [str(c["params"].get(k)) for k in keys] + [files[c["id"]]]
                 for o, c in best.items()]
    name = safe_name(f"sweep_{planner}")
    write_csv(os.path.join(out, "csv", name + ".csv"), header, body)
    sections = [Table(name + "_configs", f"Sweep of {planner}: {len(configs)} configurations "
                                         "(means over successful episodes)", header, body),
                Table(name + "_front", f"Sweep of {planner}: Pareto front over {', '.join(objectives)}", header,
                      front_body),
                Table(name + "_best", f"Sweep of {planner}: best configuration per objective", best_header, best_body)]
    with open(os.path.join(out, "tables", name + ".md"), "w") as f:
        for t in sections:
            f.write(f"## {t.caption}\n\n" + markdown(t.header, t.body) + "\n")
    return sections


def bench_points(bench_json):
    """{(planner, param): [(value, mean ms, p50 ms, p95 ms)]} from the param_scaling benchmarks:
    the median aggregates where the run had repetitions, else every run; errored runs left out.
    The mean per call is the benchmark's time; p50 and p95 (None if absent) are its counters."""
    data = json.load(open(bench_json))
    to_ms = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    runs = data.get("benchmarks", [])
    has_median = any(b.get("aggregate_name") == "median" for b in runs)
    points = {}
    for b in runs:
        if has_median and b.get("aggregate_name") != "median":
            continue
        m = re.match(r"param_scaling/([^/]+)/([^/=]+)=([^/_]+)", b.get("run_name", b["name"]))
        if m and b.get("error_occurred") is not True:
            ms = b["real_time"] * to_ms[b.get("time_unit", "ns")]
            point = (float(m.group(3)), ms, b.get("p50_ms"), b.get("p95_ms"))
            points.setdefault((m.group(1), m.group(2)), []).append(point)
    return {k: sorted(v) for k, v in sorted(points.items())}


def scaling_section(plt, out, bench_json):
    """A table of every point, and one plot per parameter: plan() time against its value, per
    planner that has it the median call (solid), the mean (dotted) and the p95 (dashed). The
    median and p95 show the common and the costly calls of planners that replan now and then
    (OMPL); the mean is what the benchmark times, and on a loaded machine a few preempted calls
    can lift it above the p95."""
    points = bench_points(bench_json)
    header = ["planner", "parameter", "value", "plan() mean ms", "plan() p50 ms", "plan() p95 ms"]
    body = [[p, k, f"{v:g}", fmt(ms), fmt(p50), fmt(p95)] for (p, k), pts in points.items() for v, ms, p50, p95 in pts]
    sections = [Table("param_scaling", "Compute-time scaling: plan() time per cost-driving parameter", header, body)]
    write_csv(os.path.join(out, "csv", "param_scaling.csv"), header, body)
    if plt is None or not points:
        return sections, []
    planners = list(dict.fromkeys(p for p, _ in points))  # as the benchmark file lists them
    order = {p: i for i, p in enumerate(planners)}
    params = sorted({k for _, k in points}, key=lambda k: (min(order[p] for p, q in points if q == k), k))
    cols = min(3, len(params))
    rows = math.ceil(len(params) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    colors = {p: plt.cm.tab10(i % 10) for i, p in enumerate(planners)}
    for ax, key in zip(axes.flat, params):
        having = [p for p in planners if (p, key) in points]
        for p in having:
            pts = points[p, key]
            xs = [pt[0] for pt in pts]
            if all(pt[2] is not None for pt in pts):
                ax.plot(xs, [pt[2] for pt in pts], "-o", ms=4, color=colors[p], label=f"{p} median")
            ax.plot(xs, [pt[1] for pt in pts], ":x", ms=4, color=colors[p], label=f"{p} mean")
            if all(pt[3] is not None for pt in pts):
                ax.plot(xs, [pt[3] for pt in pts], "--", lw=1, color=colors[p], label=f"{p} p95")
        ax.set_xlabel(key, fontsize=9)
        ax.set_ylabel("plan() time per call (ms)", fontsize=8)
        ax.set_ylim(bottom=0)
        ax.set_title(f"{', '.join(having)}: {key}", fontsize=9)
        ax.tick_params(labelsize=8)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(params):]:
        ax.axis("off")
    save_figure(plt, fig, out, "param_scaling.png",
                "Compute-time scaling: plan() time against each cost-driving parameter", 11)
    return sections, [Figure("Compute-time scaling", ["param_scaling.png"])]


def sweep_planners(episodes):
    ids = {}
    for e in episodes:
        ids.setdefault(e["planner_id"], set()).add(e["config_id"])
    return sorted(p for p, c in ids.items() if len(c) > 1)


def write(out, episodes, metric_info, objectives=None, bench_json=None, plots=True):
    """Parameter files, CSV, sweep_<planner>.md and plots of every sweep in `episodes`; returns
    (Tables, Figures) for the report, which writes each table's own files."""
    objectives = objectives or DEFAULT_OBJECTIVES
    check_objectives(metric_info, objectives)
    directions = Directions(metric_info)
    metrics = ["success"] + [m["name"] for m in metric_info if m["paper"]]
    metrics += [o for o in objectives if o not in metrics]
    plt = None
    if plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    for d in ("tables", "csv", "plots"):
        os.makedirs(os.path.join(out, d), exist_ok=True)
    sections, figures = [], []
    for planner in sweep_planners(episodes):
        configs = configurations(episodes, planner, metrics)
        keys = swept_keys(configs)
        front = pareto_front(configs, objectives, directions)
        sections += sweep_tables(out, planner, configs, keys, metrics, objectives, front, directions)
        if plt is not None:
            images = sensitivity_plots(plt, out, planner, configs, keys, metrics, directions.units)
            images.append(front_plot(plt, out, planner, configs, front, objectives, directions.units))
            figures.append(Figure(f"Sweep of {planner}: sensitivity and Pareto front", images))
    if bench_json:
        s, f = scaling_section(plt, out, bench_json)
        sections += s
        figures += f
    return sections, figures


def check_objectives(metric_info, objectives):
    known = {"success"} | {m["name"] for m in metric_info}
    for o in objectives:
        if o not in known:
            sys.exit(f"sweep_report: objective '{o}' is not a metric; known: {', '.join(sorted(known))}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("db")
    ap.add_argument("--out", required=True)
    ap.add_argument("--objectives", default=",".join(DEFAULT_OBJECTIVES))
    ap.add_argument("--bench-json", default="")
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args()
    _, episodes, metric_info = load(a.db)
    if not sweep_planners(episodes) and not a.bench_json:
        sys.exit(f"sweep_report: {a.db}: no planner has several configurations")
    tables, _ = write(a.out, episodes, metric_info, a.objectives.split(","), a.bench_json, not a.no_plots)
    write_table_files(a.out, [Part("Sweeps", "", tables)])
    for t in tables:
        print(f"{t.caption}: {len(t.body)} rows")


if __name__ == "__main__":
    main()
