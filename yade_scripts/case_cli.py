"""The command line shared by the jobs on one case: arguments, config, micro-parameters, the scene.

Each job has its own thin entry script (``build_case.py``, ``steps_per_cycle.py``, ``load_case.py``,
``creep_test.py``, ``single_loading.py``, ``build_state.py``) that calls :func:`run` with its job's
name. Every job takes ``--case``, ``--out``, ``--config``, ``--scale``, ``--seed``, ``--materials``
(the material calibration's directory) and ``--set KEY=VALUE``; the jobs on a built model take
``--from-built FILE`` (or ``--packing FILE`` to build the model first, in memory). Bad arguments
are refused before anything is built, each naming the parameter and what is allowed.
"""
import argparse
import os

from yade import *  # noqa: F401,F403
from yade import utils

import dem2d
from gesc.calibration import with_micro_parameters
from gesc.config import ConfigError, exit_on_config_error, for_case, load_config
from checkpoints import RECORD_FILES, load_scene, remove_record_copies, restore_records, resume, save_built, write_json
from diagnostics import (CREEP_RECORD_EVERY, SINGLE_LOADING_RECORDS, creep_test, single_loading, write_creep,
                         write_single_loading)
from loading import run_cycles, staged, start_loading
from run_record import run_report
from scene import build, particle_counts
from steps_search import REPO, STEPS_FILE, count_at, search_steps_per_cycle, steps_per_cycle

JOBS = ("build", "steps_per_cycle", "load", "creep_test", "single_loading", "build_state")
SCRIPTS = {"build": "build_case.py", "steps_per_cycle": "steps_per_cycle.py", "load": "load_case.py",
           "creep_test": "creep_test.py", "single_loading": "single_loading.py", "build_state": "build_state.py"}


def parser(job, description):
    """The argument parser of one job: the common arguments and the job's own."""
    ap = argparse.ArgumentParser(prog=SCRIPTS[job], description=description)
    ap.add_argument("--case", default=None, help="the case of config.yaml's `cases` (A-F)")
    ap.add_argument("--out", default=None, help="output directory")
    ap.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    ap.add_argument("--scale", default=None)
    ap.add_argument("--seed", type=int, default=None, help="packing seed (default: the config's first)")
    ap.add_argument("--materials", default=None,
                    help="directory of the material calibration (sand.json, aggregate.json; default:"
                         " results/<scale>/materials); used when calibration.micro_parameters is 'calibrated'")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a config key for this run (dotted key, YAML value; validated like the file),"
                         " e.g. --set dem.loading_protocol=staged --set dem.staged_loading.rest_settlement_mm=0.002")
    ap.add_argument("--packing", default=None, help="packing file (default: results/<scale>/packing/seed<k>.txt)")
    if job != "build":
        ap.add_argument("--from-built", default=None, help="start from a model saved by build_case.py")
    if job in ("load", "creep_test"):
        ap.add_argument("--steps-per-cycle", type=int, default=None)
        ap.add_argument("--steps-file", default=None,
                        help="JSON of the search (cycle_model_time_s, or a count steps_per_cycle)")
        ap.add_argument("--cycle-time-factor", type=float, default=1.0,
                        help="the count (or model time) per cycle times this: 2 runs the rate band's slower loading")
    if job in ("load", "steps_per_cycle"):
        ap.add_argument("--resume", action="store_true", help="continue from the last checkpoint in --out")
        ap.add_argument("--stop-after-cycle", type=int, default=None,
                        help="exit after this cycle (tests of resume); for the search, after this many"
                             " candidates (one cycle each)")
    if job == "load":
        ap.add_argument("--cycles", type=int, default=None, help="override load.cycles")
        ap.add_argument("--bare", action="store_true", help="no recorders (benchmark baseline)")
    if job == "creep_test":
        ap.add_argument("--hold-steps", type=int, required=True,
                        help="the peak load, reached over half a cycle's steps, is held this many steps")
        ap.add_argument("--zero-load", action="store_true",
                        help="no force: the plate's weight alone is held (the build's zero-load drift, continued)")
    if job == "single_loading":
        ramp = ap.add_mutually_exclusive_group(required=True)
        ramp.add_argument("--ramp-steps", type=int, default=None,
                          help="steps from zero to the peak load, and as many back")
        ramp.add_argument("--ramp-seconds", type=float, default=None,
                          help="model time from zero to the peak load (steps = this / the built model's time step:"
                               " one loading rate for every case)")
        ap.add_argument("--rest-steps", type=int, default=None,
                        help="steps at zero load after the unloading (default: a fifth of --ramp-steps)")
    return ap


