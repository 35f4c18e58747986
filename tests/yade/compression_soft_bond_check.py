"""Two bonded discs of InelastCohFrictMat: the normal force in extension and in compression.

Run by tests/test_dem_smoke.py (``yade -n -x tests/yade/compression_soft_bond_check.py OUT.json``).
It backs the README's statement that this YADE offers a bond with a tension modulus and a
separate, much smaller, compression modulus (a candidate for a geotextile that carries hoop
tension but next to no compression; not used by the model yet).
"""
import json
import sys

from yade import *  # noqa: F401,F403

R, E_T, E_C = 1.0e-3, 1.0e9, 1.0e6          # disc radius (m), tension and compression moduli (Pa)
mat = O.materials.append(InelastCohFrictMat(
    density=2650, frictionAngle=0.5, tensionModulus=E_T, compressionModulus=E_C, shearModulus=0.4 * E_T,
    alphaKr=2.0, alphaKtw=2.0, sigmaTension=1e12, sigmaCompression=1e12, shearCohesion=1e12,
    epsilonMaxTension=10, epsilonMaxCompression=10, etaMaxBending=10, etaMaxTwist=10))
a = O.bodies.append(sphere((0, 0, 0), R, material=mat, fixed=True))
b = O.bodies.append(sphere((2 * R, 0, 0), R, material=mat, fixed=True))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=1.2)]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=1.2)],
                             [Ip2_2xInelastCohFrictMat_InelastCohFrictPhys()],
                             [Law2_ScGeom6D_InelastCohFrictPhys_CohesionMoment()]),
             NewtonIntegrator(damping=0)]
O.dt = 1e-8
O.step()
phys = O.interactions[a, b].phys
rows = []
for dx in (1e-6, -1e-6):                     # extension, then compression, of 1 micrometre
    O.bodies[b].state.pos = (2 * R + dx, 0, 0)
    O.step()
    # force on disc b along x: negative pulls it back (tension), positive pushes it away
    rows.append({"extension_m": dx, "force_on_b_x_N": O.forces.f(b)[0]})
json.dump({"knT": phys.knT, "knC": phys.knC, "radius_m": R, "E_T": E_T, "E_C": E_C, "rows": rows},
          open(sys.argv[1], "w"))
