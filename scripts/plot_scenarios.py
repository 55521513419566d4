#!/usr/bin/python3
"""Draws scenario files as PNG pictures: the truth map, the prior's unknown rectangles, the
pedestrians' paths and every test's start (green) and goal (red) with its heading.

usage: scripts/plot_scenarios.py OUT_DIR SCENARIO.yaml...
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from pgm import read_pgm  # noqa: E402


def read_map(path):
    with open(path) as f:
        meta = yaml.safe_load(f)
    image = os.path.join(os.path.dirname(path), meta["image"])
    pixels = read_pgm(image)
    h, w = pixels.shape
    res = meta["resolution"]
    x0, y0 = meta["origin"][0], meta["origin"][1]
    return pixels, (x0, x0 + w * res, y0, y0 + h * res)


def plot(scenario_file, out_dir):
    with open(scenario_file) as f:
        s = yaml.safe_load(f)
    here = os.path.dirname(os.path.abspath(scenario_file))
    pixels, extent = read_map(os.path.join(here, s["truth"]["map"]))
    width = extent[1] - extent[0]
    height = extent[3] - extent[2]
    scale = 8.0 / max(width, height)
    fig, ax = plt.subplots(figsize=(max(3.0, width * scale) + 0.5, max(3.0, height * scale) + 0.6))
    ax.imshow(pixels, cmap="gray", vmin=0, vmax=255, extent=extent, interpolation="nearest")
    for x0, y0, x1, y1 in s.get("prior", {}).get("unknown_rectangles", []):
        ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="orange", alpha=0.35))
    for p in s.get("pedestrians", []):
        pts = np.array([w[1:] for w in p["waypoints"]])
        ax.plot(pts[:, 0], pts[:, 1], "--", color="purple", lw=1)
        ax.add_patch(plt.Circle(pts[0], p.get("radius", 0.25), color="purple", alpha=0.6))
    arrow = 0.04 * max(width, height)
    for i, t in enumerate(s["tests"]):
        for pose, colour in ((t["start"], "green"), (t["goal"], "red")):
            x, y, yaw = pose
            ax.plot(x, y, "o", color=colour, ms=5)
            ax.arrow(x, y, arrow * math.cos(yaw), arrow * math.sin(yaw), color=colour,
                     head_width=arrow * 0.4, length_includes_head=True)
        ax.annotate(str(i + 1), t["start"][:2], textcoords="offset points", xytext=(4, 4),
                    color="green", fontsize=8)
        ax.annotate(str(i + 1), t["goal"][:2], textcoords="offset points", xytext=(4, 4),
                    color="red", fontsize=8)
    ax.set_title(f"{s['name']} ({s['family']})", fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    out = os.path.join(out_dir, s["name"] + ".png")
    fig.savefig(out, dpi=70)
    plt.close(fig)
    print(out)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    os.makedirs(sys.argv[1], exist_ok=True)
    for f in sys.argv[2:]:
        plot(f, sys.argv[1])


if __name__ == "__main__":
    main()
