"""The plate load and the cycle loop: the half-sine force in C++, continuous or staged cycles, the
records at the load peak (settlement, head stresses, n), checkpoints every few cycles.
"""
import math
import os
import time

from yade import *  # noqa: F401,F403
from yade import utils

import column as col
import dem2d
import recorders as rec
from gesc import staged_loading
from gesc.units import KPA, MM
from checkpoints import checkpoint
from scene import encasement_bodies, membrane_pairs, reference_radius


FORCE_TABLE_POINTS = 64

FINE_CHUNKS = 32


def sine_table(t0, duration, peak, phase_span):
    """(times, magnitudes): F = peak sin(pi * phase_span * k / n) over [t0, t0 + duration], n = FORCE_TABLE_POINTS."""
    n = FORCE_TABLE_POINTS
    return ([t0 + duration * k / n for k in range(n + 1)],
            [peak * math.sin(math.pi * phase_span * k / n) for k in range(n + 1)])


def install_plate_force(scene, times, magnitudes, wrap):
    """The plate's downward force as a table in time, in C++ (before the integrator).

    Replaces the plate force engine if there is one: there is only ever one plate force.
    """
    eng = InterpolatingDirectedForceEngine(ids=[scene.plate], times=times, magnitudes=magnitudes,
                                           direction=(0, -1, 0), wrap=wrap, label="plateLoad")
    others = [e for e in O.engines if e.label != "plateLoad"]
    O.engines = others[:-1] + [eng] + [others[-1]]


def install_load(cfg, scene, steps):
    """Half-sine plate force, one hump per cycle, in C++: F = F_peak sin(pi * phase)."""
    t0 = O.time
    install_plate_force(scene, *sine_table(t0, steps * O.dt, cfg["load"]["peak_load_N"], 1.0), wrap=True)
    scene.load_start_iter, scene.load_start_time = O.iter, t0


def start_loading(cfg, scene, steps):
    """The continuous protocol's force table, or (staged) zero force until the first level."""
    if staged(cfg):
        install_plate_force(scene, [O.time], [0.0], wrap=False)
        scene.load_start_iter, scene.load_start_time = O.iter, O.time
    else:
        install_load(cfg, scene, steps)


def staged(cfg):
    """True when the cycles are staged (dem.loading_protocol: staged; gesc/staged_loading.py)."""
    return cfg["dem"]["loading_protocol"] == "staged"


def hold_until_rest(scene, st, level_start_mm):
    """Run check windows at the present force until the plate is at rest (staged cycle).

    ``level_start_mm``: the settlement when the level began (before its ramp), for a tolerance
    relative to the level's own settlement (``rest_fraction``). Returns (steps held, at rest,
    the tolerance of the last window, mm): at most ``max_steps_per_level``; a level ended by
    that limit is not at rest and is counted in stages.csv and run.json.
    """
    held, w = 0, settlement_mm(scene)
    while True:
        O.run(st["window_steps"], True)
        held += st["window_steps"]
        w_now = settlement_mm(scene)
        tolerance = staged_loading.rest_tolerance_mm(w_now - level_start_mm, st["rest_settlement_mm"],
                                                     st["rest_fraction"])
        if staged_loading.at_rest(w_now - w, utils.unbalancedForce(), tolerance, st["max_unbalanced_force"]):
            return held, True, tolerance
        if held >= st["max_steps_per_level"]:
            return held, False, tolerance
        w = w_now


