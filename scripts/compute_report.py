"""The compute-time part of an mrpb report: the per-call benchmarks of `mrpb bench` (the
database's bench_runs table) beside the closed-loop compute time C of the same planner on the
same test, and the compute-budget study: success and T against the latency at which commands
take effect, for every planner configuration run at several latencies (docs/bench.md)."""
import json
import os

from report_tables import Figure, Table, fmt, pyplot

def has_table(con, name):
    return con.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", (name,)).fetchone() is not None


def newest_bench_rows(con):
    """Per benchmark name and planner build, its newest run."""
    return con.execute(
        "SELECT b.* FROM bench_runs b WHERE b.started = (SELECT max(started) FROM bench_runs o"
        " WHERE o.name = b.name AND o.library_sha256 = b.library_sha256) ORDER BY b.name").fetchall()


def closed_loop_c(con, row):
    """Mean C (ms) of the closed-loop episodes of this planner build and configuration on the test
    (without latency), or None."""
    r = con.execute(
        "SELECT avg(C), count(*) FROM episodes WHERE planner_id = ? AND config_id = ? AND scenario = ?"
        " AND test = ? AND library_sha256 = ? AND json_extract(setup_json, '$.latency') IS NULL",
        (row["planner_id"], row["config_id"], row["scenario"], row["test"], row["library_sha256"])).fetchone()
    return r[0] if r[1] else None


def bench_table(con):
    rows = newest_bench_rows(con)
    if not rows:
        return []
    body = [[r["name"], r["planner_version"], str(r["calls"]), str(r["passes"]), fmt(r["mean_ms"]),
             fmt(r["median_ms"]), fmt(r["p95_ms"]), fmt(r["p99_ms"]), fmt(r["max_ms"]), fmt(closed_loop_c(con, r)),
             r["recorded_outcome"], f'{r["hostname"]}, {r["started"]}'] for r in rows]
    return [Table("compute_time", "Compute time per plan() call (mrpb bench)",
                  ["benchmark", "version", "calls", "passes", "mean ms", "median ms", "p95 ms", "p99 ms", "max ms",
                   "closed-loop C ms", "recorded episode", "measured on"], body,
                  ["Each planner's own recorded episode on the test, replayed through plan() `passes` times; the "
                   "times are over every call of every pass. Closed-loop C is the mean call of this database's "
                   "episodes of the same planner build, configuration and test without latency ('-': none)."])]


def setup_of(setup_json):
    """The episode's setup as a dict; {} for text that is not a JSON object (a damaged or foreign
    database: its episodes then count as without latency)."""
    try:
        setup = json.loads(setup_json)
    except (TypeError, ValueError):
        return {}
    return setup if isinstance(setup, dict) else {}


def latency_of(setup_json):
    """(seconds, label) of an episode's latency; (0, "none") when commands act at once, (None, why)
    when it is not a fixed number."""
    lat = setup_of(setup_json).get("latency")
    if lat is None:
        return 0.0, "none"
    seconds = lat.get("seconds") if isinstance(lat, dict) else None
    if not isinstance(seconds, (int, float)) or lat.get("kind") == "measured":
        return None, "measured"
    scaled = lat.get("kind") == "scaled" and isinstance(lat.get("factor"), (int, float))
    return seconds, f"{1e3 * seconds:g} ms" + (f' (scaled={lat["factor"]:g})' if scaled else "")


def budget_groups(episodes):
    """{(planner, config, setup without latency): {seconds: [episodes]}} for every configuration
    run at two or more deterministic latencies."""
    groups = {}
    for e in episodes:
        seconds, _ = latency_of(e["setup_json"])
        if seconds is None:
            continue
        setup = setup_of(e["setup_json"])
        setup.pop("latency", None)
        key = (e["planner_id"], e["config_id"], json.dumps(setup, sort_keys=True))
        groups.setdefault(key, {}).setdefault(seconds, []).append(e)
    return {k: v for k, v in groups.items() if len(v) >= 2}


def median(sorted_values):
    n = len(sorted_values)
    if n == 0:
        return None
    return sorted_values[n // 2] if n % 2 else 0.5 * (sorted_values[n // 2 - 1] + sorted_values[n // 2])


def level_stats(eps):
    ok = [e for e in eps if e["outcome"] == "success"]
    t = sorted(e["T"] for e in ok if e["T"] is not None)
    return {"n": len(eps), "success": len(ok) / len(eps), "collision": sum(e["outcome"] == "collision" for e in eps)
            / len(eps), "T_mean": sum(t) / len(t) if t else None, "T_median": median(t),
            "d_o": sum(e["d_o"] for e in ok) / len(ok) if ok else None,
            "skipped": sum(e["skipped_periods"] or 0 for e in eps) / len(eps)}


def budget_label(key, groups):
    planner, config, _ = key
    same_planner = [k for k in groups if k[0] == planner]
    return planner if len(same_planner) == 1 else f"{planner}@{config[:6]}"


def budget_table(groups):
    body = []
    for key, levels in groups.items():
        for seconds in sorted(levels):
            s = level_stats(levels[seconds])
            body.append([budget_label(key, groups), latency_of(levels[seconds][0]["setup_json"])[1], str(s["n"]),
                         fmt(100 * s["success"], 1), fmt(100 * s["collision"], 1), fmt(s["T_mean"], 2),
                         fmt(s["T_median"], 2), fmt(s["d_o"], 3), fmt(s["skipped"], 1)])
    return Table("compute_budget", "Compute budget: success and T against the command latency",
                 ["planner", "latency", "episodes", "success %", "collision %", "mean T s", "median T s",
                  "mean d_o m", "skipped periods"], body,
                 ["With latency L the command computed from the observation at t takes effect at t + L; beyond the "
                  "control period the planner is not called in the periods the latency spans (skipped periods, "
                  "per episode). T and d_o are means over successful episodes; all tests of the database count."])


def budget_plot(out, groups):
    plt = pyplot("the compute-budget plot")
    if plt is None:
        return []
    fig, (ax_s, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
    for key, levels in groups.items():
        xs = sorted(levels)
        stats = [level_stats(levels[x]) for x in xs]
        ms = [1e3 * x for x in xs]
        label = budget_label(key, groups)
        ax_s.plot(ms, [100 * s["success"] for s in stats], marker="o", label=label)
        ax_t.plot(ms, [s["T_mean"] for s in stats], marker="o", label=label)
    ax_s.set_xlabel("latency (ms)")
    ax_s.set_ylabel("success (%)")
    ax_s.set_ylim(0, 105)
    ax_t.set_xlabel("latency (ms)")
    ax_t.set_ylabel("mean T over successes (s)")
    ax_s.legend(fontsize=8)
    for ax in (ax_s, ax_t):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    fig.savefig(os.path.join(out, "plots", "compute_budget.png"), dpi=110)
    plt.close(fig)
    return [Figure("Compute budget: success and T against latency", ["compute_budget.png"])]


def write(out, con, episodes, plots):
    """The part's tables and figures (empty when the database has neither benchmarks nor a
    configuration run at several latencies)."""
    items = bench_table(con) if has_table(con, "bench_runs") else []
    groups = budget_groups(episodes)
    if groups:
        items.append(budget_table(groups))
        if plots:
            items += budget_plot(out, groups)
    return items
