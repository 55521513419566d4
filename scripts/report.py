#!/usr/bin/env python3
"""Turns an mrpb results database into the MRPB 1.0 paper's tables and plots.

Usage: report.py DB --out DIR [--maps MAPSDIR]

Writes into DIR: tables/*.md and *.tex (paper tables II static, III partially unknown, IV
dynamic; a summary table; an extras table), csv/episodes.csv and csv/calls.csv, plots/*.png
(trajectories over the map per test, v and omega over time, metric box plots, compute-time
distributions) and index.html, which shows it all without a server.

`mrpb report` calls this after exporting each scenario's ground-truth map into MAPSDIR as
<scenario>.pgm + <scenario>.json (resolution, origin). Plots need matplotlib; tables do not.

Paper tables: one row per (scenario, test) in natural test order (test2 before test10), each
planner's lowest seed, "-" where the episode did not succeed, and in bold the best value of each
metric in the row as shown (ties at the shown precision are all bold). C is shown in ms; the CSV
keeps the database's C in s and adds C_ms. tests/e2e/report checks every cell against the database.
"""
import argparse
import csv
import html
import json
import math
import os
import re
import sqlite3
import sys

PAPER = [  # (column, header, unit, best, digits in the paper tables)
    ("d_o", "d_o", "m", max, 3),
    ("p_o", "p_o", "%", min, 2),
    ("T", "T", "s", min, 2),
    ("C_ms", "C", "ms", min, 2),  # the database keeps C in s
    ("f_ps", "f_ps", "m^2", min, 3),
    ("f_vs", "f_vs", "m/s^2", min, 3),
    ("S", "S", "m", min, 2),
]
FAMILIES = [
    ("static", "Table II: static scenarios"),
    ("partially_unknown", "Table III: partially unknown scenarios"),
    ("dynamic", "Table IV: dynamic scenarios"),
]
EXTRAS = ["f_as", "jerk", "angle_over_length", "mean_clearance", "C_p95", "C_max", "deadline_misses",
          "path_length_ratio", "spl", "barn_score", "closest_person", "personal_space_time_045",
          "personal_space_time_12", "min_ttc"]


def load(db):
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    episodes = [dict(r) for r in con.execute("SELECT * FROM episodes")]
    for e in episodes:
        e["metrics"] = json.loads(e["metrics_json"])
        e["C_ms"] = None if e["C"] is None else e["C"] * 1000.0  # reported in ms, as the paper
    episodes.sort(key=lambda e: (e["scenario"], natural_key(e["test"]), e["planner_id"], e["config_id"], e["seed"]))
    return con, episodes


def natural_key(text):
    """test2 before test10."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


def planner_label(e, multi_config):
    return f'{e["planner_id"]}@{e["config_id"][:6]}' if multi_config.get(e["planner_id"]) else e["planner_id"]


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}f}"


def family_rows(episodes, family, labels):
    """Rows (scenario, test) -> {label: episode} for the family, lowest seed per cell, in
    scenario and natural test order (episodes come sorted so)."""
    rows = {}
    for e in episodes:
        if e["family"] != family:
            continue
        cell = rows.setdefault((e["scenario"], e["test"]), {})
        cell.setdefault(labels[id(e)], e)
    return rows


def paper_cell(e, col, digits):
    """The paper's cell: the value as shown, "-" where the planner did not reach the goal."""
    if e is None or e["outcome"] != "success" or e[col] is None:
        return "-"
    return fmt(e[col], digits)


