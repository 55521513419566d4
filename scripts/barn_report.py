"""The BARN part of an mrpb report: for the tests that carry BARN's difficulty metrics (the
database's difficulty table, filled from generated barn and pillars worlds), per planner label the
shares of successes, collisions and timeouts and the BARN score, per world set, and plots of score
and success against each difficulty metric (docs/barn.md)."""
import os
import re

from report_tables import Figure, Table, fmt, pyplot

METRICS = [("closest_obstacle", "distance to the closest obstacle (m)"),
           ("average_visibility", "average visibility (m)"),
           ("dispersion", "dispersion"),
           ("characteristic_dimension", "characteristic dimension (m)"),
           ("tortuosity", "tortuosity")]
BINS = 5
SET_NAME = re.compile(r"^(.*)_\d+$")  # barn_f15_s2_07 -> barn_f15_s2


def difficulty_of(con):
    """{(scenario, test): row} of the difficulty table; {} when there is none."""
    if con.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'difficulty'").fetchone() is None:
        return {}
    return {(r["scenario"], r["test"]): r for r in con.execute("SELECT * FROM difficulty")}


def median(values):
    v = sorted(values)
    n = len(v)
    if n == 0:
        return None
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def score(e, name):
    """The episode's BARN score; a failure scores 0 whatever metrics_json holds."""
    s = e["metrics"].get(name)
    return s if e["outcome"] == "success" and isinstance(s, (int, float)) else 0.0


def shares(eps):
    n = len(eps)
    count = lambda *outcomes: sum(e["outcome"] in outcomes for e in eps)
    late = ("timeout", "no_progress", "aborted")  # a robot that gave up stands until the time limit
    return (count("success") / n, count("collision") / n, count(*late) / n,
            1.0 - count("success", "collision", *late) / n)


def protocol_table(eps_of):
    body = []
    for label, eps in eps_of.items():
        ok, hit, late, other = shares(eps)
        body.append([label, str(len(eps)), fmt(100 * ok, 1), fmt(100 * hit, 1), fmt(100 * late, 1),
                     fmt(100 * other, 1), fmt(sum(score(e, "barn_score_2022") for e in eps) / len(eps)),
                     fmt(median([score(e, "barn_score_2022") for e in eps])),
                     fmt(sum(score(e, "barn_score") for e in eps) / len(eps)),
                     fmt(median([score(e, "barn_score") for e in eps]))])
    return Table("barn_protocol", "BARN protocol: outcomes and BARN score per planner",
                 ["label", "episodes", "success %", "collision %", "timeout %", "other %", "mean score [4,8]",
                  "median score [4,8]", "mean score [2,8]", "median score [2,8]"], body,
                 ["Over the tests with BARN difficulty metrics. Timeout counts the time limit, no progress and "
                  "supervision's recoveries exhausted (aborted: the robot would stand until the limit); other is "
                  "every other end (planner error, crash, ...). Score [4,8] is BARN's rule of the "
                  "ICRA 2022 challenge, success x OT / clip(T, 4 OT, 8 OT), OT = reference length / max speed; "
                  "[2,8] the rule since 2023. A failure scores 0."])


def set_table(eps_of):
    sets = sorted({SET_NAME.sub(r"\1", e["scenario"]) for eps in eps_of.values() for e in eps})
    labels = list(eps_of)
    body = []
    for s in sets:
        row = [s]
        for label in labels:
            eps = [e for e in eps_of[label] if SET_NAME.sub(r"\1", e["scenario"]) == s]
            row.append(f'{sum(e["outcome"] == "success" for e in eps)}/{len(eps)}' if eps else "-")
        body.append(row)
    return Table("barn_sets", "BARN protocol: successes per world set", ["set"] + labels, body,
                 ["A set is the scenario name without its number: barn_fFF_sS is fill ratio 0.FF with S smoothing "
                  "iterations; pillars_dDD is DD/10 pillars per square metre."])


def bins_of(values):
    """Equal-count bin edges of the values (at most BINS bins)."""
    v = sorted(values)
    edges = [v[min(len(v) - 1, (len(v) * k) // BINS)] for k in range(BINS)] + [v[-1]]
    return sorted(set(edges))


def binned(eps, key, edges):
    """Per bin: (centre, success share, mean score [4,8]) of the episodes whose metric falls in it."""
    out = []
    for lo, hi in zip(edges, edges[1:]):
        last = hi == edges[-1]
        inside = [e for e in eps if lo <= e["difficulty"][key] and (e["difficulty"][key] < hi or last)]
        if inside:
            out.append((0.5 * (lo + hi), sum(e["outcome"] == "success" for e in inside) / len(inside),
                        sum(score(e, "barn_score_2022") for e in inside) / len(inside)))
    return out


def difficulty_plot(out, eps_of):
    plt = pyplot("the BARN plots")
    if plt is None:
        return []
    fig, axes = plt.subplots(2, len(METRICS), figsize=(4 * len(METRICS), 7), squeeze=False)
    every = [e for eps in eps_of.values() for e in eps]
    for col, (key, title) in enumerate(METRICS):
        edges = bins_of([e["difficulty"][key] for e in every])
        for label, eps in eps_of.items():
            points = binned(eps, key, edges)
            axes[0][col].plot([p[0] for p in points], [100 * p[1] for p in points], marker="o", label=label)
            axes[1][col].plot([p[0] for p in points], [p[2] for p in points], marker="o", label=label)
        axes[0][col].set_title(title, fontsize=9)
        axes[1][col].set_xlabel(title, fontsize=9)
        axes[0][col].set_ylim(0, 105)
        axes[1][col].set_ylim(0, 0.26)
    axes[0][0].set_ylabel("success (%)")
    axes[1][0].set_ylabel("mean BARN score [4,8]")
    axes[0][0].legend(fontsize=7)
    for ax in [a for row in axes for a in row]:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    fig.savefig(os.path.join(out, "plots", "barn_difficulty.png"), dpi=110)
    plt.close(fig)
    return [Figure(f"Success and BARN score against each difficulty metric ({BINS} equal-count bins over all "
                   "episodes; points at the bins' centres)", ["barn_difficulty.png"])]


def write(out, con, episodes, plots):
    """The part's tables and figures; empty when no episode's test has difficulty metrics."""
    difficulty = difficulty_of(con)
    eps_of = {}
    for e in episodes:
        d = difficulty.get((e["scenario"], e["test"]))
        if d is not None:
            e["difficulty"] = d
            eps_of.setdefault(e["label"], []).append(e)
    if not eps_of:
        return []
    items = [protocol_table(eps_of), set_table(eps_of)]
    if plots:
        items += difficulty_plot(out, eps_of)
    return items
