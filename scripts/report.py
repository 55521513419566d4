#!/usr/bin/env python3
"""Renders an mrpb results database and its analysis as a report, read top down.

Usage: report.py DB --out DIR [--analysis DIR/analysis.json] [--maps MAPSDIR] [--no-plots]
                 [--viewers DIR/episodes/viewers.json]

`mrpb report` computes the statistics (analysis.json: labels, success rates with Wilson
intervals, medians and quartiles, paired comparisons with bootstrap intervals) and exports each
scenario's map into MAPSDIR, then calls this script, which computes no statistic: it lays out
what analysis.json holds and what the database holds per episode. docs/report.md says how to
read each part. Every metric's name, unit, direction and description come from the database's
metric_info table; the only thing kept here is the paper's display precision.

Writes into DIR: index.html and report.md (the whole report), tables/*.md and *.tex (one file per
table), csv/ (episodes, calls, per-episode metrics, family summaries, paired comparisons) and
plots/*.png. Parts: 1 headline (success, paired comparisons, the paper's claims when the database
has a claims table), 2 per-family summaries, 3 the paper's per-test tables (II-IV), 4 plots, then
compute time and sweeps where the database has them, and last every episode, each row linking to
its replay viewer (the pages `mrpb report --viewers` wrote into DIR/episodes, listed in
viewers.json) or giving the `mrpb view` command that writes it.
"""
import argparse
import json
import os
import re
import shlex
import sys

from report_common import load, write_csv
from report_tables import Code, Details, Link, Part, Table, bold, fmt, write_index, write_markdown, write_table_files

PAPER_DIGITS = {"d_o": 3, "p_o": 2, "T": 2, "C": 2, "f_ps": 3, "f_vs": 3, "S": 2}  # as the paper prints them
FAMILY_TITLES = {"static": "static scenarios", "partially_unknown": "partially unknown scenarios",
                 "dynamic": "dynamic scenarios", "all": "all scenarios"}
PAPER_TABLES = {"static": "Table II", "partially_unknown": "Table III", "dynamic": "Table IV"}
# A table shows at most this many value columns (metrics x labels), so it fits a page.
MAX_VALUE_COLUMNS = 8
# Beyond this many pairs of labels, each pair's tables are folded under the overview.
FOLD_PAIRS = 3


def digits(m):
    return PAPER_DIGITS.get(m["name"], 3)


def heading(m):
    return f'{m["name"]} ({m["unit"]})' if m["unit"] else m["name"]


def legend(metrics):
    """One sentence per metric: unit, direction and the registry's description (which says which
    clearance a d_o is and where the BARN score clips)."""
    return [f'{heading(m)}, {m["better"]} is better: {m["description"]}.' for m in metrics]


def slug(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text)


def percent_interval(ci):
    return "-" if ci[0] is None else f"[{100 * ci[0]:.1f}, {100 * ci[1]:.1f}]"


# Part 1: the headline.

def success_table(analysis):
    """Per label over every episode: what it is, success with its Wilson interval, outcomes."""
    summary = {s["label"]: s for s in analysis["families"][-1]["labels"]}
    outcomes = sorted({o for s in summary.values() for o in s["outcomes"]})
    header = (["label", "planner", "features", "config", "preset", "setup", "episodes", "success %", "95 % Wilson (%)"]
              + outcomes)
    body = []
    for lab in analysis["labels"]:
        s = summary[lab["label"]]
        features = ", ".join(lab.get("planner_features", [])) or "-"
        body.append([lab["label"], lab["planner_id"], features, lab["config_id"], lab["preset"] or "-",
                     lab["setup_id"] or "-",
                     str(s["episodes"]),
                     fmt(100 * s["success_rate"], 1), percent_interval(s["success_ci"])] +
                    [str(s["outcomes"].get(o, 0)) for o in outcomes])
    return Table("success", "Success per label, all episodes", header, body,
                 ["success % = successes / episodes; the interval is the 95 % Wilson score interval. "
                  "Features are what the planner's descriptor declares it uses (planner.h). "
                  "Outcome columns count episodes."])


