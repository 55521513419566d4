"""Plots of an mrpb report: metric distributions per label, compute time per call, and per test
the trajectories over the map (with the reference path) and the velocities over time."""
import json
import os


def calls_of(con, episode_id):
    return con.execute("SELECT t, x, y, v, omega, c FROM calls WHERE episode_id = ? ORDER BY i", (episode_id,)).fetchall()


def read_map(maps, scenario):
    from pgm import read_pgm  # needs numpy, as the plots do
    from report_tables import PLAIN_NAME
    # mrpb report exports maps of plain-named scenarios only; any other name has none.
    if not maps or not PLAIN_NAME.fullmatch(str(scenario)):
        return None
    meta_file = os.path.join(maps, scenario + ".json")
    if not os.path.exists(meta_file):
        return None
    meta = json.load(open(meta_file))
    img = read_pgm(os.path.join(maps, scenario + ".pgm"))
    h, w = img.shape
    extent = [meta["origin_x"], meta["origin_x"] + w * meta["resolution"],
              meta["origin_y"], meta["origin_y"] + h * meta["resolution"]]
    return img, extent


def save(plt, fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def trajectories(plt, path, scenario, test, eps, rows_of, colors, maps):
    """Every label's path over the map, and the reference path the path metrics measure against."""
    fig, ax = plt.subplots(figsize=(6, 6))
    m = read_map(maps, scenario)
    if m is not None:
        ax.imshow(m[0], cmap="gray", extent=m[1], origin="upper", vmin=0, vmax=255)
    reference = json.loads(eps[0].get("reference_json") or "[]")
    if reference:
        ax.plot([p[0] for p in reference], [p[1] for p in reference], "k--", lw=0.9,
                label="reference (yardstick of path_length_ratio, spl)")
    for e in eps:
        rows = rows_of[e["id"]]
        if rows:
            ax.plot([r[1] for r in rows], [r[2] for r in rows], color=colors[e["label"]], lw=1.2,
                    label=f'{e["label"]} ({e["outcome"]})')
            ax.plot(rows[0][1], rows[0][2], "go", ms=5)
    ax.set_title(f"{scenario} / {test}")
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="best")
    save(plt, fig, path)


def velocities(plt, path, scenario, test, eps, rows_of, colors):
    fig, axes = plt.subplots(2, 1, figsize=(7, 4.5), sharex=True)
    for e in eps:
        rows = rows_of[e["id"]]
        t0 = rows[0][0] if rows else 0.0
        axes[0].plot([r[0] - t0 for r in rows], [r[3] for r in rows], color=colors[e["label"]], label=e["label"])
        axes[1].plot([r[0] - t0 for r in rows], [r[4] for r in rows], color=colors[e["label"]])
    axes[0].set_ylabel("v (m/s)")
    axes[1].set_ylabel("omega (rad/s)")
    axes[1].set_xlabel("t (s)")
    axes[0].legend(fontsize=7)
    axes[0].set_title(f"{scenario} / {test}: velocities")
    save(plt, fig, path)


def distributions(plt, path, episodes, labels, metrics, colors):
    """Box plots of the paper's metrics over each label's successes, and the success share."""
    paper = [m for m in metrics if m["paper"]]
    fig, axes = plt.subplots(2, 4, figsize=(14, 6))
    for ax, m in zip(axes.flat, paper):
        data = [[e["metrics"][m["name"]] for e in episodes if e["label"] == lab and e["outcome"] == "success"
                 and e["metrics"].get(m["name"]) is not None] for lab in labels]
        ax.boxplot(data, labels=labels)
        ax.set_title(f'{m["name"]} ({m["unit"]}), {m["better"]} is better', fontsize=9)
        ax.tick_params(axis="x", labelrotation=30, labelsize=7)
    share = [[e["outcome"] == "success" for e in episodes if e["label"] == lab] for lab in labels]
    axes.flat[7].bar(labels, [100.0 * sum(s) / max(1, len(s)) for s in share], color=[colors[lab] for lab in labels])
    axes.flat[7].set_title("success (%)", fontsize=9)
    axes.flat[7].tick_params(axis="x", labelrotation=30, labelsize=7)
    save(plt, fig, path)


def compute_times(plt, path, episodes, labels, rows_of, colors):
    fig, ax = plt.subplots(figsize=(7, 4))
    for lab in labels:
        cs = [r[5] * 1000.0 for e in episodes if e["label"] == lab for r in rows_of[e["id"]]]
        if cs:
            ax.hist(cs, bins=60, histtype="step", color=colors[lab], label=lab)
    ax.set_xlabel("compute time per plan() call (ms)")
    ax.set_ylabel("calls")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    save(plt, fig, path)


def write(out, con, episodes, labels, metrics, maps):
    """plots/*.png; returns the report's Figures, or none without matplotlib."""
    from report_tables import Figure, pyplot, safe_name
    plt = pyplot("plots")
    if plt is None:
        return []
    pdir = os.path.join(out, "plots")
    os.makedirs(pdir, exist_ok=True)
    colors = {lab: plt.cm.tab10(i % 10) for i, lab in enumerate(labels)}
    rows_of = {e["id"]: calls_of(con, e["id"]) for e in episodes}
    distributions(plt, os.path.join(pdir, "metrics.png"), episodes, labels, metrics, colors)
    compute_times(plt, os.path.join(pdir, "compute_time.png"), episodes, labels, rows_of, colors)
    figures = [Figure("Metrics per label (successful episodes, not paired)", ["metrics.png"]),
               Figure("Compute time", ["compute_time.png"])]
    tests = {}
    for e in episodes:
        tests.setdefault((e["scenario"], e["test"]), []).append(e)
    for (scenario, test), eps in tests.items():
        base = safe_name(f"{scenario}__{test}".replace(" ", "_"))
        trajectories(plt, os.path.join(pdir, base + "_trajectories.png"), scenario, test, eps, rows_of, colors, maps)
        velocities(plt, os.path.join(pdir, base + "_velocities.png"), scenario, test, eps, rows_of, colors)
        figures.append(Figure(f"{scenario} / {test}", [base + "_trajectories.png", base + "_velocities.png"]))
    return figures