def paper_table(rows, planners, bold):
    """Header and body cells of one paper table; `bold` wraps the best value of each metric in a
    row, compared as shown (values equal at the shown precision are all best)."""
    header = ["scenario", "test"] + [f"{p} {h} ({u})" for p in planners for _, h, u, _, _ in PAPER]
    body = []
    for (scenario, test), cell in rows.items():
        texts = {(p, col): paper_cell(cell.get(p), col, digits) for p in planners for col, _, _, _, digits in PAPER}
        best = {}
        for col, _, _, pick, _ in PAPER:
            shown = [float(texts[p, col]) for p in planners if texts[p, col] != "-"]
            best[col] = pick(shown) if shown else None
        line = [scenario, test]
        for p in planners:
            for col, _, _, _, _ in PAPER:
                text = texts[p, col]
                line.append(bold(text) if len(planners) > 1 and text != "-" and float(text) == best[col] else text)
        body.append(line)
    return header, body


def markdown(header, body):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(out) + "\n"


def latex(header, body, caption):
    esc = lambda s: s.replace("_", r"\_").replace("%", r"\%").replace("^2", r"$^2$")
    out = [r"\begin{table}[t]", r"\centering", r"\caption{" + esc(caption) + "}",
           r"\begin{tabular}{" + "l" * 2 + "r" * (len(header) - 2) + "}", r"\hline",
           " & ".join(esc(h) for h in header) + r" \\", r"\hline"]
    out += [" & ".join(esc(c) for c in r) + r" \\" for r in body]
    out += [r"\hline", r"\end{tabular}", r"\end{table}"]
    return "\n".join(out) + "\n"


def summary_table(episodes, planners, labels):
    header = ["planner", "episodes", "success %"] + [f"mean {h} ({u})" for _, h, u, _, _ in PAPER]
    body = []
    for p in planners:
        eps = [e for e in episodes if labels[id(e)] == p]
        ok = [e for e in eps if e["outcome"] == "success"]
        line = [p, str(len(eps)), fmt(100.0 * len(ok) / len(eps) if eps else None, 1)]
        for col, _, _, _, _ in PAPER:
            vals = [e[col] for e in ok if e[col] is not None]
            line.append(fmt(sum(vals) / len(vals) if vals else None))
        body.append(line)
    return header, body


def outcome_table(episodes, planners, labels):
    outcomes = sorted({e["outcome"] for e in episodes})
    header = ["planner"] + outcomes
    body = [[p] + [str(sum(1 for e in episodes if labels[id(e)] == p and e["outcome"] == o)) for o in outcomes]
            for p in planners]
    return header, body


def extras_table(episodes, labels):
    header = ["planner", "scenario", "test", "outcome"] + EXTRAS
    body = [[labels[id(e)], e["scenario"], e["test"], e["outcome"]] + [fmt(e["metrics"].get(k)) for k in EXTRAS]
            for e in episodes]
    return header, body


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_tables(out, episodes, planners, labels):
    os.makedirs(os.path.join(out, "tables"), exist_ok=True)
    sections = []
    for family, caption in FAMILIES:
        rows = family_rows(episodes, family, labels)
        if not rows:
            continue
        md_h, md_b = paper_table(rows, planners, lambda s: f"**{s}**")
        tex_h, tex_b = paper_table(rows, planners, lambda s: r"\textbf{" + s + "}")
        name = f"table_{family}"
        open(os.path.join(out, "tables", name + ".md"), "w").write(f"## {caption}\n\n" + markdown(md_h, md_b))
        open(os.path.join(out, "tables", name + ".tex"), "w").write(latex(tex_h, tex_b, caption))
        sections.append((caption, md_h, md_b))
    for name, caption, (h, b) in [("summary", "Summary: success rate and means over successful episodes",
                                   summary_table(episodes, planners, labels)),
                                  ("outcomes", "Outcomes per planner", outcome_table(episodes, planners, labels)),
                                  ("extras", "Extra metrics per episode", extras_table(episodes, labels))]:
        open(os.path.join(out, "tables", name + ".md"), "w").write(f"## {caption}\n\n" + markdown(h, b))
        open(os.path.join(out, "tables", name + ".tex"), "w").write(latex(h, b, caption))
        sections.append((caption, h, b))
    return sections


