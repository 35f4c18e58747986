"""The search of the model time per load cycle: candidates run one cycle each from the same built
model, each against twice its time, resumable from its own progress file; and how a run's count
of steps per cycle follows from the time (its case's own time step).
"""
import hashlib
import json
import os
import time

# the repository, under which results/<scale>/ lies (read before `from yade import *`, which
# rebinds __file__ to YADE's own)
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

from yade import *  # noqa: E402,F401,F403

import dem2d  # noqa: E402
from gesc.config import CANDIDATE_IGNORES, without_keys  # noqa: E402
from gesc.rate_choice import criterion_text, judge, time_key  # noqa: E402
from gesc.units import MM  # noqa: E402
from checkpoints import load_tmp, write_json  # noqa: E402
from diagnostics import plate_inertial_number  # noqa: E402
from loading import install_load, peak_record, settlement_mm, stress_geometry  # noqa: E402
from scene import Scene, build_settings  # noqa: E402


# the search's result file
STEPS_FILE = "steps_per_cycle.json"


# what the search keeps in --out while it runs, so that an interrupted one resumes (``--resume``):
# the results of the candidates done
CALIBRATION_PROGRESS = "step_calibration_progress.json"

# the loading half of a candidate's cycle is run in this many chunks: the plate's speed is read
# over each, and its largest value gives the peak inertial number
SPEED_CHUNKS = 10


def calibration_identity(cfg, scene):
    """What a candidate's first cycle depends on: the built scene, what it was built from (with the
    micro-parameters), the load and the dem settings but those it ignores (gesc/config.py:
    CANDIDATE_IGNORES: what only the loading run reads, the search's own settings, the threads).

    A progress file of another identity (another build, material or load) is not resumed from.
    """
    settings = build_settings(cfg, scene.case)
    settings.update(without_keys({"load": cfg["load"], "dem": cfg["dem"]}, *CANDIDATE_IGNORES))
    return hashlib.sha256(json.dumps({"config": settings, "built_scene": json.loads(scene.to_json())},
                                     sort_keys=True, default=str).encode()).hexdigest()


def calibration_progress(out, identity, resume):
    """The candidates done so far ({time_key: result}). Without ``resume``, or with a file of another
    identity, the file is removed: a fresh start."""
    prog = os.path.join(out, CALIBRATION_PROGRESS)
    done = {}
    if resume and os.path.exists(prog):
        with open(prog) as fh:
            saved = json.load(fh)
        if saved.get("identity") == identity:
            done = saved["results"]
        else:
            dem2d.log("step calibration: %s is of another build or config; starting afresh" % prog)
            resume = False
    if not resume and os.path.exists(prog):
        os.remove(prog)
    return done