def favours(p, m, s):
    """The label a paired interval lies on the better side for, "" when it holds 0."""
    lo, hi = s["ci"]
    if lo is None or lo <= 0 <= hi:
        return ""
    a_better = (lo > 0) == (m["better"] == "higher")
    return p["a"] if a_better else p["b"]


def paired_rows(p, metrics):
    rows = []
    for m in metrics:
        s = p["metrics"][m["name"]]
        d = digits(m)
        ci = "-" if s["ci"][0] is None else f'[{fmt(s["ci"][0], d)}, {fmt(s["ci"][1], d)}]'
        rows.append([m["name"], m["unit"] or "-", m["better"], str(s["n"]), fmt(s["median"], d), ci,
                     f'{s["wins"]}/{s["ties"]}/{s["losses"]}', favours(p, m, s)])
    return rows


def unordered_pairs(analysis):
    """Each pair of labels once, in label order: the reverse pair says the same with the sign flipped."""
    return [p for p in analysis["paired"] if p["a"] < p["b"]]


def paired_overview(analysis):
    """Per pair and paper metric, the label the 95 % interval of the median difference favours."""
    paper = [m for m in analysis["metrics"] if m["paper"]]
    body = [[f'{p["a"]} vs {p["b"]}', str(p["common"])] +
            [("-" if p["metrics"][m["name"]]["n"] == 0 else favours(p, m, p["metrics"][m["name"]]) or "neither")
             for m in paper] for p in unordered_pairs(analysis)]
    return Table("paired_overview", "Paired comparisons at a glance", ["pair", "common"] + [m["name"] for m in paper],
                 body, ["Per pair of labels and paper metric, the label whose side the 95 % bootstrap interval of the "
                        "median paired difference lies on; \"neither\" where it holds 0. common: (scenario, test, seed) "
                        "both succeeded in. The tables below give the numbers."])


def paired_tables(analysis):
    """One table per pair of labels, the paper's metrics and then the others; with more than
    FOLD_PAIRS pairs each pair's tables are behind a fold, the overview above them."""
    metrics = analysis["metrics"]
    paper = [m for m in metrics if m["paper"]]
    others = [m for m in metrics if not m["paper"]]
    pairs = unordered_pairs(analysis)
    items = [paired_overview(analysis)] if len(pairs) > 1 else []
    for p in pairs:
        a, b = p["a"], p["b"]
        header = ["metric", "unit", "better", "n", f"median {a} - {b}", "95 % CI", f"W/T/L for {a}", "CI favours"]
        name = f"paired_{slug(a)}_vs_{slug(b)}"
        main = Table(name, f"{a} vs {b}: {p['common']} (scenario, test, seed) both succeeded in", header,
                     paired_rows(p, paper),
                     [f"Paired on the episodes both succeeded in; n leaves out pairs where a value is not finite. "
                      f"Median of the differences {a} - {b} with its 95 % percentile bootstrap interval; "
                      f"W/T/L: episodes where {a} is better, tied (within 1e-9 relative), worse."])
        extras = Table(name + "_extras", f"{a} vs {b}: other metrics", header, paired_rows(p, others), legend(others))
        if len(pairs) > FOLD_PAIRS:
            items.append(Details(f"{a} vs {b}: {p['common']} common successes", [main, extras]))
        else:
            items += [main, Details(f"{a} vs {b}: the other metrics", [extras])]
    return items


def claims_table(con):
    """The database's claims table as it is, every column in order; None when it has none."""
    if not con.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'claims'").fetchone():
        return None
    cur = con.execute("SELECT * FROM claims")
    header = [d[0] for d in cur.description]
    body = [["-" if v is None else f"{v:.4g}" if isinstance(v, float) else str(v) for v in r] for r in cur]
    return Table("claims", "Claims of the paper", header, body,
                 ["The database's claims table, every column in its order (docs/results-database.md)."])


