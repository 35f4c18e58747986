"""Two stacks of touching discs with known contact forces, read by recorders.head_stresses.

Run by tests/test_dem_smoke.py (``yade -n -x tests/yade/stress_band_check.py OUT.json``). A
vertical stack transmits its contact force F across every level, so the band average of a stack
in a footprint of half-width b must be F / (2 b t); compression positive.
"""
import json
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))  # yade sets argv[0]
sys.path.insert(0, os.path.join(REPO, "yade_scripts"))
sys.path.insert(0, REPO)

from yade import *  # noqa: E402,F401,F403
from yade import utils  # noqa: E402

import recorders as rec  # noqa: E402

R, T = 1.0e-3, 0.05                         # disc radius, out-of-plane thickness (m)
XC, HALF, PLATE_X, PLATE_W = 0.30, 0.01, 0.30, 0.10
mat = O.materials.append(FrictMat(young=1.0e8, poisson=0.5, frictionAngle=0.0, density=2000))
stiff = O.materials.append(FrictMat(young=3.0e8, poisson=0.5, frictionAngle=0.0, density=2000))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()]),
             NewtonIntegrator(gravity=(0, 0, 0))]


def stack(x, material, n=12, y0=0.1, overlap=0.01e-3):
    ids = []
    for k in range(n):
        b = utils.sphere((x, y0 + k * (2 * R - overlap), 0), R, material=material, fixed=True)
        ids.append(O.bodies.append(b))
    return ids


col = stack(XC, mat)                  # in the footprint
soil = stack(XC + 0.03, stiff)        # under the plate, outside it: three times the force
outside = stack(XC + 0.20, stiff)     # beyond the plate: counts for neither
O.dt = 1e-7
O.run(1, True)
pitch = 2 * R - 0.01e-3
y_head = 0.1 + 8 * pitch              # at a disc centre, between two contact points
band = 4 * pitch                      # holds the contacts 4-5 ... 7-8 of the column stack
f_col = O.interactions[col[5], col[6]].phys.normalForce.norm()
f_soil = O.interactions[soil[5], soil[6]].phys.normalForce.norm()
sc, ss, share = rec.head_stresses(y_head, band, [XC], HALF, PLATE_X, PLATE_W, T, encasement_ids=[col[6]])
_, _, none = rec.head_stresses(y_head, band, [XC], HALF, PLATE_X, PLATE_W, T)
json.dump({"sigma_column": sc, "sigma_soil": ss, "encasement_share": share, "share_without_encasement": none,
           "expected_column": f_col / (2 * HALF * T), "expected_soil": f_soil / ((PLATE_W - 2 * HALF) * T)},
          open(sys.argv[1], "w"))