def run_staged_cycle(cfg, scene, geometry, k):
    """Cycle ``k`` as force levels of the half-sine, each ramped to in ``ramp_steps`` and held to rest.

    Returns (the peak record of history.csv, read at rest at the peak level; one stages.csv row
    per level; the cycle's steps).
    """
    st = cfg["dem"]["staged_loading"]
    levels = staged_loading.cycle_levels(cfg["load"]["peak_load_N"], st["levels_per_half_cycle"])
    peak_at = staged_loading.peak_level_index(st["levels_per_half_cycle"])
    rows, steps, previous, peak = [], 0, 0.0, None
    for j, force in enumerate(levels):
        level_start = settlement_mm(scene)
        install_plate_force(scene, [O.time, O.time + st["ramp_steps"] * O.dt], [previous, force], wrap=False)
        O.run(st["ramp_steps"], True)
        held, rest, tolerance = hold_until_rest(scene, st, level_start)
        steps += st["ramp_steps"] + held
        rows.append({"cycle": k, "level": j + 1, "phase": (j + 1) / len(levels), "plate_force_N": applied_force(),
                     "settlement_mm": settlement_mm(scene), "level_steps": st["ramp_steps"] + held,
                     "cycle_steps": steps, "at_rest": int(rest), "unbalanced_force": utils.unbalancedForce(),
                     "rest_tolerance_mm": tolerance})
        dem2d.log("cycle %d, level %d of %d: %.0f N, settlement %.4f mm, %d steps%s" % (
            k, j + 1, len(levels), force, rows[-1]["settlement_mm"], rows[-1]["level_steps"],
            "" if rest else ", not at rest (max_steps_per_level)"))
        if j == peak_at:
            peak = peak_record(scene, geometry)
        previous = force
    return peak, rows, steps


def settlement_mm(scene):
    return (scene.y_ref - O.bodies[scene.plate].state.pos[1]) / MM


def applied_force():
    for e in O.engines:
        if e.label == "plateLoad":
            return abs(e.force[1])
    return 0.0


def run_cycles(cfg, scene, steps, n_cycles, out, bare=False, stop_after=None):
    """Apply cycles scene.cycle+1 .. n_cycles, recording and checkpointing."""
    d = cfg["dem"]
    geometry = stress_geometry(cfg, scene)
    fine = set(d["fine_record_cycles"])
    half = steps // 2
    if not bare:
        history = rec.CsvLog(os.path.join(out, "history.csv"), rec.HISTORY_COLUMNS)
        fine_log = rec.CsvLog(os.path.join(out, "fine.csv"), rec.FINE_COLUMNS)
        enc_log = rec.CsvLog(os.path.join(out, "encasement.csv"), rec.ENCASEMENT_COLUMNS)
        for log_ in (history, fine_log, enc_log):
            log_.truncate_after_cycle(scene.cycle)
        if scene.cycle == 0:
            enc_log.append(rec.encasement_rows(0, scene.chains))
        if staged(cfg):
            stage_log = rec.CsvLog(os.path.join(out, "stages.csv"), rec.STAGE_COLUMNS)
            stage_log.truncate_after_cycle(scene.cycle)
    t_wall = time.time()
    wall_before = scene.loading_wall_s     # loading time of earlier attempts (resumes)
    first = scene.cycle + 1
    it0 = O.iter
    for k in range(first, n_cycles + 1):
        if bare:
            O.run(steps, True)
            scene.cycle = k
            continue
        if staged(cfg):
            peak, rows, cycle_steps = run_staged_cycle(cfg, scene, geometry, k)
            stage_log.append(rows)
            if k in fine:
                fine_log.append([{"cycle": k, "step_in_cycle": r["cycle_steps"], "phase": r["phase"],
                                  "plate_force_N": r["plate_force_N"], "settlement_mm": r["settlement_mm"],
                                  "pile_stress_kPa": float("nan"), "soil_stress_kPa": float("nan")}
                                 for r in rows])
            scene.levels_not_at_rest = getattr(scene, "levels_not_at_rest", 0) + sum(1 - r["at_rest"] for r in rows)
        elif k in fine:
            rows, done_steps = [], 0
            marks = sorted(set([int(round(steps * j / FINE_CHUNKS)) for j in range(1, FINE_CHUNKS + 1)] + [half]))
            for mark in marks:
                O.run(mark - done_steps, True)
                done_steps = mark
                stresses = _head_stresses(scene, geometry)
                rows.append({"cycle": k, "step_in_cycle": mark, "phase": mark / steps,
                             "plate_force_N": applied_force(), "settlement_mm": settlement_mm(scene),
                             "pile_stress_kPa": stresses[0] / KPA, "soil_stress_kPa": stresses[1] / KPA})
                if mark == half:
                    peak = peak_record(scene, geometry, stresses)
            fine_log.append(rows)
        else:
            O.run(half, True)
            peak = peak_record(scene, geometry)
            O.run(steps - half, True)
        broken, _ = rec.bond_state(scene.pairs)
        unloaded = unloaded_record(scene, geometry)
        scene.cycle = k
        elapsed = wall_before + time.time() - t_wall
        history.append([dict(peak, cycle=k, settlement_residual_mm=settlement_mm(scene), broken_bonds=broken,
                             elapsed_s=elapsed, **unloaded)])
        rate = (O.iter - it0) / max(1e-9, time.time() - t_wall)
        per_cycle = (O.iter - it0) / (k - first + 1) if staged(cfg) else steps   # staged: the mean so far
        eta = (n_cycles - k) * per_cycle / max(rate, 1e-9)
        dem2d.log("cycle %d of %d  settlement %.3f mm  n %.2f  elapsed %.0f s  ETA %.0f s  %.0f steps/s%s" % (
            k, n_cycles, peak["settlement_peak_mm"], peak["stress_ratio"], elapsed, eta, rate,
            "  %d steps in the cycle, %d levels not at rest so far" % (cycle_steps, scene.levels_not_at_rest)
            if staged(cfg) else ""))
        if k % d["checkpoint_every_cycles"] == 0 or k == n_cycles:
            enc_log.append(rec.encasement_rows(k, scene.chains))
            if d.get("vtk"):
                _vtk(out, k)
        if k % d["checkpoint_every_cycles"] == 0 and k < n_cycles:
            scene.loading_wall_s = elapsed
            checkpoint(scene, out)
        if stop_after is not None and k >= stop_after:
            scene.loading_wall_s = elapsed
            checkpoint(scene, out)
            dem2d.log("stopping after cycle %d as asked (--stop-after-cycle)" % k)
            return False
    scene.loading_wall_s = wall_before + time.time() - t_wall
    return True