def parse(job, argv, description):
    ap = parser(job, description)
    args = ap.parse_args(argv)
    for name, default in (("from_built", None), ("steps_per_cycle", None), ("steps_file", None), ("resume", False),
                          ("stop_after_cycle", None), ("cycles", None), ("bare", False), ("cycle_time_factor", 1.0)):
        if not hasattr(args, name):
            setattr(args, name, default)
    args.job = job
    if job == "load" and os.environ.get("PARAM_TABLE"):   # run by yade-batch: the table row sets the parameters
        from yade import params
        utils.readParamsFromTable(case="D", scale="smoke", seed=1, out="", noTableOk=True)
        t = params.table
        args.case, args.scale, args.seed = t.case, t.scale, int(t.seed)
        args.out = t.out or os.path.join("results", t.scale, "batch", "%s_seed%d" % (t.case, int(t.seed)))
        if not os.path.isabs(args.out):
            args.out = os.path.join(REPO, args.out)
    if not args.case or not args.out:
        ap.error("--case and --out are required")
    if job == "build_state" and not args.from_built:
        ap.error("--from-built is required: the state of a saved build is dumped")
    if not 0.1 <= args.cycle_time_factor <= 16:       # before any count is made from it
        ap.error("--cycle-time-factor %r: must be in [0.1, 16]" % args.cycle_time_factor)
    return args


def check_inputs(cfg, args, steps):
    """Refuse bad run parameters before building anything, naming the parameter."""
    problems = []
    if args.case not in cfg["cases"]:
        problems.append("--case %r: must be one of %s" % (args.case, sorted(cfg["cases"])))
    if args.seed is not None and args.seed < 0:
        problems.append("--seed %r: must be >= 0" % args.seed)
    if steps is not None and (steps < 20 or steps % 2):
        problems.append("steps per cycle %r: must be an even number >= 20" % steps)
    if args.cycles is not None and args.cycles < 1:
        problems.append("--cycles %r: must be >= 1" % args.cycles)
    if args.from_built and not os.path.exists(args.from_built):
        problems.append("--from-built %r: no such file (build it with build_case.py)" % args.from_built)
    if args.job == "creep_test" and not CREEP_RECORD_EVERY <= args.hold_steps <= 10 ** 8:
        problems.append("--hold-steps %r: must be in [%d, 1e8]" % (args.hold_steps, CREEP_RECORD_EVERY))
    if args.job == "single_loading" and args.ramp_seconds is not None and not 0 < args.ramp_seconds <= 100:
        problems.append("--ramp-seconds %r: must be in (0, 100]" % args.ramp_seconds)
    if args.job == "single_loading" and args.ramp_steps is not None and \
            not 2 * SINGLE_LOADING_RECORDS <= args.ramp_steps <= 10 ** 8:
        problems.append("--ramp-steps %r: must be in [%d, 1e8]" % (args.ramp_steps, 2 * SINGLE_LOADING_RECORDS))
    if args.job == "single_loading" and args.rest_steps is not None and args.rest_steps < 0:
        problems.append("--rest-steps %r: must be >= 0" % args.rest_steps)
    if args.bare and staged(cfg):
        problems.append("--bare: runs continuous cycles only (the benchmark's baseline), not"
                        " dem.loading_protocol = staged")
    if problems:
        raise ConfigError(problems)


def configure(args):
    """(config with the micro-parameters in place, their source, the steps per cycle or None)."""
    cfg = load_config(args.config, args.scale, settings=args.set)
    if args.case in cfg["cases"]:        # (an unknown case: check_inputs names it)
        cfg = for_case(cfg, args.case)   # the case entry's own encasement keys
    steps = steps_per_cycle(cfg, args) if args.job in ("load", "creep_test") else None
    check_inputs(cfg, args, steps)
    # the contact micro-parameters: from the material calibration (or the config's, as configured)
    column_case = cfg["cases"][args.case]["column_radius_mm"] is not None
    cfg, micro_source = with_micro_parameters(
        cfg, args.materials or os.path.join(REPO, "results", cfg["scale"], "materials"),
        ("sand", "aggregate") if column_case else ("sand",))
    for mat in ("sand", "aggregate"):
        m = cfg["materials"][mat]
        dem2d.log("micro-parameters of the %s (%s): kn %.4g N/m, ks/kn %.3f, friction %.1f deg" % (
            mat, micro_source.get(mat, {}).get("file", "config") if isinstance(micro_source.get(mat), dict)
            else "config", m["contact_normal_stiffness_N_per_m"], m["contact_stiffness_ratio"],
            m["contact_friction_deg"]))
    return cfg, micro_source, steps


def fresh_out(out):
    """A fresh start: the files of an earlier run in ``out`` must not be appended to."""
    for f in RECORD_FILES + ("run.json", "checkpoint.yade.gz"):
        if os.path.exists(os.path.join(out, f)):
            os.remove(os.path.join(out, f))
    remove_record_copies(out)