def first_cycle(cfg, scene, T):
    """One load cycle of ``T`` s of model time from the built model (O.loadTmp "built").

    Returns the first peak's settlement (mm), its stress ratio n and encasement share, the
    settlement left at the end of the cycle (mm), the steps, and the peak inertial number of the
    loading half: I = (v_max / D) d sqrt(rho / p) (:func:`diagnostics.plate_inertial_number`),
    v_max the plate's largest speed over the tenths of the loading half, D the plate width, d the
    mean sand diameter, rho the sand's density and p the peak plate pressure F_peak / (D t).
    """
    s = Scene.from_json(scene.to_json())
    load_tmp("built", cfg, s)
    steps = steps_at_model_time(T, O.dt)
    install_load(cfg, s, steps)
    geometry = stress_geometry(cfg, s)
    D, t = cfg["plate"]["width_mm"] * MM, cfg["model"]["out_of_plane_thickness_mm"] * MM
    rmin, rmax = dem2d.gradation(cfg, "sand")
    pressure = cfg["load"]["peak_load_N"] / (D * t)
    half, done, w_prev, v_max, t_wall = steps // 2, 0, settlement_mm(s), 0.0, time.time()
    chunk = max(1, half // SPEED_CHUNKS)
    while done < half:
        n = min(chunk, half - done)
        O.run(n, True)
        done += n
        w = settlement_mm(s)
        v_max, w_prev = max(v_max, (w - w_prev) * MM / (n * O.dt)), w
    peak = peak_record(s, geometry)
    O.run(steps - half, True)
    return {"cycle_model_time_s": T, "steps": steps, "peak_mm": peak["settlement_peak_mm"],
            "stress_ratio": peak["stress_ratio"], "encasement_load_share": peak["encasement_load_share"],
            "residual_mm": settlement_mm(s), "plate_speed_max_mm_per_s": v_max / MM,
            "inertial_number": plate_inertial_number(v_max, D, rmin + rmax, cfg["materials"]["sand"]["density_kg_m3"],
                                                     pressure),
            "wall_s": time.time() - t_wall}


def search_steps_per_cycle(cfg, scene, out, resume=False, stop_after=None):
    """The model time per cycle: the shortest candidate whose first cycle the one twice as long confirms.

    Candidates (``dem.step_calibration.candidates_s``, each twice the one before) run one cycle
    each, in increasing order, from the same built model. A time T passes when, against 2T, its
    first-peak settlement and first-peak stress ratio n are within ``dem.step_calibration.tolerance``
    and its peak inertial number (:func:`first_cycle`) is at most
    ``dem.step_calibration.inertial_number_limit`` (the quasi-static bound), each by a margin of at
    least ``min_margin`` (:func:`gesc.rate_choice.judge`). The first T that passes is taken; the
    longer candidates are not run. Without one, the longest candidate is taken and ``converged``
    is false. The settlement a cycle leaves behind is recorded with its change, not judged.

    Resumable: each candidate's result goes to ``out``/step_calibration_progress.json when it is
    done; with ``resume`` the candidates done are read back, not run again. ``stop_after``: return
    None after this many candidates run by this process (tests of resume).
    """
    sc = cfg["dem"]["step_calibration"]
    tol, cands = sc["tolerance"], sorted(sc["candidates_s"])
    limit, min_margin = sc["inertial_number_limit"], sc["min_margin"]
    if os.path.exists(os.path.join(out, STEPS_FILE)):    # an earlier answer is not this one's
        os.remove(os.path.join(out, STEPS_FILE))
    identity = calibration_identity(cfg, scene)
    done = calibration_progress(out, identity, resume)
    O.saveTmp("built")
    results, chosen, run = {}, None, 0
    for T in cands:
        key = time_key(T)
        if key in done:
            results[key] = done[key]
            dem2d.log("step calibration: %g s per cycle done before (%s), first peak %.4f mm"
                      % (T, CALIBRATION_PROGRESS, results[key]["peak_mm"]))
        else:
            if stop_after is not None and run >= stop_after:
                dem2d.log("step calibration: stopped after %d candidates (--stop-after-cycle)" % run)
                return None
            results[key] = first_cycle(cfg, scene, T)
            run += 1
            write_json(os.path.join(out, CALIBRATION_PROGRESS), {"identity": identity, "results": results})
        r = results[key]
        dem2d.log("step calibration: %g s per cycle (%d steps) -> first peak %.4f mm, n %.3f, left %.4f mm, I %.2g"
                  " (candidate %d of %d)" % (T, r["steps"], r["peak_mm"], r["stress_ratio"], r["residual_mm"],
                                             r["inertial_number"], cands.index(T) + 1, len(cands)))
        half = results.get(time_key(T / 2))
        if half is None:
            continue
        half.update(judge(half, r, tol, limit, min_margin))
        change, m = half["change_against_double"], half["margins"]
        dem2d.log("step calibration: %g s against %g s: first peak %s (margin %s), n %s (margin %s), I %.2g"
                  " (limit %.2g, margin %s; at least %g each): %s"
                  % (T / 2, T, percent(change["peak"]), _margin(m["peak"]), percent(change["stress_ratio"]),
                     _margin(m["stress_ratio"]), half["inertial_number"], limit, _margin(m["inertial_number"]),
                     min_margin, "passes" if half["passes"] else "does not pass"))
        if half["passes"]:
            chosen = T / 2
            break
    converged = chosen is not None
    if chosen is None:
        chosen = cands[-1]
    return {"cycle_model_time_s": chosen, "steps_per_cycle": results[time_key(chosen)]["steps"],
            "converged": converged,
            "criterion": criterion_text(tol, limit, min_margin), "tolerance": tol, "min_margin": min_margin,
            "case": scene.case, "results": results, "dt_s": O.dt, "inertial_number_limit": limit,
            "local_damping": O.engines[-1].damping}


def percent(change):
    return "n/a" if change is None else "%+.1f %%" % (100 * change)


def _margin(m):
    return "n/a" if m is None else "%.2g" % m


def steps_per_cycle(cfg, args):
    """--steps-per-cycle, else --steps-file, else as ``dem.steps_per_cycle_source`` says.

    ``config``: the config's ``dem.steps_per_cycle``, whatever search lies in results/.
    ``calibration``: the scale's search (results/<scale>/steps_per_cycle.json) if it exists, else
    the config's model time; its model time per cycle is put in ``cfg`` (``dem.cycle_model_time_s``)
    and None is returned. ``model_time``: None, the count follows from the scene's time step
    (:func:`model_time_steps`). ``args.cycle_time_factor`` (the rate band: 2) multiplies the
    count or the model time. Where the count came from is kept in ``args.steps_per_cycle_source``
    (for run.json).
    """
    factor = getattr(args, "cycle_time_factor", 1.0)     # (bench_dem's namespace has none)
    tag = "" if factor == 1 else ", times %g (--cycle-time-factor)" % factor
    source = cfg["dem"]["steps_per_cycle_source"]
    if args.steps_per_cycle:
        args.steps_per_cycle_source = "--steps-per-cycle" + tag
        return int(args.steps_per_cycle * factor)
    if not args.steps_file and source == "config":
        args.steps_per_cycle_source = "config (dem.steps_per_cycle_source: config)" + tag
        return int(cfg["dem"]["steps_per_cycle"] * factor)
    default = os.path.join(REPO, "results", cfg["scale"], STEPS_FILE)
    if not args.steps_file and source == "calibration" and os.path.exists(default):
        args.steps_file = default
    if args.steps_file:
        with open(args.steps_file) as fh:
            found = json.load(fh)
        args.steps_per_cycle_source = "steps-per-cycle search (%s)%s" % (os.path.relpath(args.steps_file, REPO), tag)
        if "cycle_model_time_s" not in found:     # a file of counts: the count itself
            return int(found["steps_per_cycle"] * factor)
        cfg["dem"]["cycle_model_time_s"] = float(found["cycle_model_time_s"]) * factor
        return None
    args.steps_per_cycle_source = ("model time (dem.cycle_model_time_s: %g s per cycle at the case's time step)"
                                   % (cfg["dem"]["cycle_model_time_s"] * factor)) + tag
    cfg["dem"]["cycle_model_time_s"] *= factor
    return None


def steps_at_model_time(T, dt):
    """Steps of one load cycle of ``T`` s of model time at the time step ``dt`` (s): the nearest even
    number, at least 20. One model time for every case is one loading rate, whatever time step
    each case's particles allow."""
    return max(20, 2 * int(round(0.5 * T / dt)))


def model_time_steps(cfg, dt):
    """:func:`steps_at_model_time` of ``dem.cycle_model_time_s``."""
    return steps_at_model_time(cfg["dem"]["cycle_model_time_s"], dt)


def count_at(cfg, steps, dt):
    """The steps per cycle of a loading run: ``steps`` as :func:`steps_per_cycle` chose them, or
    (``None``: dem.steps_per_cycle_source model_time) :func:`model_time_steps` at the scene's ``dt``."""
    if steps is not None:
        return steps
    steps = model_time_steps(cfg, dt)
    dem2d.log("steps per cycle: %g s of model time per cycle at dt %.3e s: %d steps"
              % (cfg["dem"]["cycle_model_time_s"], dt, steps))
    return steps