def write_csvs(out, con, episodes, labels):
    os.makedirs(os.path.join(out, "csv"), exist_ok=True)
    cols = [k for k in episodes[0].keys() if k != "metrics"] if episodes else []
    write_csv(os.path.join(out, "csv", "episodes.csv"), cols + ["label"],
              [[e[k] for k in cols] + [labels[id(e)]] for e in episodes])
    cur = con.execute("SELECT e.key, c.* FROM calls c JOIN episodes e ON e.id = c.episode_id ORDER BY c.episode_id, c.i")
    write_csv(os.path.join(out, "csv", "calls.csv"), [d[0] for d in cur.description], cur.fetchall())


def calls_of(con, episode_id):
    return con.execute("SELECT t, x, y, v, omega, c FROM calls WHERE episode_id = ? ORDER BY i", (episode_id,)).fetchall()


def read_map(maps, scenario):
    from pgm import read_pgm  # needs numpy, as the plots do
    meta_file = os.path.join(maps, scenario + ".json")
    if not maps or not os.path.exists(meta_file):
        return None
    meta = json.load(open(meta_file))
    img = read_pgm(os.path.join(maps, scenario + ".pgm"))
    h, w = img.shape
    extent = [meta["origin_x"], meta["origin_x"] + w * meta["resolution"],
              meta["origin_y"], meta["origin_y"] + h * meta["resolution"]]
    return img, extent


def write_plots(out, con, episodes, planners, labels, maps):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("report: matplotlib not found, skipping plots", file=sys.stderr)
        return []
    pdir = os.path.join(out, "plots")
    os.makedirs(pdir, exist_ok=True)
    colors = {p: plt.cm.tab10(i % 10) for i, p in enumerate(planners)}
    figures = []
    tests = {}
    for e in episodes:
        tests.setdefault((e["scenario"], e["test"]), []).append(e)
    for (scenario, test), eps in tests.items():
        base = f"{scenario}__{test}".replace("/", "_").replace(" ", "_")
        fig, ax = plt.subplots(figsize=(6, 6))
        m = read_map(maps, scenario)
        if m is not None:
            ax.imshow(m[0], cmap="gray", extent=m[1], origin="upper", vmin=0, vmax=255)
        for e in eps:
            rows = calls_of(con, e["id"])
            if rows:
                ax.plot([r[1] for r in rows], [r[2] for r in rows], color=colors[labels[id(e)]], lw=1.2,
                        label=f'{labels[id(e)]} ({e["outcome"]})')
                ax.plot(rows[0][1], rows[0][2], "go", ms=5)
        ax.set_title(f"{scenario} / {test}")
        ax.set_aspect("equal")
        ax.legend(fontsize=7, loc="best")
        fig.tight_layout()
        fig.savefig(os.path.join(pdir, base + "_trajectories.png"), dpi=110)
        plt.close(fig)
        fig, axes = plt.subplots(2, 1, figsize=(7, 4.5), sharex=True)
        for e in eps:
            rows = calls_of(con, e["id"])
            t0 = rows[0][0] if rows else 0.0
            axes[0].plot([r[0] - t0 for r in rows], [r[3] for r in rows], color=colors[labels[id(e)]], label=labels[id(e)])
            axes[1].plot([r[0] - t0 for r in rows], [r[4] for r in rows], color=colors[labels[id(e)]])
        axes[0].set_ylabel("v (m/s)")
        axes[1].set_ylabel("omega (rad/s)")
        axes[1].set_xlabel("t (s)")
        axes[0].legend(fontsize=7)
        axes[0].set_title(f"{scenario} / {test}: velocities")
        fig.tight_layout()
        fig.savefig(os.path.join(pdir, base + "_velocities.png"), dpi=110)
        plt.close(fig)
        figures.append((f"{scenario} / {test}", [base + "_trajectories.png", base + "_velocities.png"]))
    fig, axes = plt.subplots(2, 4, figsize=(14, 6))
    for ax, (col, h, u, _, _) in zip(axes.flat, PAPER):
        data = [[e[col] for e in episodes if labels[id(e)] == p and e["outcome"] == "success" and e[col] is not None]
                for p in planners]
        ax.boxplot(data, labels=planners)
        ax.set_title(f"{h} ({u})")
        ax.tick_params(axis="x", labelrotation=30, labelsize=7)
    ok = [[e for e in episodes if labels[id(e)] == p] for p in planners]
    axes.flat[7].bar(planners, [100.0 * sum(e["outcome"] == "success" for e in es) / max(1, len(es)) for es in ok],
                     color=[colors[p] for p in planners])
    axes.flat[7].set_title("success (%)")
    axes.flat[7].tick_params(axis="x", labelrotation=30, labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(pdir, "metrics.png"), dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(7, 4))
    for p in planners:
        cs = [r[0] * 1000.0 for e in episodes if labels[id(e)] == p
              for r in con.execute("SELECT c FROM calls WHERE episode_id = ?", (e["id"],))]
        if cs:
            ax.hist(cs, bins=60, histtype="step", color=colors[p], label=p)
    ax.set_xlabel("compute time per plan() call (ms)")
    ax.set_ylabel("calls")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(pdir, "compute_time.png"), dpi=110)
    plt.close(fig)
    return [("Metrics per planner", ["metrics.png"]), ("Compute time", ["compute_time.png"])] + figures