def stress_geometry(cfg, scene):
    """Where the stresses at the load peak are read, SI: (column-head level y, band height below it,
    footprint centres, footprint half-width, plate width, out-of-plane thickness, encasement disc ids).

    The footprint of a column is the encased column, aggregate and encasement: |x - x_c| <= r + 2 r_g.
    The control case has no column: it reads the same footprints as the widest column's cases (the
    same centres and width), so that its ratio shows what those places carry in plain sand.
    """
    m = cfg["model"]
    rg = cfg["packing"]["encasement_radius_mm"] * MM
    radius = scene.column_radius or reference_radius(cfg)
    xs = scene.column_x or (col.column_centres(cfg) if radius else [])
    chain = frozenset(encasement_bodies(scene))
    return ((m["height_mm"] - m["cushion_thickness_mm"]) * MM, cfg["dem"]["stress_band_mm"] * MM, xs,
            radius + 2 * rg, cfg["plate"]["width_mm"] * MM, m["out_of_plane_thickness_mm"] * MM, chain,
            membrane_pairs(scene))


def _head_stresses(scene, geometry):
    """(column stress, soil stress, encasement share) at the column heads now, Pa; NaN without columns."""
    y_h, band, xs, half_width, D, t, chain, springs = geometry
    return (rec.head_stresses(y_h, band, xs, half_width, scene.plate_x, D, t, chain, springs) if xs
            else (float("nan"),) * 3)


def peak_record(scene, geometry, stresses=None):
    """The history.csv entries read at the load peak (settlement, force, stresses, their ratio);
    ``stresses``: the head stresses (_head_stresses) if they were just read at this step."""
    sc, ss, share = stresses if stresses is not None else _head_stresses(scene, geometry)
    return {"settlement_peak_mm": settlement_mm(scene), "plate_force_N": applied_force(),
            "pile_stress_kPa": sc / KPA, "soil_stress_kPa": ss / KPA,
            "stress_ratio": sc / ss if ss and ss > 0 else float("nan"), "encasement_load_share": share}


def unloaded_record(scene, geometry):
    """The history.csv entries read at the end of a cycle, the plate at zero load: the head stresses
    (kPa) that, with the peak's, give the n of the cycle's unloading (the part it gives back)."""
    sc, ss, _ = _head_stresses(scene, geometry)
    return {"pile_stress_unloaded_kPa": sc / KPA, "soil_stress_unloaded_kPa": ss / KPA}


def _vtk(out, k):
    from yade import export
    os.makedirs(os.path.join(out, "vtk"), exist_ok=True)
    export.VTKExporter(os.path.join(out, "vtk", "cycle%05d" % k)).exportSpheres(what=dict(dispY="b.state.displ()[1]"))
