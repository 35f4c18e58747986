"""The steps-per-cycle search: candidates run from the same built model, each against twice as many
steps, resumable from its own progress file.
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
from gesc.convergence import accumulated_settlement, relative_change  # noqa: E402
from checkpoints import load_scene, load_tmp, save_scene, write_json  # noqa: E402
from loading import install_load, settlement_mm  # noqa: E402
from scene import Scene, build_settings  # noqa: E402


# the search's result file
STEPS_FILE = "steps_per_cycle.json"


CALIBRATION_TOLERANCE = 0.05   # a count passes within 5 % of twice as many steps


# what the step calibration keeps in --out while it runs, so that an interrupted one resumes
# (``--resume``): the results of the candidates done, and the candidate running, cycle by cycle
CALIBRATION_PROGRESS = "step_calibration_progress.json"

CALIBRATION_CHECKPOINT = "step_calibration_checkpoint.yade.gz"


def calibration_identity(cfg, scene):
    """What a candidate's peaks depend on: the built scene, what it was built from (with the
    micro-parameters), the load and the dem settings but those it ignores (gesc/config.py:
    CANDIDATE_IGNORES: what only the loading run reads, the candidate list, the threads).

    A progress file or checkpoint of another identity (another build, material, load or
    criterion) is not resumed from.
    """
    settings = build_settings(cfg, scene.case)
    settings.update(without_keys({"load": cfg["load"], "dem": cfg["dem"]}, *CANDIDATE_IGNORES))
    return hashlib.sha256(json.dumps({"config": settings, "built_scene": json.loads(scene.to_json())},
                                     sort_keys=True, default=str).encode()).hexdigest()


def calibration_progress(out, identity, resume):
    """The candidates done so far ({steps: result}) and the running candidate's checkpoint (or None).

    Without ``resume``, or with files of another identity, both are removed: a fresh start.
    """
    prog, ck = os.path.join(out, CALIBRATION_PROGRESS), os.path.join(out, CALIBRATION_CHECKPOINT)
    done = {}
    if resume and os.path.exists(prog):
        with open(prog) as fh:
            saved = json.load(fh)
        if saved.get("identity") == identity:
            done = {int(k): v for k, v in saved["results"].items()}
        else:
            dem2d.log("step calibration: %s is of another build or config; starting afresh" % prog)
            resume = False
    if not resume:
        for f in (prog, ck):
            if os.path.exists(f):
                os.remove(f)
    return done, (ck if resume and os.path.exists(ck) else None)


def calibration_candidate(cfg, scene, steps, n_cycles, identity, out, checkpoint_path, budget):
    """Run (or go on with) one candidate of the step calibration: ``n_cycles`` cycles of ``steps``.

    ``checkpoint_path``: the running candidate's checkpoint, or None; it is resumed when it is of
    this identity and count, else the candidate starts from the built model (O.loadTmp "built").
    ``budget``: the cycles this process may still run (None: no limit; tests of resume).
    Returns (peaks mm, the scene, wall s, the cycle resumed after or None, the cycles run), peaks
    short of ``n_cycles`` when the budget ran out; the checkpoint is written after every cycle.
    """
    s, peaks, wall_before, resumed_after = None, [], 0.0, None
    if checkpoint_path:
        s = load_scene(checkpoint_path, cfg)
        state = json.loads(O.tags["gesc_step_calibration"])
        if state["identity"] == identity and state["steps"] == steps:
            peaks, wall_before, resumed_after = state["peaks_mm"], state["wall_s"], len(state["peaks_mm"])
            dem2d.log("step calibration: resumed %d steps/cycle after cycle %d" % (steps, resumed_after))
        else:
            s = None
    if s is None:
        s = Scene.from_json(scene.to_json())
        load_tmp("built", cfg, s)
        install_load(cfg, s, steps)
    t_wall, run = time.time() - wall_before, 0
    while len(peaks) < n_cycles and (budget is None or run < budget):
        O.run(steps // 2, True)
        peaks.append(settlement_mm(s))
        O.run(steps - steps // 2, True)
        run += 1
        k, wall = len(peaks), time.time() - t_wall
        dem2d.log("step calibration: %d steps/cycle, cycle %d of %d, peak %.4f mm, elapsed %.0f s, ETA %.0f s,"
                  " %.0f steps/s" % (steps, k, n_cycles, peaks[-1], wall, wall * (n_cycles - k) / k, k * steps / wall))
        if k < n_cycles:
            O.tags["gesc_step_calibration"] = json.dumps({"identity": identity, "steps": steps,
                                                          "peaks_mm": peaks, "wall_s": wall})
            save_scene(s, os.path.join(out, CALIBRATION_CHECKPOINT))
    return peaks, s, time.time() - t_wall, resumed_after, run


def search_steps_per_cycle(cfg, scene, out, resume=False, stop_after=None):
    """Smallest steps per cycle whose settlement is within 5 % of the count twice as large.

    Two quantities must agree with the double count, both within 5 %: the peak settlement after
    ``dem.step_calibration.cycles`` cycles, and the settlement accumulated from the peak of cycle
    ``dem.step_calibration.accumulation_from_cycle`` to that last peak. The second is what 1500
    cycles are made of: a count can match the first after 3 cycles and still ratchet faster over
    hundreds (README, "the step criterion"). The candidates run in increasing order from the same
    built model; the search stops at the first count whose double meets both (the larger counts
    cost the most and decide nothing more). Without such a pair the largest candidate is taken and
    ``converged`` is false.

    Resumable: each candidate's result goes to ``out``/step_calibration_progress.json when it is
    done, and the running candidate is checkpointed after every cycle. With ``resume`` the
    candidates done are read back (not run again) and the running one continues from its last
    cycle (not bit-identical, like every YADE resume). ``stop_after``: return None after this
    many calibration cycles of this process, counted over the candidates (tests of resume).
    """
    sc = cfg["dem"]["step_calibration"]
    n_cycles, k0 = sc["cycles"], sc["accumulation_from_cycle"]
    cands = sorted(cfg["dem"]["steps_per_cycle_candidates"])
    if os.path.exists(os.path.join(out, STEPS_FILE)):    # an earlier answer is not this one's
        os.remove(os.path.join(out, STEPS_FILE))
    identity = calibration_identity(cfg, scene)
    done, checkpoint_path = calibration_progress(out, identity, resume)
    O.saveTmp("built")
    results, chosen, resumed, cycles_run = {}, None, [], 0
    for steps in cands:
        if stop_after is not None and cycles_run >= stop_after:
            dem2d.log("step calibration: stopped after %d cycles (--stop-after-cycle)" % cycles_run)
            return None
        if steps in done and len(done[steps]["peaks_mm"]) == n_cycles:
            results[steps] = done[steps]
            peaks = results[steps]["peaks_mm"]
            dem2d.log("step calibration: %d steps/cycle done before (%s), peak %.4f mm"
                      % (steps, CALIBRATION_PROGRESS, peaks[-1]))
        else:
            peaks, s, wall, resumed_after, run = calibration_candidate(
                cfg, scene, steps, n_cycles, identity, out, checkpoint_path,
                None if stop_after is None else stop_after - cycles_run)
            checkpoint_path, cycles_run = None, cycles_run + run
            if resumed_after is not None:
                resumed.append({"steps": steps, "after_cycle": resumed_after})
            if len(peaks) < n_cycles:
                dem2d.log("step calibration: stopped after cycle %d of %d steps/cycle (--stop-after-cycle)"
                          % (len(peaks), steps))
                return None
            results[steps] = {"peak_mm": peaks[-1], "residual_mm": settlement_mm(s),
                              "accumulated_mm": accumulated_settlement(peaks, k0), "peaks_mm": peaks, "wall_s": wall}
            write_json(os.path.join(out, CALIBRATION_PROGRESS), {
                "identity": identity, "results": {str(k): v for k, v in results.items()}})
            if os.path.exists(os.path.join(out, CALIBRATION_CHECKPOINT)):
                os.remove(os.path.join(out, CALIBRATION_CHECKPOINT))
        half = results.get(steps // 2) if steps % 2 == 0 else None
        change = None
        if half:
            change = {"peak": relative_change(half["peak_mm"], peaks[-1]),
                      "accumulated": relative_change(half["accumulated_mm"], results[steps]["accumulated_mm"])}
            half["change_against_double"] = change["peak"]
            half["accumulated_change_against_double"] = change["accumulated"]
        dem2d.log("step calibration: %d steps/cycle -> peak %.4f mm, accumulated from cycle %d %.4f mm, residual"
                  " %.4f mm%s" % (steps, peaks[-1], k0, results[steps]["accumulated_mm"], results[steps]["residual_mm"],
                                  "" if change is None else ", %d steps/cycle differs by %s (peak), %s (accumulated)"
                                  % (steps // 2, percent(change["peak"]), percent(change["accumulated"]))))
        if change is not None and all(c is not None and abs(c) <= CALIBRATION_TOLERANCE for c in change.values()):
            chosen = steps // 2
            break
    converged = chosen is not None
    if chosen is None:
        chosen = cands[-1]
    return {"steps_per_cycle": chosen, "converged": converged,
            "criterion": "peak settlement after %d cycles and the settlement accumulated from the peak of cycle %d"
                         " to it both within %g %% of the count twice as large" % (n_cycles, k0, 100 * CALIBRATION_TOLERANCE),
            "cycles": n_cycles, "accumulation_from_cycle": k0, "case": scene.case,
            "results": {str(k): v for k, v in results.items()}, "dt_s": O.dt,
            "local_damping": O.engines[-1].damping, "resumed": resumed}


def percent(change):
    return "n/a" if change is None else "%+.1f %%" % (100 * change)


def steps_per_cycle(cfg, args):
    """--steps-per-cycle, else --steps-file, else as ``dem.steps_per_cycle_source`` says.

    ``config``: the config's ``dem.steps_per_cycle``, whatever step calibration lies in results/.
    ``calibration``: the scale's step calibration (results/<scale>/steps_per_cycle.json) if it
    exists, else the config's count (a run by hand before any calibration). ``model_time``: None,
    the count follows from the scene's time step (:func:`model_time_steps`).
    Where the count came from is kept in ``args.steps_per_cycle_source`` (for run.json).
    """
    if args.steps_per_cycle:
        args.steps_per_cycle_source = "--steps-per-cycle"
        return args.steps_per_cycle
    if not args.steps_file and cfg["dem"]["steps_per_cycle_source"] == "model_time":
        args.steps_per_cycle_source = ("model time (dem.cycle_model_time_s: %g s per cycle at the case's time step)"
                                       % cfg["dem"]["cycle_model_time_s"])
        return None
    if not args.steps_file and cfg["dem"]["steps_per_cycle_source"] == "config":
        args.steps_per_cycle_source = "config (dem.steps_per_cycle_source: config)"
        return int(cfg["dem"]["steps_per_cycle"])
    default = os.path.join(REPO, "results", cfg["scale"], STEPS_FILE)
    if not args.steps_file and os.path.exists(default):
        args.steps_file = default
    if args.steps_file:
        args.steps_per_cycle_source = "steps-per-cycle search (%s)" % os.path.relpath(args.steps_file, REPO)
        with open(args.steps_file) as fh:
            return int(json.load(fh)["steps_per_cycle"])
    args.steps_per_cycle_source = "config (dem.steps_per_cycle)"
    return int(cfg["dem"]["steps_per_cycle"])


def model_time_steps(cfg, dt):
    """Steps of one load cycle of ``dem.cycle_model_time_s`` (s) at the time step ``dt`` (s): the
    nearest even number, at least 20. One model time for every case is one loading rate, whatever
    time step each case's particles allow."""
    steps = 2 * int(round(0.5 * cfg["dem"]["cycle_model_time_s"] / dt))
    return max(20, steps)


def count_at(cfg, steps, dt):
    """The steps per cycle of a loading run: ``steps`` as :func:`steps_per_cycle` chose them, or
    (``None``: dem.steps_per_cycle_source model_time) :func:`model_time_steps` at the scene's ``dt``."""
    if steps is not None:
        return steps
    steps = model_time_steps(cfg, dt)
    dem2d.log("steps per cycle: %g s of model time per cycle at dt %.3e s: %d steps"
              % (cfg["dem"]["cycle_model_time_s"], dt, steps))
    return steps
