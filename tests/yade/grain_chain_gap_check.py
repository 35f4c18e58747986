"""The membrane's path (membrane.grain_chain) through a loose line of discs, touching nowhere.

Run by tests/test_dem_builds.py (``yade -n -x tests/yade/grain_chain_gap_check.py OUT.json``).
Discs of radius R stand along a column's U (left side, bottom, right side) with a gap of 0.6 R
between neighbours, as along a line of a loose ground: the path search must find the U through
all of them (gap tolerance between 0.5 and 1.5 radii), and a search limited to gaps of half a
radius must find none. Writes what it found.
"""
import json
import math
import sys

import os
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))  # yade sets argv[0]
sys.path.insert(0, os.path.join(REPO, "yade_scripts"))
sys.path.insert(0, REPO)

from yade import *  # noqa: E402,F401,F403
from yade import utils  # noqa: E402

import membrane as mb  # noqa: E402

R, XC, RC, Y_LO, Y_HI, GAP = 2.0e-3, 0.0, 12.5e-3, 0.0, 40.0e-3, 0.6     # m; GAP in radii
STEP = (2 + GAP) * R


def line(a, b):
    """Points from a to b (b excluded), evenly spaced at least STEP apart."""
    n = max(1, int(math.hypot(b[0] - a[0], b[1] - a[1]) / STEP))     # so that each spacing is at least STEP
    return [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n)]


corners = [(XC - RC, Y_HI), (XC - RC, Y_LO), (XC + RC, Y_LO), (XC + RC, Y_HI)]
points = line(corners[0], corners[1]) + line(corners[1], corners[2]) + line(corners[2], corners[3]) + [corners[3]]
ids = [O.bodies.append(utils.sphere((x, y, 0), R, fixed=True)) for x, y in points]
gaps = [math.hypot(points[k + 1][0] - points[k][0], points[k + 1][1] - points[k][1]) / R - 2
        for k in range(len(points) - 1)]
loop, tol = mb.grain_chain(XC, RC, Y_LO, Y_HI, ids, 2 * R)
try:
    mb.grain_chain(XC, RC, Y_LO, Y_HI, ids, 2 * R, gap_tolerances=(0.02, 0.05, 0.1, 0.2, 0.35, 0.5))
    tight = "found"
except RuntimeError as err:
    tight = str(err)
if not sys.argv[-1].endswith(".json"):
    raise SystemExit("grain_chain_gap_check: give the output file, OUT.json, as the last argument")
with open(sys.argv[-1], "w") as fh:
    json.dump({"ids": ids, "smallest_gap_radii": min(gaps), "path": [i for _, p in loop for i in p],
               "sides": [s for s, _ in loop], "tolerance": tol, "tight_search": tight}, fh)