def scene_of(cfg, args, seed):
    """The model to work on: loaded from --from-built (checked to be this case and seed), else built."""
    if args.from_built:
        scene = load_scene(args.from_built, cfg)
        if scene.case != args.case or scene.seed != seed:
            raise ConfigError(["--from-built %s: holds case %s seed %d, not case %s seed %d"
                               % (args.from_built, scene.case, scene.seed, args.case, seed)])
        dem2d.log("loaded the built scene of case %s from %s (built in %.1f s)" % (
            scene.case, args.from_built, scene.build_wall_s))
    else:
        packing = args.packing or os.path.join(REPO, "results", cfg["scale"], "packing", "seed%d.txt" % seed)
        if not os.path.exists(packing):
            raise SystemExit("packing file %s does not exist: build it with yade_scripts/packing.py" % packing)
        scene = build(cfg, args.case, packing, seed)
    counts = particle_counts(scene)
    chain = ("(a membrane through %d of them)" % counts["membrane_path"] if "membrane_path" in counts
             else "%d chain discs" % counts["encasement"])
    dem2d.log("built case %s: %d sand, %d aggregate, %s, %d bonds, dt %.3g s, zero-load drift %.4f mm, %.1f s"
              % (scene.case, counts["sand"], counts["aggregate"], chain, len(scene.pairs), scene.dt,
                 scene.zero_load_drift_mm, scene.build_wall_s))
    return scene


def run(job, argv, description):
    """Run one job on one case (``job``: one of :data:`JOBS`)."""
    args = parse(job, argv, description)
    cfg, micro_source, steps = configure(args)
    seed = args.seed if args.seed is not None else cfg["seeds"][0]
    out = args.out
    os.makedirs(out, exist_ok=True)
    if job == "load" and args.resume:
        scene = resume(out, cfg)
        if scene is not None:
            restore_records(out, scene.cycle)
            return finish_loading(cfg, args, scene, count_at(cfg, steps, scene.dt), seed, micro_source)
    fresh_out(out)
    scene = scene_of(cfg, args, seed)
    if job in ("load", "creep_test"):
        steps = count_at(cfg, steps, scene.dt)
    if job == "build":
        save_built(scene, cfg, out)
    elif job == "steps_per_cycle":
        result = search_steps_per_cycle(cfg, scene, out, resume=args.resume, stop_after=args.stop_after_cycle)
        if result is not None:
            write_json(os.path.join(out, STEPS_FILE), result)
    elif job == "creep_test":
        write_creep(out, creep_test(cfg, scene, steps // 2, args.hold_steps, zero_load=args.zero_load), scene,
                    steps // 2, cfg, zero_load=args.zero_load)
    elif job == "build_state":
        import state_dump
        state_dump.write_state(out, scene, cfg)
    elif job == "single_loading":
        import state_dump
        ramp_steps = args.ramp_steps
        if ramp_steps is None:
            ramp_steps = max(2 * SINGLE_LOADING_RECORDS, int(round(args.ramp_seconds / scene.dt)))
            dem2d.log("single loading: %.3f s of model time at dt %.3e s: %d steps" % (args.ramp_seconds, scene.dt,
                                                                                       ramp_steps))
        rest = args.rest_steps if args.rest_steps is not None else ramp_steps // 5
        scene.load_start_iter, scene.load_start_time = O.iter, O.time
        peak_dir = os.path.join(out, "at_peak")
        os.makedirs(peak_dir, exist_ok=True)
        rows = single_loading(cfg, scene, ramp_steps, rest,
                              at_peak=lambda: state_dump.write_state(peak_dir, scene, cfg))
        write_single_loading(out, rows, scene, cfg, ramp_steps, rest)
    else:
        start_loading(cfg, scene, steps)
        finish_loading(cfg, args, scene, steps, seed, micro_source)


def finish_loading(cfg, args, scene, steps, seed, micro_source):
    """The cycles of a loading run from where the scene stands, then run.json."""
    n_cycles = args.cycles or cfg["load"]["cycles"]
    out = args.out
    if not run_cycles(cfg, scene, steps, n_cycles, out, bare=args.bare, stop_after=args.stop_after_cycle):
        return
    report = run_report(cfg, scene, steps, n_cycles, seed, args.bare, args.steps_per_cycle_source, micro_source)
    write_json(os.path.join(out, "run.json"), report)
    ck = os.path.join(out, "checkpoint.yade.gz")
    if os.path.exists(ck):
        os.remove(ck)
    remove_record_copies(out)
    dem2d.log("case %s done: settlement %.3f mm after %d cycles, %.0f steps/s" % (
        scene.case, report["final_settlement_mm"], n_cycles, report["steps_per_s"]))


def main(job, argv, description):
    """An entry script's body: :func:`run`, a ConfigError reported on stderr with exit status 2."""
    exit_on_config_error(run, job, argv, description)