def headline(analysis, con):
    items = [success_table(analysis)] + paired_tables(analysis)
    claims = claims_table(con)
    return Part("Headline", "Success per label, then each pair of labels compared on the episodes both succeeded in.",
                items + ([claims] if claims else []))


# Part 2: per family.

def spread_cell(s, successes, d):
    """median [q1, q3], with n where some successes had no finite value."""
    if s["median"] is None:
        return "-"
    n = "" if s["n"] == successes else f' n={s["n"]}'
    return f'{fmt(s["median"], d)} [{fmt(s["q1"], d)}, {fmt(s["q3"], d)}]{n}'


def family_tables(family, metrics):
    name = f'family_{family["family"]}'
    title = FAMILY_TITLES.get(family["family"], family["family"])
    rows = family["labels"]
    success = Table(name + "_success", f"{title}: success", ["label", "episodes", "successes", "success %",
                                                            "95 % Wilson (%)"],
                    [[s["label"], str(s["episodes"]), str(s["successes"]), fmt(100 * s["success_rate"], 1),
                      percent_interval(s["success_ci"])] for s in rows])
    tables = [success]
    for group in dict.fromkeys(m["group"] for m in metrics):
        ms = [m for m in metrics if m["group"] == group]
        body = [[s["label"], str(s["successes"])] + [spread_cell(s["metrics"][m["name"]], s["successes"], digits(m))
                                                     for m in ms] for s in rows]
        if all(c == "-" for r in body for c in r[2:]):
            continue  # e.g. pedestrians' metrics where there are none
        tables.append(Table(f"{name}_{group}", f"{title}: {group}", ["label", "successes"] + [heading(m) for m in ms],
                            body, ["Median [first quartile, third quartile] over the label's successful episodes "
                                   "(n= where fewer had a finite value)."] + legend(ms)))
    return tables


def families(analysis):
    items = []
    for f in analysis["families"]:
        items += family_tables(f, analysis["metrics"])
    return Part("Per family", "Per family of scenarios and over all: success with its Wilson interval, and each "
                              "metric's median and quartiles over the label's own successes (not paired).", items)


# Part 3: the paper's per-test tables.

def family_rows(episodes, family):
    """(scenario, test) -> {label: episode} for the family, lowest seed per cell, in scenario and
    natural test order (episodes come sorted so)."""
    rows = {}
    for e in episodes:
        if e["family"] == family:
            rows.setdefault((e["scenario"], e["test"]), {}).setdefault(e["label"], e)
    return rows


def paper_cell(e, m):
    """The paper's cell: the value as shown, "-" where the planner did not reach the goal."""
    if e is None or e["outcome"] != "success":
        return "-"
    return fmt(e["metrics"].get(m["name"]), digits(m))


def best_shown(texts, m):
    shown = [float(t) for t in texts if t != "-"]
    if not shown:
        return None
    return max(shown) if m["better"] == "higher" else min(shown)


def column_chunks(metrics, labels):
    """Lists of (metric, label) columns, metrics kept whole and in order, at most
    MAX_VALUE_COLUMNS per list (a metric with more labels than that is split by label)."""
    chunks, current = [], []
    for m in metrics:
        cols = [(m, lab) for lab in labels]
        if current and len(current) + len(cols) > MAX_VALUE_COLUMNS:
            chunks.append(current)
            current = []
        while len(cols) > MAX_VALUE_COLUMNS:
            chunks.append(cols[:MAX_VALUE_COLUMNS])
            cols = cols[MAX_VALUE_COLUMNS:]
        current += cols
    return chunks + ([current] if current else [])