def write_index(out, sections, figures, db):
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>mrpb report</title>",
             "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;font-size:12px}"
             "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}img{max-width:48%;margin:4px}</style>",
             "</head><body>", f"<h1>mrpb report</h1><p>database: {html.escape(db)}</p>"]
    for caption, header, body in sections:
        parts.append(f"<h2>{html.escape(caption)}</h2><table><tr>" +
                     "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>")
        for r in body:
            cells = []
            for c in r:
                text = html.escape(c)
                if text.startswith("**") and text.endswith("**"):
                    text = f"<b>{text[2:-2]}</b>"
                cells.append(f"<td>{text}</td>")
            parts.append("<tr>" + "".join(cells) + "</tr>")
        parts.append("</table>")
    for caption, images in figures:
        parts.append(f"<h2>{html.escape(caption)}</h2>" + "".join(f"<img src='plots/{i}'>" for i in images))
    parts.append("</body></html>")
    open(os.path.join(out, "index.html"), "w").write("\n".join(parts))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("db")
    ap.add_argument("--out", required=True)
    ap.add_argument("--maps", default="")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--objectives", default="success,T,p_o,C", help="of the sweep's Pareto front")
    ap.add_argument("--bench-json", default="", help="Google Benchmark JSON of the param_scaling benchmarks")
    a = ap.parse_args()
    con, episodes = load(a.db)
    if not episodes:
        sys.exit(f"report: {a.db}: no episodes")
    configs = {}
    for e in episodes:
        configs.setdefault(e["planner_id"], set()).add(e["config_id"])
    multi = {p: len(c) > 1 for p, c in configs.items()}
    labels = {id(e): planner_label(e, multi) for e in episodes}
    planners = sorted(set(labels.values()))
    os.makedirs(a.out, exist_ok=True)
    sections = write_tables(a.out, episodes, planners, labels)
    write_csvs(a.out, con, episodes, labels)
    figures = [] if a.no_plots else write_plots(a.out, con, episodes, planners, labels, a.maps)
    import sweep_report  # imports this module's helpers, so not at the top
    if sweep_report.sweep_planners(episodes) or a.bench_json:
        s, f = sweep_report.write(a.out, episodes, a.objectives.split(","), a.bench_json, not a.no_plots)
        sections, figures = sections + s, figures + f
    write_index(a.out, sections, figures, a.db)


if __name__ == "__main__":
    main()
