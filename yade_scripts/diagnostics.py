"""Diagnostic loadings of a built model: the peak load held (creep test) and one slow loading up to
the peak and back (single loading), with the inertial number of the ramp.
"""
import csv
import math
import os
import time

from yade import *  # noqa: F401,F403
from yade import utils

import dem2d
from gesc.biaxial import inertial_number
from gesc.stress_ratio import increment_stress_ratio
from gesc.units import MM
from checkpoints import write_json
from loading import applied_force, install_plate_force, peak_record, settlement_mm, sine_table, stress_geometry
from run_record import RUN_FORMAT_VERSION
from scene import encasement_bodies


CREEP_RECORD_EVERY = 500     # steps between the rows of creep.csv


def creep_test(cfg, scene, ramp_steps, hold_steps, every=None, zero_load=False):
    """Settlement under the peak plate load held constant: does the built ground stop settling?

    The force rises over ``ramp_steps`` as the first quarter of the load cycle's sine, then stays at
    ``load.peak_load_N`` for ``hold_steps``. A ground in equilibrium under the load stops
    settling; one that creeps keeps going, and then no number of steps per cycle is quasi-static.
    ``zero_load``: no force at all, the plate's weight alone: the build's zero-load drift window
    continued, at the loading's damping, to see whether the drift dies out or goes on.
    Returns one row per ``every`` steps of the hold, the discs' positions before the load, at
    the peak and after the hold (:func:`disc_positions`), and the settlement at the peak (mm).
    """
    every = every or CREEP_RECORD_EVERY
    F, t0 = (0.0 if zero_load else cfg["load"]["peak_load_N"]), O.time
    times, mags = sine_table(t0, ramp_steps * O.dt, F, 0.5)       # the rise of a cycle's hump ...
    install_plate_force(scene, times + [t0 + (ramp_steps + hold_steps + every) * O.dt], mags + [F], wrap=False)
    positions = [disc_positions(scene)]
    O.run(ramp_steps, True)                                         # ... then the peak, held
    positions.append(disc_positions(scene))
    rise = settlement_mm(scene)
    rows, done, t_start = [], 0, time.time()
    while done < hold_steps:
        O.run(every, True)
        done += every
        rows.append({"hold_steps": done, "hold_time_s": done * O.dt, "plate_force_N": applied_force(),
                     "settlement_mm": settlement_mm(scene), "unbalanced_force": utils.unbalancedForce()})
        if len(rows) % 20 == 0 or done >= hold_steps:
            wall = time.time() - t_start
            dem2d.log("creep test: %d of %d steps held, settlement %.4f mm, elapsed %.0f s, ETA %.0f s" % (
                done, hold_steps, rows[-1]["settlement_mm"], wall, wall * (hold_steps - done) / done))
    positions.append(disc_positions(scene))
    return rows, positions, rise


SINGLE_LOADING_RECORDS = 10    # rows per ramp: every tenth of the peak load


def plate_inertial_number(plate_speed, plate_width, grain_diameter, density, pressure):
    """I of the plate's loading (gesc.biaxial.inertial_number): the shear rate v / D, the plate speed
    over its width (SI). NaN at zero pressure. I << 1e-3: quasi-static."""
    if pressure <= 0:
        return float("nan")
    return inertial_number(abs(plate_speed) / plate_width, grain_diameter, density, pressure)


def plate_contacts(scene):
    """How many discs the plate bears on now (its contacts that carry a force)."""
    return sum(1 for i in O.bodies[scene.plate].intrs()
               if i.isReal and (i.phys.normalForce + i.phys.shearForce).norm() > 0)