def paper_table(name, caption, rows, labels, columns):
    """Rows of one paper table; in bold the best value of a metric in the row among all labels
    (not only those of this table), compared as shown, ties all bold."""
    metrics = list(dict.fromkeys(m["name"] for m, _ in columns))
    by_name = {m["name"]: m for m, _ in columns}
    body = []
    for (scenario, test), cell in rows.items():
        line = [scenario, test]
        best = {n: best_shown([paper_cell(cell.get(lab), by_name[n]) for lab in labels], by_name[n]) for n in metrics}
        for m, lab in columns:
            text = paper_cell(cell.get(lab), m)
            line.append(bold(text) if len(labels) > 1 and text != "-" and float(text) == best[m["name"]] else text)
        body.append(line)
    header = ["scenario", "test"] + [f"{lab} {heading(m)}" for m, lab in columns]
    legend_lines = ['Each label\'s lowest seed; "-" where it did not reach the goal; best of the row in bold.']
    return Table(name, caption, header, body, legend_lines + legend([by_name[n] for n in metrics]))


def seed_tables(analysis, labels):
    """Per family and metric group, each test's median [q1, q3] over its seeds, per label, and how
    many of them succeeded: the spread of repeated runs (noise, or a planner's own randomness)."""
    paper = [m for m in analysis["metrics"] if m["paper"]]
    items = []
    for family, paper_table_name in PAPER_TABLES.items():
        tests = [t for t in analysis["seed_spreads"] if t["family"] == family]
        if not tests:
            continue
        for k, columns in enumerate(column_chunks(paper, labels), 1):
            body = []
            for t in tests:
                by_label = {s["label"]: s for s in t["labels"]}
                line = [t["scenario"], t["test"]]
                for m, lab in columns:
                    s = by_label.get(lab)
                    line.append("-" if s is None else
                                f'{spread_cell(s["metrics"][m["name"]], s["successes"], digits(m))} '
                                f'({s["successes"]}/{s["episodes"]})')
                body.append(line)
            groups = ", ".join(dict.fromkeys(m["group"] for m, _ in columns))
            metrics = list({m["name"]: m for m, _ in columns}.values())
            items.append(Table(f"seeds_{family}_{k}", f"{paper_table_name} over seeds, {FAMILY_TITLES[family]}: "
                               f"{groups}", ["scenario", "test"] + [f"{lab} {heading(m)}" for m, lab in columns],
                               body, ["Median [first quartile, third quartile] over the seeds the label succeeded "
                                      "in, then (successes/seeds)."] + legend(metrics)))
    return items


def paper_tables(episodes, labels, metrics, analysis):
    paper = [m for m in metrics if m["paper"]]
    items = seed_tables(analysis, labels)
    for family, paper_table_name in PAPER_TABLES.items():
        rows = family_rows(episodes, family)
        if not rows:
            continue
        for k, columns in enumerate(column_chunks(paper, labels), 1):
            groups = ", ".join(dict.fromkeys(m["group"] for m, _ in columns))
            caption = f"{paper_table_name}, {FAMILY_TITLES[family]}: {groups}"
            items.append(paper_table(f"table_{family}_{k}", caption, rows, labels, columns))
    return Part("Per test", "The paper's Tables II-IV: one value per planner and test, as the paper prints them "
                            "(first, where tests ran with several seeds, their spread over the seeds).", items)


# The last part: every episode and its viewer.

def load_viewers(path, episodes):
    """viewers.json as `mrpb report` wrote it: {"viewers": "all" | "failed" | "none", "chosen": n,
    "max_viewers": cap, "episodes": {row id: {"key", "page" | "error", "source"}}}; checked against the database's episodes so
    that no row links to another episode's page. None without a file."""
    if not path:
        return None
    try:
        with open(path) as f:
            v = json.load(f)
        pages = v["episodes"]
        if v.get("format") != 1 or v["viewers"] not in ("all", "failed", "none") or not isinstance(pages, dict):
            raise ValueError("not format 1 with viewers all, failed or none")
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit(f"report: {path}: not a viewers file of mrpb report ({e})")
    keys = {str(e["id"]): e["key"] for e in episodes}
    for i, page in pages.items():
        if not isinstance(page, dict) or keys.get(i) != page.get("key") or \
                not isinstance(page.get("page", page.get("error")), str):
            sys.exit(f"report: {path}: episode {i} is not an episode of the database: run `mrpb report` again")
        if "page" in page and not re.fullmatch(r"episodes/[0-9]+\.html", page["page"]):
            sys.exit(f"report: {path}: episode {i}: page {page['page']!r} is not episodes/<id>.html")
    return v


