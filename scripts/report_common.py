"""What the report's sections share: the database read in report order, and CSV writing.

report.py (the whole report) and sweep_report.py (its sweep section, which also runs on its own)
both start from load(); keeping it here lets each import it without importing the other.
"""
import csv
import json
import re
import sqlite3


def load(db):
    """The database, its episodes (metrics_json parsed into "metrics") in report order, and its
    metric_info rows in registry order."""
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    metrics = [dict(r) for r in con.execute('SELECT name, unit, metric_group AS "group", paper, better, description'
                                            " FROM metric_info ORDER BY position")]
    episodes = [dict(r) for r in con.execute("SELECT * FROM episodes")]
    for e in episodes:
        e["metrics"] = json.loads(e["metrics_json"])
    episodes.sort(key=lambda e: (e["scenario"], natural_key(e["test"]), e["planner_id"], e["config_id"], e["seed"]))
    return con, episodes, metrics


def natural_key(text):
    """test2 before test10."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