def single_loading(cfg, scene, ramp_steps, rest_steps, at_peak=None):
    """One slow loading of the built ground: the plate force up to the peak and back, no cycles.

    The force rises linearly from zero to ``load.peak_load_N`` in ``ramp_steps``, falls back to zero
    in as many, and stays at zero for ``rest_steps``. A row at rest before the ramp (``start``), at
    every tenth of the load on the way up and on the way down, and one after the rest: settlement, the head stresses and their
    ratio n, the encasement's share of the columns' force, and the inertial number of the ramp
    (:func:`plate_inertial_number`, the plate speed over the last tenth). ``at_peak``: a function called
    once, at the peak load (the state dump). Returns the rows.
    """
    F, t0 = cfg["load"]["peak_load_N"], O.time
    T = ramp_steps * O.dt
    install_plate_force(scene, [t0, t0 + T, t0 + 2 * T, t0 + 2 * T + (rest_steps + 1) * O.dt],
                        [0.0, F, 0.0, 0.0], wrap=False)
    geometry = stress_geometry(cfg, scene)
    D, t = cfg["plate"]["width_mm"] * MM, cfg["model"]["out_of_plane_thickness_mm"] * MM
    rmin, rmax = dem2d.gradation(cfg, "sand")
    d, rho = rmin + rmax, cfg["materials"]["sand"]["density_kg_m3"]
    every = max(1, ramp_steps // SINGLE_LOADING_RECORDS)
    # the head stresses at rest before the ramp: the load's increments of them are what an
    # elastic reference without self-weight (Balaam & Booker's cell, the elastic twin) gives
    rows = [dict(peak_record(scene, geometry), phase="start", load_fraction=0.0, steps=O.iter - scene.load_start_iter,
                 model_time_s=0.0, plate_speed_mm_per_s=0.0, inertial_number=float("nan"),
                 unbalanced_force=utils.unbalancedForce(), plate_contacts=plate_contacts(scene))]
    w_prev, t_start = settlement_mm(scene), time.time()
    plan = [("loading", k) for k in range(1, SINGLE_LOADING_RECORDS + 1)] + \
        [("unloading", k) for k in range(1, SINGLE_LOADING_RECORDS + 1)]
    for phase, k in plan:
        O.run(every, True)
        w = settlement_mm(scene)
        speed = (w - w_prev) * MM / (every * O.dt)
        w_prev = w
        force = applied_force()
        row = dict(peak_record(scene, geometry), phase=phase,
                   load_fraction=k / SINGLE_LOADING_RECORDS if phase == "loading" else 1 - k / SINGLE_LOADING_RECORDS,
                   steps=O.iter - scene.load_start_iter, model_time_s=O.time - t0,
                   plate_speed_mm_per_s=speed / MM,
                   inertial_number=plate_inertial_number(speed, D, d, rho, force / (D * t)),
                   unbalanced_force=utils.unbalancedForce(), plate_contacts=plate_contacts(scene))
        rows.append(row)
        if at_peak and phase == "loading" and k == SINGLE_LOADING_RECORDS:
            at_peak()
        wall = time.time() - t_start
        done = (len(rows) - 1) / (len(plan) + 1)
        dem2d.log("single loading: %s %.1f of the peak, settlement %.4f mm, n %.2f, elapsed %.0f s, ETA %.0f s"
                  % (phase, row["load_fraction"], w, row["stress_ratio"], wall, wall * (1 - done) / done))
    O.run(max(1, rest_steps), True)
    rows.append(dict(peak_record(scene, geometry), phase="rest", load_fraction=0.0, steps=O.iter - scene.load_start_iter,
                     model_time_s=O.time - t0, plate_speed_mm_per_s=(settlement_mm(scene) - w_prev) / (
                         max(1, rest_steps) * O.dt), inertial_number=float("nan"),
                     unbalanced_force=utils.unbalancedForce(), plate_contacts=plate_contacts(scene)))
    return rows


def write_single_loading(out, rows, scene, cfg, ramp_steps, rest_steps):
    """single_loading.csv (one row per tenth of the load) and single_loading.json (the summary)."""
    path = os.path.join(out, "single_loading.csv")
    cols = ["phase", "load_fraction", "plate_force_N", "settlement_peak_mm", "pile_stress_kPa", "soil_stress_kPa",
            "stress_ratio", "encasement_load_share", "steps", "model_time_s", "plate_speed_mm_per_s",
            "inertial_number", "unbalanced_force", "plate_contacts"]
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
    start = rows[0] if rows[0]["phase"] == "start" else None
    peak = [r for r in rows if r["phase"] == "loading"][-1]
    tenth = [r for r in rows if r["phase"] == "loading"][0]
    unloaded = [r for r in rows if r["phase"] == "unloading"][-1]
    rest = rows[-1]
    inertial = [r["inertial_number"] for r in rows if r["phase"] == "loading" and not math.isnan(r["inertial_number"])]
    write_json(os.path.join(out, "single_loading.json"), {
        "complete": True, "format_version": RUN_FORMAT_VERSION, "case": scene.case, "seed": scene.seed,
        "scale": cfg["scale"], "column_build": cfg["columns"]["build"], "ramp_steps": ramp_steps,
        "rest_steps": rest_steps, "dt_s": O.dt, "ramp_time_s": ramp_steps * O.dt,
        "local_damping": O.engines[-1].damping,
        "settlement_peak_mm": peak["settlement_peak_mm"], "settlement_at_tenth_mm": tenth["settlement_peak_mm"],
        "settlement_unloaded_mm": unloaded["settlement_peak_mm"], "settlement_after_rest_mm": rest["settlement_peak_mm"],
        # the plate may go on settling after the peak load (a lagging, yielding ground): the rebound
        # is read from the largest settlement, not from the one at the peak
        "settlement_max_mm": max(r["settlement_peak_mm"] for r in rows),
        "settlement_recovered_mm": max(r["settlement_peak_mm"] for r in rows) - rest["settlement_peak_mm"],
        "plate_contacts_peak": peak["plate_contacts"],
        "stress_ratio_peak": peak["stress_ratio"], "encasement_load_share_peak": peak["encasement_load_share"],
        "pile_stress_start_kPa": start["pile_stress_kPa"] if start else float("nan"),
        "soil_stress_start_kPa": start["soil_stress_kPa"] if start else float("nan"),
        # n of the load alone, from rest to the peak (the record's n includes the self-weight)
        "stress_ratio_increment_peak": increment_stress_ratio(peak["pile_stress_kPa"], peak["soil_stress_kPa"],
                                                              start["pile_stress_kPa"], start["soil_stress_kPa"])
        if start else float("nan"),
        "max_inertial_number": max(inertial) if inertial else float("nan"),
        "zero_load_drift_mm": scene.zero_load_drift_mm, "build_wall_s": scene.build_wall_s})


def disc_materials(scene):
    """{id: 'sand' | 'aggregate' | 'encasement'} of every disc of the scene (not the plate, not the walls)."""
    groups = (("sand", scene.sand), ("aggregate", scene.aggregate), ("encasement", encasement_bodies(scene)))
    return {i: name for name, ids in groups for i in ids}


def disc_positions(scene):
    """{id: (x, y)} of every disc of :func:`disc_materials`, m."""
    return {i: (O.bodies[i].state.pos[0], O.bodies[i].state.pos[1]) for i in disc_materials(scene)}


def creep_geometry(cfg, scene):
    """Where the creep test's displacement field is read, mm: the surface, the plate, the column
    footprints (the stress records' own, :func:`stress_geometry`; none in the control)."""
    _, _, xs, half_width, D, _, _, _ = stress_geometry(cfg, scene)
    return {"surface_y_mm": cfg["model"]["height_mm"], "plate_x_mm": scene.plate_x / MM, "plate_width_mm": D / MM,
            "column_x_mm": [x / MM for x in xs] if scene.column_x else [],
            "column_half_width_mm": half_width / MM if scene.column_x else None}


def write_creep_field(out, scene, positions):
    """creep_field.csv: each disc's position before the load and its displacement during the rise
    of the load and during the hold, mm (``positions``: before, at the peak, after the hold)."""
    before, loaded, held = positions
    kind = disc_materials(scene)
    path = os.path.join(out, "creep_field.csv")
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "material", "x_mm", "y_mm", "dx_load_mm", "dy_load_mm", "dx_hold_mm", "dy_hold_mm"])
        for i in sorted(before):
            (x0, y0), (x1, y1), (x2, y2) = before[i], loaded[i], held[i]
            w.writerow([i, kind[i], "%.6f" % (x0 / MM), "%.6f" % (y0 / MM), "%.6f" % ((x1 - x0) / MM),
                        "%.6f" % ((y1 - y0) / MM), "%.6f" % ((x2 - x1) / MM), "%.6f" % ((y2 - y1) / MM)])
    os.replace(path + ".tmp", path)


def write_creep(out, test, scene, ramp_steps, cfg, zero_load=False):
    rows, positions, rise = test
    write_creep_field(out, scene, positions)
    path = os.path.join(out, "creep.csv")
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
    write_json(os.path.join(out, "creep.json"), {"case": scene.case, "ramp_steps": ramp_steps, "dt_s": O.dt,
                                                 "local_damping": O.engines[-1].damping,
                                                 "held_force_N": 0.0 if zero_load else cfg["load"]["peak_load_N"],
                                                 "hold_steps": rows[-1]["hold_steps"],
                                                 "settlement_rise_mm": rise,
                                                 "settlement_hold_mm": rows[-1]["settlement_mm"] - rise,
                                                 "geometry": creep_geometry(cfg, scene), "complete": True})