def viewer_cell(e, viewers, db):
    """A link to the episode's page; else why it has none, or the command that writes it (quoted
    for a shell: keys come from the database)."""
    page = (viewers or {"episodes": {}})["episodes"].get(str(e["id"]))
    if page and "page" in page:
        source = page.get("source", "")
        return Link(page["page"], "view" if source in ("stored frames", "run again") else f"view ({source})")
    if page:
        return f'no page: {page["error"]}'
    return Code(f'mrpb view {shlex.quote(db)} --episode {shlex.quote(e["key"])}')


def episodes_part(episodes, metrics, viewers, db):
    """One row per episode, in the report's order, with the paper's metrics and its viewer."""
    paper = [m for m in metrics if m["paper"]]
    body = [[str(e["id"]), e["label"], e["scenario"], e["test"], str(e["seed"]), e["outcome"]] +
            [fmt(e["metrics"].get(m["name"]), digits(m)) for m in paper] + [viewer_cell(e, viewers, db)]
            for e in episodes]
    which = (viewers or {}).get("viewers", "none")
    chosen = {"all": "every episode", "failed": "every episode that did not succeed",
              "none": "no episode"}[which]
    cap, asked = (viewers or {}).get("max_viewers", 0), (viewers or {}).get("chosen", 0)
    if which != "none" and 0 < cap < asked:
        chosen += f" up to --max-viewers {cap} (of {asked}, in turn from each planner configuration)"
    lines = [f"Viewer pages (mrpb report --viewers {which}) were written for {chosen}: \"view\" opens the "
             "episode's replay, made from the frames the database kept or from the episode run again (the link "
             "says when that run's trajectory differs from the stored one). Other rows give the command that "
             "writes it (with the database path as mrpb report was given it); \"no page\" says why a page "
             "failed. Metric values are the episode's, whatever its outcome."] + legend(paper)
    table = Table("episodes", "Every episode", ["id", "label", "scenario", "test", "seed", "outcome"] +
                  [heading(m) for m in paper] + ["viewer"], body, lines)
    return Part("Episodes", "Every episode of the database, each with its replay viewer (docs/viewer.md).", [table])


# CSV exports.

