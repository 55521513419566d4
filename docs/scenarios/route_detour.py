#!/usr/bin/python3
"""How much a partially unknown scenario's hidden walls lengthen each test's route.

For each test: the shortest route of a disc of the robot's radius on the prior with its unknown
cells (and unknown rectangles) taken as free, which is the planner's first, optimistic plan,
and on the truth (a ROS map's unknown cells count as wall there, as they are where the MRPB
wavefront did not reach); their ratio says how far the robot must go round once it sees the
hidden walls. Routes are 8-connected over the cells whose centre keeps the radius from every
non-free cell's edge.

usage: docs/scenarios/route_detour.py [--radius R] SCENARIO.yaml...
"""
import os
import sys

import numpy as np
import yaml
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot_scenarios import read_map  # noqa: E402


def grid(map_yaml, unknown_free, rects):
    pixels, extent = read_map(map_yaml)
    res = (extent[1] - extent[0]) / pixels.shape[1]
    img = pixels[::-1]  # row 0 at the origin's y
    free = (img >= 250) | ((img > 10) & unknown_free)
    ys, xs = np.mgrid[0 : img.shape[0], 0 : img.shape[1]]
    cx = extent[0] + (xs + 0.5) * res
    cy = extent[2] + (ys + 0.5) * res
    for x0, y0, x1, y1 in rects:
        free |= (cx >= x0) & (cx <= x1) & (cy >= y0) & (cy <= y1)
    return free, res, extent[0], extent[2]


def route(free, res, x0, y0, radius, start, goal):
    ok = ndimage.distance_transform_edt(free) * res - 0.5 * res > radius
    h, w = ok.shape
    idx = np.arange(h * w).reshape(h, w)
    rows, cols, costs = [], [], []
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        ys = slice(max(0, -dy), h - max(0, dy))
        xs = slice(max(0, -dx), w - max(0, dx))
        ys2 = slice(ys.start + dy, ys.stop + dy)
        xs2 = slice(xs.start + dx, xs.stop + dx)
        a, b = ok[ys, xs], ok[ys2, xs2]
        ia, ib = idx[ys, xs], idx[ys2, xs2]
        both = a & b
        rows.append(ia[both])
        cols.append(ib[both])
        costs.append(np.full(both.sum(), np.hypot(dx, dy) * res))
    g = coo_matrix((np.concatenate(costs), (np.concatenate(rows), np.concatenate(cols))),
                   shape=(h * w, h * w)).tocsr()

    def cell(p):
        return int((p[1] - y0) / res) * w + int((p[0] - x0) / res)

    d = dijkstra(g, directed=False, indices=cell(start))
    return d[cell(goal)]


def main(args):
    radius = 0.17
    if args[:1] == ["--radius"]:
        radius, args = float(args[1]), args[2:]
    print("| scenario | test | first plan (m) | truth route (m) | ratio |")
    print("| --- | --- | --- | --- | --- |")
    for path in args:
        with open(path) as f:
            s = yaml.safe_load(f)
        here = os.path.dirname(os.path.abspath(path))
        prior = s.get("prior", {})
        truth_map = os.path.join(here, s["truth"]["map"])
        prior_map = os.path.join(here, prior["map"]) if "map" in prior else truth_map
        rects = prior.get("unknown_rectangles", [])
        truth = grid(truth_map, False, [])
        optimistic = grid(prior_map, True, rects)
        for i, t in enumerate(s["tests"]):
            a = route(*optimistic, radius, t["start"], t["goal"])
            b = route(*truth, radius, t["start"], t["goal"])
            name = t.get("name", "test%d" % (i + 1))
            print("| %s | %s | %.1f | %.1f | %.2f |" % (s["name"], name, a, b, b / a))


if __name__ == "__main__":
    main(sys.argv[1:])
