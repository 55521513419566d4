#!/usr/bin/python3
"""Passage widths of scenario truth maps, to compare the built-in suite with MRPB's.

For each scenario file: the clearance of every free cell (distance to the nearest non-free
cell's edge; a ROS map's unknown cells count as non-free, as they are where the MRPB wavefront
did not reach); the ridge widths (2 x clearance where the clearance is a strict local maximum
across the passage, above 0.15 m), given as percentiles; and per test the bottleneck, the
widest disc that can travel from within 0.6 m of the start to within 0.6 m of the goal.

usage: docs/scenarios/passage_widths.py SCENARIO.yaml...
"""
import os
import sys

import numpy as np
import yaml
from scipy import ndimage

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot_scenarios import read_map  # noqa: E402


def clearance(map_yaml):
    pixels, extent = read_map(map_yaml)
    res = (extent[1] - extent[0]) / pixels.shape[1]
    img = pixels[::-1]  # row 0 at the origin's y
    free = img >= 250
    d = np.where(free, ndimage.distance_transform_edt(free) * res - 0.5 * res, 0.0)
    return d, res, extent[0], extent[2]


def ridge_widths(d):
    pad = np.pad(d, 1)
    c = pad[1:-1, 1:-1]

    def across(p, q):
        return (c >= p) & (c >= q) & ((c > p) | (c > q))

    ridge = (across(pad[1:-1, :-2], pad[1:-1, 2:]) | across(pad[:-2, 1:-1], pad[2:, 1:-1]))
    return 2.0 * d[ridge & (d > 0.15)]


def bottleneck(d, res, x0, y0, start, goal):
    yy, xx = np.mgrid[0:d.shape[0], 0:d.shape[1]]

    def near(p):
        return np.hypot(x0 + (xx + 0.5) * res - p[0], y0 + (yy + 0.5) * res - p[1]) < 0.6

    a, b = near(start), near(goal)
    levels = np.unique(np.round(d[d > 0], 3))
    lo, hi = 0, len(levels) - 1
    while lo < hi:  # the highest level at which start and goal share a component
        mid = (lo + hi + 1) // 2
        labels, _ = ndimage.label(d >= levels[mid])
        if (set(np.unique(labels[a])) & set(np.unique(labels[b]))) - {0}:
            lo = mid
        else:
            hi = mid - 1
    return 2.0 * levels[lo]


def main(files):
    print(f"{'scenario':34s} {'ridge width p10 p50 p90 (m)':28s} bottleneck per test (m)")
    for f in files:
        with open(f) as fh:
            s = yaml.safe_load(fh)
        d, res, x0, y0 = clearance(os.path.join(os.path.dirname(os.path.abspath(f)), s["truth"]["map"]))
        w = ridge_widths(d)
        necks = [bottleneck(d, res, x0, y0, t["start"], t["goal"]) for t in s["tests"]]
        print(f"{s['name']:34s} {np.percentile(w, 10):5.2f} {np.percentile(w, 50):5.2f} "
              f"{np.percentile(w, 90):5.2f}{'':12s} " + " ".join(f"{n:.2f}" for n in necks))


if __name__ == "__main__":
    main(sys.argv[1:])