def write_csvs(out, con, episodes, analysis):
    d = os.path.join(out, "csv")
    os.makedirs(d, exist_ok=True)
    cols = [k for k in episodes[0] if k != "metrics"]
    write_csv(os.path.join(d, "episodes.csv"), cols + ["label"], [[e[k] for k in cols] + [e["label"]] for e in episodes])
    cur = con.execute("SELECT e.key, c.* FROM calls c JOIN episodes e ON e.id = c.episode_id ORDER BY c.episode_id, c.i")
    write_csv(os.path.join(d, "calls.csv"), [c[0] for c in cur.description], cur.fetchall())
    names = [m["name"] for m in analysis["metrics"]]
    write_csv(os.path.join(d, "metrics.csv"), ["id", "label", "scenario", "test", "seed", "outcome"] + names,
              [[e["id"], e["label"], e["scenario"], e["test"], e["seed"], e["outcome"]] +
               [e["metrics"].get(n) for n in names] for e in episodes])
    write_csv(os.path.join(d, "family_summary.csv"),
              ["family", "label", "episodes", "successes", "success_rate", "wilson_lo", "wilson_hi", "metric", "n",
               "median", "q1", "q3"],
              [[f["family"], s["label"], s["episodes"], s["successes"], s["success_rate"], *s["success_ci"], n,
                s["metrics"][n]["n"], s["metrics"][n]["median"], s["metrics"][n]["q1"], s["metrics"][n]["q3"]]
               for f in analysis["families"] for s in f["labels"] for n in names])
    write_csv(os.path.join(d, "paired.csv"),
              ["a", "b", "common", "metric", "n", "median", "ci_lo", "ci_hi", "wins", "ties", "losses"],
              [[p["a"], p["b"], p["common"], n, s["n"], s["median"], *s["ci"], s["wins"], s["ties"], s["losses"]]
               for p in analysis["paired"] for n, s in p["metrics"].items()])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("db")
    ap.add_argument("--out", required=True)
    ap.add_argument("--analysis", default="", help="analysis.json written by mrpb report (default: OUT/analysis.json)")
    ap.add_argument("--maps", default="")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--objectives", default="success,T,p_o,C", help="of the sweep's Pareto front")
    ap.add_argument("--bench-json", default="", help="Google Benchmark JSON of the param_scaling benchmarks")
    ap.add_argument("--viewers", default="", help="episodes/viewers.json written by mrpb report (default: none)")
    a = ap.parse_args()
    analysis_file = a.analysis or os.path.join(a.out, "analysis.json")
    if not os.path.exists(analysis_file):
        sys.exit(f"report: {analysis_file} not found: run `mrpb report`, which computes it")
    analysis = json.load(open(analysis_file))
    con, episodes, metrics = load(a.db)
    if not episodes:
        sys.exit(f"report: {a.db}: no episodes")
    if [m["name"] for m in metrics] != [m["name"] for m in analysis["metrics"]] or \
            len(episodes) != len(analysis["episode_labels"]):
        sys.exit(f"report: {analysis_file} was not made from {a.db}: run `mrpb report` again")
    for e in episodes:
        e["label"] = analysis["episode_labels"][str(e["id"])]
    viewers = load_viewers(a.viewers, episodes)
    labels = [lab["label"] for lab in analysis["labels"]]
    os.makedirs(a.out, exist_ok=True)
    parts = [headline(analysis, con), families(analysis), paper_tables(episodes, labels, metrics, analysis)]
    write_csvs(a.out, con, episodes, analysis)
    figures = []
    if not a.no_plots:
        import report_plots
        figures = report_plots.write(a.out, con, episodes, labels, metrics, a.maps)
    parts.append(Part("Plots", "Metric distributions, compute time, then trajectories and velocities per test.",
                      figures))
    import compute_report
    compute = compute_report.write(a.out, con, episodes, not a.no_plots)
    if compute:
        parts.append(Part("Compute time", "Per-call benchmarks beside the closed loop, and what latency costs.",
                          compute))
    import barn_report
    barn = barn_report.write(a.out, con, episodes, not a.no_plots)
    if barn:
        parts.append(Part("BARN protocol", "Generated BARN worlds and pillar fields: outcomes, BARN score, and both "
                          "against the worlds' difficulty metrics (docs/barn.md).", barn))
    import sweep_report
    if sweep_report.sweep_planners(episodes) or a.bench_json:
        tables, sweep_figures = sweep_report.write(a.out, episodes, metrics, a.objectives.split(","), a.bench_json,
                                                   not a.no_plots)
        parts.append(Part("Sweeps", "Configurations of a planner compared (means over each one's successes).",
                          tables + sweep_figures))
    parts.append(episodes_part(episodes, metrics, viewers, a.db))
    write_table_files(a.out, parts)
    title = "mrpb report"
    write_markdown(a.out, parts, title)
    write_index(a.out, parts, title, f"database: {a.db}; statistics: {os.path.basename(analysis_file)}")


if __name__ == "__main__":
    main()
