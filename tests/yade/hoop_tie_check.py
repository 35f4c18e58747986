"""The hoop ties across a column (membrane.hoop_ties) on five fixed discs of the model's law.

Run by tests/test_dem_smoke.py (``yade -n -x tests/yade/hoop_tie_check.py OUT.json``). Three discs
stand on a column's left edge (x = -r) and two on its right (x = +r), far apart; each left disc is
tied to the right disc nearest in height. A tie is made at zero force; with the right edge moved
out by u the ties pull it back with J t H u / (2 r^2) in all, H the left edge's height (each tie
by the square of its inclination's cosine), and with it moved in by u they push it out as much
(linear in compression). Writes what it measured.
"""
import json
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))  # yade sets argv[0]
sys.path.insert(0, os.path.join(REPO, "yade_scripts"))
sys.path.insert(0, REPO)

from yade import *  # noqa: E402,F401,F403
from yade import utils  # noqa: E402

import membrane as mb  # noqa: E402
import dem2d  # noqa: E402

R_DISC, R_COL, J_KN, T_MM = 1.0e-3, 0.0125, 30.0, 1000.0        # m, m, kN/m, mm
LEFT_Y, RIGHT_Y = (0.10, 0.103, 0.1075), (0.1005, 0.106)        # m
CFG = {"materials": {"encasement": {"tensile_stiffness_kN_per_m": J_KN, "tensile_strength_kN_per_m": 5.0}},
       "model": {"out_of_plane_thickness_mm": T_MM}}

mat = dem2d.make_granular_material("ground", 2650, 30.0, 1.0e7, 0.5, R_DISC, 0.1, 0.5)
O.engines = dem2d.engines(1.0e7, 5.0e6, 0.0, 0.0, 0.8)
O.dt = 1e-8
left = [O.bodies.append(utils.sphere((-R_COL, y, 0), R_DISC, material=mat, fixed=True)) for y in LEFT_Y]
right = [O.bodies.append(utils.sphere((R_COL, y, 0), R_DISC, material=mat, fixed=True)) for y in RIGHT_Y]
O.step()
pairs = mb.hoop_ties([(0, "left", left), (0, "right", right)], R_COL, CFG)
O.step()


def right_edge_force_x():
    """The ties' force on the right edge along x (N): negative pulls it in."""
    return sum(O.forces.f(i)[0] for i in right)


rows = [{"moved_out_m": 0.0, "force_on_right_x_N": right_edge_force_x()}]
for u in (2e-6, -2e-6):
    for i, y in zip(right, RIGHT_Y, strict=True):
        O.bodies[i].state.pos = (R_COL + u, y, 0)
    O.step()
    rows.append({"moved_out_m": u, "force_on_right_x_N": right_edge_force_x()})
json.dump({"pairs": [list(p) for p in pairs], "left": left, "right": right, "left_height_m": LEFT_Y[-1] - LEFT_Y[0],
           "J_N_per_m": J_KN * 1e3, "thickness_m": T_MM * 1e-3, "radius_m": R_COL, "rows": rows},
          open(sys.argv[1], "w"))
