"""The state of a built scene as two plain tables, for the ground-state diagnostic.

``state_discs.csv``: one row per disc (``id, material, x_mm, y_mm, r_mm, mass_kg, weight_mass_kg``):
``mass_kg`` is the inertial mass YADE integrates (scaled up for the chain and the aggregate,
``dem.*_mass_scale``), ``weight_mass_kg`` the mass whose weight the disc carries (the inertial
mass less the permanent upward force of the scaling, over g). ``state_contacts.csv``: one row per
real contact between two bodies (``id1, id2, kind, cx_mm, cy_mm, fx_N, fy_N, lx_mm, ly_mm``): the
force on body 2 and the branch vector from body 1 to body 2 (zero for a wall or the plate, whose
centre is not a contact's lever). ``kind`` is ``disc``, ``wall``, ``spring`` (a membrane spring
of the encased_membrane build, between discs that need not touch) or ``tie`` (a hoop tie across a
column, ``columns.hoop: ties``). ``state.json``: the geometry
the analysis needs (columns, plate, cushion, gradations, thickness). Read by
``python -m analysis.ground_state``; the YADE side computes nothing from them.
"""
import csv
import json
import os

from yade import *  # noqa: F401,F403

import column
from diagnostics import disc_materials
from recorders import is_spring
from scene import hoop_tie_pairs, membrane_pairs
from gesc.units import MM


def write_state(out, scene, cfg):
    """Write state_discs.csv, state_contacts.csv and state.json of the scene now (SI in, mm and N out)."""
    kind = disc_materials(scene)
    g = cfg["model"]["gravity_m_per_s2"]
    rows = [(i, kind[i], O.bodies[i].state.pos[0], O.bodies[i].state.pos[1], O.bodies[i].shape.radius,
             O.bodies[i].state.mass) for i in sorted(kind)]
    write_contacts(out, kind, membrane_pairs(scene), hoop_tie_pairs(scene))
    # YADE shows a permanent force set after a checkpoint was loaded only once a step has run: the
    # positions and contacts above are written first, the upward forces of the scaling read after
    O.run(1, True)
    scaled = O.forces.getPermForceUsed()      # (reading permF of a scene that never set one crashes YADE)
    discs = os.path.join(out, "state_discs.csv")
    with open(discs + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "material", "x_mm", "y_mm", "r_mm", "mass_kg", "weight_mass_kg"])
        for i, name, x, y, r, mass in rows:
            lift = O.forces.permF(i)[1] if scaled else 0.0
            w.writerow([i, name, "%.6f" % (x / MM), "%.6f" % (y / MM), "%.6f" % (r / MM), "%.9g" % mass,
                        "%.9g" % (mass - lift / g if g > 0 else mass)])
    os.replace(discs + ".tmp", discs)
    write_info(out, scene, cfg)


def write_contacts(out, kind, springs=(), ties=()):
    """state_contacts.csv: every real contact now (``kind``: {disc id: material}); the membrane's
    springs (``springs``, pairs of ids) are rows of kind ``spring``, those of them that are hoop
    ties across a column (``ties``) of kind ``tie``."""
    springs, ties = {frozenset(p) for p in springs}, {frozenset(p) for p in ties}
    contacts = os.path.join(out, "state_contacts.csv")
    with open(contacts + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id1", "id2", "kind", "cx_mm", "cy_mm", "fx_N", "fy_N", "lx_mm", "ly_mm"])
        for it in O.interactions:
            if not it.isReal:
                continue
            b1, b2 = O.bodies[it.id1], O.bodies[it.id2]
            both = it.id1 in kind and it.id2 in kind
            f = it.phys.normalForce + it.phys.shearForce
            cp = it.geom.contactPoint
            l = (b2.state.pos - b1.state.pos) if both else (0.0 * b1.state.pos)
            sort = "wall" if not both else "disc" if not is_spring(it, springs) else \
                "tie" if frozenset((it.id1, it.id2)) in ties else "spring"
            w.writerow([it.id1, it.id2, sort, "%.6f" % (cp[0] / MM), "%.6f" % (cp[1] / MM),
                        "%.9g" % f[0], "%.9g" % f[1], "%.6f" % (l[0] / MM), "%.6f" % (l[1] / MM)])
    os.replace(contacts + ".tmp", contacts)


def write_info(out, scene, cfg):
    """state.json: the geometry the region table needs."""
    m, p, g = cfg["model"], cfg["packing"], cfg["model"]["gravity_m_per_s2"]
    case = cfg["cases"][scene.case]
    info = {
        "case": scene.case, "seed": scene.seed, "scale": cfg["scale"], "column_build": cfg["columns"]["build"],
        "width_mm": m["width_mm"], "height_mm": m["height_mm"], "cushion_thickness_mm": m["cushion_thickness_mm"],
        "out_of_plane_thickness_mm": m["out_of_plane_thickness_mm"], "plate_width_mm": cfg["plate"]["width_mm"],
        "plate_x_mm": scene.plate_x / MM, "gravity_m_per_s2": g,
        # the plate's underside: the ground's surface under it (the cushion region's top)
        "surface_mm": (O.bodies[scene.plate].state.pos[1] - 0.5 * cfg["plate"]["thickness_mm"] * MM) / MM,
        "column_x_mm": [x / MM for x in scene.column_x], "column_radius_mm": case["column_radius_mm"],
        "reference_column_x_mm": [x / MM for x in column.column_centres(cfg)],
        "column_length_mm": case["column_length_mm"], "encasement_radius_mm": p["encasement_radius_mm"],
        "sand_radius_mm": [p["sand_radius_min_mm"], p["sand_radius_max_mm"]],
        "aggregate_radius_mm": [p["aggregate_radius_min_mm"], p["aggregate_radius_max_mm"]],
        "density_kg_m3": {k: cfg["materials"][k]["density_kg_m3"] for k in ("sand", "aggregate", "encasement")},
        "mass_scale": {"sand": 1.0, "aggregate": cfg["dem"]["aggregate_mass_scale"],
                       "encasement": cfg["dem"]["encasement_mass_scale"]},
        "zero_load_drift_mm": scene.zero_load_drift_mm, "complete": True,
    }
    with open(os.path.join(out, "state.json.tmp"), "w") as fh:
        json.dump(info, fh, indent=1, sort_keys=True)
    os.replace(os.path.join(out, "state.json.tmp"), os.path.join(out, "state.json"))
