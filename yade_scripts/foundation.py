"""One case of the study: the plane GESC foundation under a half-sine cyclic plate load (paper §2).

    yade -n -x -j1 yade_scripts/foundation.py --case D --scale quick --out results/quick/dem/D/seed1 \
        [--config FILE] [--seed 1] [--packing FILE] [--steps-per-cycle N | --steps-file FILE] \
        [--cycles N] [--resume] [--bare] [--build-only | --from-built FILE] [--set KEY=VALUE ...]
    yade-batch yade_scripts/cases.table yade_scripts/foundation.py      (one job per table row)

Stages: load the cached sand packing -> insert the columns (sand removed, encasement chain,
aggregate grown in) -> equilibrate under gravity -> place the rigid plate -> check that the
plate does not drift under zero load -> freeze the time step -> apply the half-sine force in
C++ (``InterpolatingDirectedForceEngine``) cycle by cycle, recording at the load peak and at
the end of each cycle, with checkpoints every ``dem.checkpoint_every_cycles``.

The paper's 1 Hz is not simulated in physical time (1500 s at a time step of microseconds):
each cycle is applied quasi-statically in ``steps_per_cycle`` steps, a number found by the
step calibration (``--calibrate-steps``), not guessed.

The build does not depend on the steps per cycle: ``--build-only`` stops after it and saves the
equilibrated scene (``built.yade.gz``, with ``built.json``); ``--from-built FILE`` starts the
loading (or the step calibration) from such a file. The workflow builds every case once, so
the step calibration and the run of a case load the very same scene.

``--creep-test HOLD_STEPS`` (with ``--from-built``) is a diagnostic: the plate force rises to its
peak in half a cycle's steps and is held for HOLD_STEPS; ``creep.csv`` (``hold_steps,
hold_time_s, plate_force_N, settlement_mm, unbalanced_force``) shows whether the built ground
stops settling under a constant load (``python -m analysis.creep`` fits it); ``creep_field.csv``
(each disc's displacement during the rise of the load and during the hold) shows where it
settles (``python -m analysis.creep --field``: the settlement profile with depth).
"""
import csv
import glob
import hashlib
import json
import math
import os
import shutil
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

import yade  # noqa: E402
from yade import *  # noqa: E402,F401,F403
from yade import pack, utils  # noqa: E402

import column as col  # noqa: E402
import dem2d  # noqa: E402
import recorders as rec  # noqa: E402
from gesc import staged_loading  # noqa: E402
from gesc.calibration import with_micro_parameters  # noqa: E402
from gesc.config import CANDIDATE_IGNORES, ConfigError, load_config, without_keys  # noqa: E402
from gesc.convergence import accumulated_settlement, relative_change  # noqa: E402
from gesc.units import KPA, MM  # noqa: E402

FORCE_TABLE_POINTS = 64
CREEP_RECORD_EVERY = 500     # steps between the rows of creep.csv
FINE_CHUNKS = 32
CALIBRATION_TOLERANCE = 0.05   # the 5 %
BUILD_DAMPING = 0.9
# run.json's layout: 1 before 2026-12-17 (no steps_per_cycle_source), 2 with it, 3 with format_version
RUN_FORMAT_VERSION = 3


# ----------------------------------------------------------------------------- arguments
def parse(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="foundation.py", description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    ap.add_argument("--scale", default=None)
    ap.add_argument("--case", default=None)
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--packing", default=None, help="packing file (default: results/<scale>/packing/seed<k>.txt)")
    ap.add_argument("--out", default=None)
    ap.add_argument("--steps-per-cycle", type=int, default=None)
    ap.add_argument("--steps-file", default=None, help="JSON with steps_per_cycle (the step calibration)")
    ap.add_argument("--cycles", type=int, default=None, help="override load.cycles")
    ap.add_argument("--calibration", default=None,
                    help="directory of the biaxial calibration (sand.json, aggregate.json; default:"
                         " results/<scale>/calibration); used when calibration.micro_parameters is 'calibrated'")
    ap.add_argument("--resume", action="store_true", help="continue from the last checkpoint in --out")
    ap.add_argument("--bare", action="store_true", help="no recorders (benchmark baseline)")
    ap.add_argument("--calibrate-steps", action="store_true",
                    help="find the smallest steps per cycle within 5 %% of twice as many; write --out/steps.json")
    ap.add_argument("--build-only", action="store_true",
                    help="build and equilibrate the case, save --out/built.yade.gz and built.json, stop")
    ap.add_argument("--from-built", default=None, help="start from a scene saved by --build-only")
    ap.add_argument("--creep-test", type=int, default=None, metavar="HOLD_STEPS",
                    help="diagnostic: raise the plate load to its peak over a quarter of a cycle, hold it this many"
                         " steps, write --out/creep.csv (settlement against steps) and stop")
    ap.add_argument("--single-loading", type=int, default=None, metavar="RAMP_STEPS",
                    help="diagnostic: the plate force up to its peak in RAMP_STEPS and back in as many, no cycles;"
                         " writes --out/single_loading.csv and .json and stops")
    ap.add_argument("--rest-steps", type=int, default=None,
                    help="steps at zero load after the single loading (default: a fifth of RAMP_STEPS)")
    ap.add_argument("--dump-state", action="store_true",
                    help="write the built scene's discs and contacts (--out/state_discs.csv, state_contacts.csv,"
                         " state.json) and stop; python -m analysis.ground_state reads them")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a config key for this run (dotted key, YAML value; validated like the file),"
                         " e.g. --set dem.loading_protocol=staged --set dem.staged_loading.rest_settlement_mm=0.002")
    ap.add_argument("--stop-after-cycle", type=int, default=None,
                    help="exit after this cycle (tests of resume); with --calibrate-steps, after this many"
                         " calibration cycles, counted over the candidates")
    args = ap.parse_args(argv)
    if os.environ.get("PARAM_TABLE"):        # run by yade-batch: the table row sets the parameters
        from yade import params
        utils.readParamsFromTable(case="D", scale="smoke", seed=1, out="", noTableOk=True)
        t = params.table
        args.case, args.scale, args.seed = t.case, t.scale, int(t.seed)
        args.out = t.out or os.path.join("results", t.scale, "batch", "%s_seed%d" % (t.case, int(t.seed)))
        if not os.path.isabs(args.out):
            args.out = os.path.join(REPO, args.out)
    if not args.case or not args.out:
        ap.error("--case and --out are required")
    if args.build_only and (args.from_built or args.calibrate_steps or args.creep_test):
        ap.error("--build-only excludes --from-built, --calibrate-steps and --creep-test")
    modes = [m for m in ("calibrate_steps", "creep_test", "single_loading", "dump_state") if getattr(args, m)]
    if len(modes) > 1:
        ap.error("--%s exclude each other" % " and --".join(m.replace("_", "-") for m in modes))
    if args.build_only and (args.single_loading or args.dump_state):
        ap.error("--build-only excludes --single-loading and --dump-state")
    if args.single_loading is not None and args.single_loading < 2 * SINGLE_LOADING_RECORDS:
        ap.error("--single-loading RAMP_STEPS = %d: must be at least %d" % (args.single_loading,
                                                                          2 * SINGLE_LOADING_RECORDS))
    return args


def steps_per_cycle(cfg, args):
    """--steps-per-cycle, else --steps-file, else as ``dem.steps_per_cycle_source`` says.

    ``config``: the config's ``dem.steps_per_cycle``, whatever step calibration lies in results/.
    ``calibration``: the scale's step calibration (results/<scale>/calibration/steps.json) if it
    exists, else the config's count (a run by hand before any calibration).
    Where the count came from is kept in ``args.steps_per_cycle_source`` (for run.json).
    """
    if args.steps_per_cycle:
        args.steps_per_cycle_source = "--steps-per-cycle"
        return args.steps_per_cycle
    if not args.steps_file and cfg["dem"]["steps_per_cycle_source"] == "config":
        args.steps_per_cycle_source = "config (dem.steps_per_cycle_source: config)"
        return int(cfg["dem"]["steps_per_cycle"])
    default = os.path.join(REPO, "results", cfg["scale"], "calibration", "steps.json")
    if not args.steps_file and not args.calibrate_steps and os.path.exists(default):
        args.steps_file = default
    if args.steps_file:
        args.steps_per_cycle_source = "step calibration (%s)" % os.path.relpath(args.steps_file, REPO)
        with open(args.steps_file) as fh:
            return int(json.load(fh)["steps_per_cycle"])
    args.steps_per_cycle_source = "config (dem.steps_per_cycle)"
    return int(cfg["dem"]["steps_per_cycle"])


def check_inputs(cfg, args, steps):
    """Refuse bad run parameters before building anything, naming the parameter."""
    problems = []
    if args.case not in cfg["cases"]:
        problems.append("--case %r: must be one of %s" % (args.case, sorted(cfg["cases"])))
    if args.seed is not None and args.seed < 0:
        problems.append("--seed %r: must be >= 0" % args.seed)
    if steps < 20 or steps % 2:
        problems.append("steps per cycle %r: must be an even number >= 20" % steps)
    if args.cycles is not None and args.cycles < 1:
        problems.append("--cycles %r: must be >= 1" % args.cycles)
    if args.from_built and not os.path.exists(args.from_built):
        problems.append("--from-built %r: no such file (build it with --build-only)" % args.from_built)
    if args.creep_test is not None and not CREEP_RECORD_EVERY <= args.creep_test <= 10 ** 8:
        problems.append("--creep-test %r: must be in [%d, 1e8] steps" % (args.creep_test, CREEP_RECORD_EVERY))
    if args.bare and staged(cfg):
        problems.append("--bare: runs continuous cycles only (the benchmark's baseline), not"
                        " dem.loading_protocol = staged")
    if problems:
        raise ConfigError(problems)


# ----------------------------------------------------------------------------- scene
class Scene:
    """Ids and geometry that live in Python; saved into O.tags for resumes."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def to_json(self):
        return json.dumps(self.__dict__)

    @classmethod
    def from_json(cls, text):
        return cls(**json.loads(text))


def materials(cfg):
    """Material ids, the MatchMaker stiffnesses of the disc-box contacts, the bond kn.

    Disc-disc contacts take their stiffness from the disc materials (dem2d.make_granular_material:
    kn at the gradation's mean radius, series between materials); the walls and the plate are
    boxes (FrictMat) whose contacts with discs use the linear law with the disc material's kn.
    """
    m = cfg["materials"]
    ids = {
        "sand": dem2d.granular_material(cfg, "sand"),
        # the aggregate starts frictionless while it is grown into the column
        "aggregate": dem2d.granular_material(cfg, "aggregate", friction_deg=0.0),
        "wall": dem2d.make_frict_material("wall", m["sand"]["density_kg_m3"], m["sand"]["contact_friction_deg"]),
        "plate": dem2d.make_frict_material("plate", m["sand"]["density_kg_m3"], m["sand"]["contact_friction_deg"]),
    }
    ids["encasement"], bond_kn = col.encasement_material(cfg)
    kn_s = m["sand"]["contact_normal_stiffness_N_per_m"]
    kn_a = m["aggregate"]["contact_normal_stiffness_N_per_m"]
    ks_s, ks_a = kn_s * m["sand"]["contact_stiffness_ratio"], kn_a * m["aggregate"]["contact_stiffness_ratio"]
    pairs = [
        (ids["wall"], ids["aggregate"], kn_a, ks_a),
        (ids["plate"], ids["aggregate"], kn_a, ks_a),
    ]
    return ids, dem2d.stiffness_matchmakers(pairs, kn_s, ks_s), bond_kn


def build(cfg, case_name, packing_file, seed):
    """Build and equilibrate the scene of one case; returns a :class:`Scene`."""
    t_start = time.time()
    m, d, p = cfg["model"], cfg["dem"], cfg["packing"]
    mats = cfg["materials"]
    W, H, t = m["width_mm"] * MM, m["height_mm"] * MM, m["out_of_plane_thickness_mm"] * MM
    D, tp = cfg["plate"]["width_mm"] * MM, cfg["plate"]["thickness_mm"] * MM
    O.reset()
    mat, (kn, ks), bond_kn = materials(cfg)
    # equilibration is not part of the experiment: it runs with strong damping, the cycles with
    # the configured one
    O.engines = dem2d.engines(kn, ks, BUILD_DAMPING, m["gravity_m_per_s2"], d["timestep_safety"])
    O.dt = 1e-7
    sp = pack.SpherePack()
    sp.load(packing_file)
    sand = list(sp.toSimulation(material=mat["sand"]))
    for i in sand:
        O.bodies[i].state.blockedDOFs = dem2d.BLOCKED_2D
        dem2d.set_disc_mass(O.bodies[i], mats["sand"]["density_kg_m3"], t)
    rmax = max(r for _, r in sp)
    thick, half_z = 10 * rmax, 2 * rmax
    dem2d.make_box((W / 2, -thick / 2, 0), (W / 2 + thick, thick / 2, half_z), mat["wall"])
    dem2d.make_box((-thick / 2, H, 0), (thick / 2, H + thick, half_z), mat["wall"])
    dem2d.make_box((W + thick / 2, H, 0), (thick / 2, H + thick, half_z), mat["wall"])

    case = cfg["cases"][case_name]
    chains, pairs, aggregate, xs, radius = [], [], [], [], None
    if case["column_radius_mm"] is not None and cfg["columns"]["build"] == "material_swap":
        radius = case["column_radius_mm"] * MM
        xs = col.column_centres(cfg)
        aggregate = col.swap_material(xs, radius, *col.column_extent(cfg, case), sand,
                                      swap_material(cfg), mats["aggregate"]["density_kg_m3"], t)
        sand = [i for i in sand if i not in set(aggregate)]
        apply_mass_scaling(cfg, chains, aggregate)
        dem2d.log("build: material-swap columns, %d sand discs given the aggregate's contact parameters"
                  % len(aggregate))
    elif case["column_radius_mm"] is not None:
        radius = case["column_radius_mm"] * MM
        rg = p["encasement_radius_mm"] * MM
        y_lo, y_hi = col.column_extent(cfg, case)
        xs = col.column_centres(cfg)
        for k, xc in enumerate(xs):
            col.clear_sand(xc - radius - 2 * rg, xc + radius + 2 * rg, y_lo - 2 * rg, y_hi, sand,
                           0.5 * p["sand_radius_min_mm"] * MM, mats["sand"]["density_kg_m3"], t)
            loop = col.build_chain(xc, radius, y_lo, y_hi, rg, mat["encasement"], mats["encasement"]["density_kg_m3"],
                                   t)
            chains += [(k, side, ids) for side, ids in loop]
            aggregate += list(col.fill_aggregate(xc, radius, y_lo, y_hi, cfg, mat["aggregate"], seed * 1000 + k))
        growth = col.grow_aggregate(aggregate, mats["aggregate"]["density_kg_m3"], t)
        _stage("aggregate grown", t_start)
        dem2d.log("build: aggregate radii at %.3f of the gradation (growth stops when jammed)" % growth)
        loops = [sum((ids for kk, _, ids in chains if kk == k), []) for k in range(len(xs))]
        pairs = col.bond_chain(loops, cfg)
        apply_mass_scaling(cfg, chains, aggregate)
        _stage("chain bonded", t_start)
    sand = [i for i in sand if O.bodies[i] is not None]
    # the aggregate first settles into the bag frictionless (dense), then gets its friction
    settle(d["settle_steps"], d["settle_unbalanced_force"], max_factor=d["settle_max_factor"])
    if aggregate and chains:
        _stage("settled, no friction", t_start)
        set_aggregate_friction(aggregate, math.radians(mats["aggregate"]["contact_friction_deg"]), mat["aggregate"])
        settle(d["settle_steps"], d["settle_unbalanced_force"], max_factor=d["settle_max_factor"])
    _stage("settled", t_start)

    # the rigid plate on the surface, free only vertically
    xm = W / 2
    top = max(O.bodies[i].state.pos[1] + O.bodies[i].shape.radius for i in sand
              if abs(O.bodies[i].state.pos[0] - xm) < D / 2)
    plate = O.bodies.append(utils.box(center=(xm, top + tp / 2, 0), extents=(D / 2, tp / 2, half_z), fixed=False,
                                      material=mat["plate"], wire=True))
    pb = O.bodies[plate]
    pb.state.blockedDOFs = "xzXYZ"
    pb.state.mass = cfg["plate"]["mass_kg"]
    settle(max(200, d["settle_steps"] // 2), d["settle_unbalanced_force"], max_factor=d["settle_max_factor"])
    _stage("plate placed", t_start)

    # zero-load drift: a column built with voids keeps sinking under the plate's weight alone
    window = max(1000, d["settle_steps"] // 2)
    limit = d["zero_load_drift_limit_mm"] * MM
    drift = None
    for attempt in range(d["zero_load_drift_max_windows"]):
        y0 = pb.state.pos[1]
        O.run(window, True)
        drift = y0 - pb.state.pos[1]
        dem2d.log("build: zero-load drift window %d of at most %d: %.4f mm over %d steps (limit %.4f mm)"
                  % (attempt + 1, d["zero_load_drift_max_windows"], drift / MM, window, limit / MM))
        if abs(drift) < limit:
            break
    dem2d.log("build: zero-load drift %.4f mm over the last %d steps (limit %.4f mm) after %d windows"
              % (drift / MM, window, limit / MM, attempt + 1))
    set_cycle_damping(cfg)
    dt = dem2d.freeze_timestep()
    dem2d.tune_collider_for_loading()
    return Scene(case=case_name, seed=seed, build_settings=build_settings(cfg, case_name), plate=plate, sand=sand,
                 aggregate=aggregate, chains=chains, pairs=pairs, column_x=xs, column_radius=radius, plate_x=xm,
                 y_ref=pb.state.pos[1], dt=dt,
                 zero_load_drift_mm=drift / MM, drift_window_steps=window, drift_ok=abs(drift) < limit,
                 build_wall_s=time.time() - t_start, build_steps=O.iter, bond_kn=bond_kn, cycle=0,
                 load_start_iter=None, load_start_time=None, loading_wall_s=0.0, resumed_from=[])


def swap_material(cfg):
    """The disc material of a material-swap column: the aggregate's micro-parameters, with its kn at
    the sand's mean radius (the swapped discs are sand-sized: dem2d.mean_radius_stiffness)."""
    m = cfg["materials"]["aggregate"]
    return dem2d.make_granular_material(
        "aggregate", m["density_kg_m3"], m["contact_friction_deg"], m["contact_normal_stiffness_N_per_m"],
        m["contact_stiffness_ratio"], dem2d.gradation_mean_radius(cfg, "sand"), m["rolling_friction"],
        m["rolling_stiffness_factor"])


def set_aggregate_friction(aggregate, phi, mat_id):
    """Give the aggregate its friction angle, for new contacts and for the existing ones."""
    O.materials[mat_id].frictionAngle = phi
    agg = set(aggregate)
    for inter in O.interactions:
        if inter.isReal and (inter.id1 in agg or inter.id2 in agg):
            other = inter.id2 if inter.id1 in agg else inter.id1
            phi_o = O.bodies[other].material.frictionAngle
            inter.phys.tangensOfFrictionAngle = math.tan(min(phi, phi_o))


def encasement_ids(chains):
    """Ids of every encasement disc, from the (column, side, ids) chains of a scene."""
    return [i for _, _, ids in chains for i in ids]


def mass_scaled_groups(cfg, chains, aggregate):
    """[(ids, factor)]: the chain and the aggregate discs with their ``dem.*_mass_scale``."""
    return [(encasement_ids(chains), cfg["dem"]["encasement_mass_scale"]),
            (aggregate, cfg["dem"]["aggregate_mass_scale"])]


def apply_mass_scaling(cfg, chains, aggregate):
    """Scale the inertia of the chain and the aggregate, weight kept (dem2d.scale_inertia)."""
    g = cfg["model"]["gravity_m_per_s2"]
    for ids, factor in mass_scaled_groups(cfg, chains, aggregate):
        for i in ids:
            dem2d.scale_inertia(O.bodies[i], factor, g)


def restore_weight_compensation(cfg, scene):
    """Permanent forces are not part of a checkpoint: set them again after loading one."""
    g = cfg["model"]["gravity_m_per_s2"]
    for ids, factor in mass_scaled_groups(cfg, scene.chains, scene.aggregate):
        for i in ids:
            dem2d.compensate_weight(O.bodies[i], O.bodies[i].state.mass / factor, factor, g)


def settle(min_steps, limit=0.02, chunk=500, max_factor=8):
    """Run at least ``min_steps`` and until the unbalanced force falls below ``limit``."""
    O.run(min_steps, True)
    done = min_steps
    while utils.unbalancedForce() > limit and done < max_factor * min_steps:
        O.run(chunk, True)
        done += chunk
    dem2d.log("build: settle %d steps, unbalanced force %.4f (limit %g)" % (done, utils.unbalancedForce(), limit))
    return done


def _stage(what, t_start):
    z, worst, vmax = dem2d.packing_state()
    dem2d.log("build: %-16s step %7d  coordination %.2f  max overlap/r %.3f  max speed %.3g m/s  dt %.3g s"
              "  (%.0f s)" % (what, O.iter, z, worst, vmax, O.dt, time.time() - t_start))


def reference_radius(cfg):
    """Footprint radius for the control case's stresses: the largest column of the study."""
    radii = [c["column_radius_mm"] for c in cfg["cases"].values() if c["column_radius_mm"] is not None]
    return max(radii) * MM if radii else 0.0


# ----------------------------------------------------------------------------- loading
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
                                  "plate_force_N": r["plate_force_N"], "settlement_mm": r["settlement_mm"]}
                                 for r in rows])
            scene.levels_not_at_rest = getattr(scene, "levels_not_at_rest", 0) + sum(1 - r["at_rest"] for r in rows)
        elif k in fine:
            rows, done_steps = [], 0
            marks = sorted(set([int(round(steps * j / FINE_CHUNKS)) for j in range(1, FINE_CHUNKS + 1)] + [half]))
            for mark in marks:
                O.run(mark - done_steps, True)
                done_steps = mark
                rows.append({"cycle": k, "step_in_cycle": mark, "phase": mark / steps,
                             "plate_force_N": applied_force(), "settlement_mm": settlement_mm(scene)})
                if mark == half:
                    peak = peak_record(scene, geometry)
            fine_log.append(rows)
        else:
            O.run(half, True)
            peak = peak_record(scene, geometry)
            O.run(steps - half, True)
        broken, _ = rec.bond_state(scene.pairs)
        scene.cycle = k
        elapsed = wall_before + time.time() - t_wall
        history.append([dict(peak, cycle=k, settlement_residual_mm=settlement_mm(scene), broken_bonds=broken,
                             elapsed_s=elapsed)])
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
    chain = frozenset(encasement_ids(scene.chains))
    return ((m["height_mm"] - m["cushion_thickness_mm"]) * MM, cfg["dem"]["stress_band_mm"] * MM, xs,
            radius + 2 * rg, cfg["plate"]["width_mm"] * MM, m["out_of_plane_thickness_mm"] * MM, chain)


def peak_record(scene, geometry):
    """The history.csv entries read at the load peak (settlement, force, stresses, their ratio)."""
    y_h, band, xs, half_width, D, t, chain = geometry
    sc, ss, share = (rec.head_stresses(y_h, band, xs, half_width, scene.plate_x, D, t, chain) if xs
                     else (float("nan"),) * 3)
    return {"settlement_peak_mm": settlement_mm(scene), "plate_force_N": applied_force(),
            "pile_stress_kPa": sc / KPA, "soil_stress_kPa": ss / KPA,
            "stress_ratio": sc / ss if ss and ss > 0 else float("nan"), "encasement_load_share": share}


def _vtk(out, k):
    from yade import export
    os.makedirs(os.path.join(out, "vtk"), exist_ok=True)
    export.VTKExporter(os.path.join(out, "vtk", "cycle%05d" % k)).exportSpheres(what=dict(dispY="b.state.displ()[1]"))


# ----------------------------------------------------------------------------- checkpoints
def save_scene(scene, path):
    """O.save with the Python side of the scene in O.tags, written atomically (tmp, then rename)."""
    O.tags["gesc_scene"] = scene.to_json()
    tmp = path.replace(".yade.gz", ".tmp.yade.gz")
    O.save(tmp)
    os.replace(tmp, path)


# the per-cycle records of a run; a copy as they stood at the last checkpoint is kept beside it
RECORD_FILES = ("history.csv", "fine.csv", "encasement.csv", "stages.csv")
RECORDS_AT, RECORDS_GLOB = "records_at_cycle_%d", "records_at_cycle_*"


def checkpoint(scene, out):
    """The scene, and beside it a copy of the records as they stand (``records_at_cycle_K/``).

    The copy is what a resume starts its records from: the workflow (Snakemake) deletes a job's
    declared outputs (history.csv, ...) before it runs the job again, so an interrupted run
    resumed by the workflow finds no records of the cycles before its checkpoint but this copy.
    The copy is made before the scene is saved and the older one removed after, so there is
    always a copy for the checkpoint on disk.
    """
    keep = os.path.join(out, RECORDS_AT % scene.cycle)
    tmp = keep + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    for f in RECORD_FILES:
        if os.path.exists(os.path.join(out, f)):
            shutil.copy2(os.path.join(out, f), os.path.join(tmp, f))
    shutil.rmtree(keep, ignore_errors=True)
    os.replace(tmp, keep)
    save_scene(scene, os.path.join(out, "checkpoint.yade.gz"))
    remove_record_copies(out, but=keep)


def remove_record_copies(out, but=None):
    for d in glob.glob(os.path.join(out, RECORDS_GLOB)):
        if d != but:
            shutil.rmtree(d, ignore_errors=True)


def restore_records(out, cycle):
    """The records of a run resumed from its checkpoint after ``cycle``, as they stood then.

    From the copy kept with the checkpoint; a checkpoint without one (written before 2026-12-17)
    keeps the records it finds (they are truncated after ``cycle``), and without those the run
    cannot be resumed.
    """
    keep = os.path.join(out, RECORDS_AT % cycle)
    if os.path.isdir(keep):
        for f in RECORD_FILES:
            if os.path.exists(os.path.join(keep, f)):
                shutil.copy2(os.path.join(keep, f), os.path.join(out, f + ".tmp"))
                os.replace(os.path.join(out, f + ".tmp"), os.path.join(out, f))
    elif not os.path.exists(os.path.join(out, "history.csv")):
        raise SystemExit("cannot resume %s: the checkpoint after cycle %d has no copy of the records (%s) and"
                         " history.csv is gone; start afresh without --resume" % (out, cycle, RECORDS_AT % cycle))


# the dem settings a build bakes into its scene (dt, the scaled masses, the equilibration); with the
# model, plate, packing, columns, materials and case sections they are what a run loaded from the
# scene must share with it (check_build_settings). A new dem key that build() reads belongs here.
BUILD_DEM_KEYS = ("timestep_safety", "encasement_mass_scale", "aggregate_mass_scale", "settle_steps",
                  "settle_unbalanced_force", "settle_max_factor", "zero_load_drift_limit_mm",
                  "zero_load_drift_max_windows")


def build_settings(cfg, case_name):
    """The config a build of ``case_name`` is made from (as JSON would hold it)."""
    settings = {section: cfg[section] for section in ("model", "plate", "packing", "columns", "materials")}
    settings["dem"] = {k: cfg["dem"][k] for k in BUILD_DEM_KEYS}
    settings["cases"] = {case_name: cfg["cases"][case_name]}
    return json.loads(json.dumps(settings))


def _flat(data, prefix=""):
    """Nested dicts as {dotted key: value} (lists stay values)."""
    if not isinstance(data, dict):
        return {prefix: data}
    flat = {}
    for key, value in data.items():
        flat.update(_flat(value, "%s.%s" % (prefix, key) if prefix else str(key)))
    return flat


def check_build_settings(cfg, scene, path):
    """Refuse to load a scene under a config that differs from the one it was built with.

    Geometry, contact micro-parameters, masses and dt live in the saved scene; a run under other
    values of them would silently run the file's (or, for the mass scales, compensate the weight
    of the wrong masses). Each difference is named; a scene saved before the settings were
    recorded is loaded unchecked, with a line in the log.
    """
    built = getattr(scene, "build_settings", None)
    if built is None:
        dem2d.log("%s records no build settings (saved before they were): its config is not checked" % path)
        return
    was, now = _flat(built), _flat(build_settings(cfg, scene.case))
    differ = sorted(k for k in set(was) | set(now) if was.get(k) != now.get(k))
    if differ:
        raise ConfigError(["%s: built with %s = %r, this config has %r" % (path, k, was.get(k), now.get(k))
                           for k in differ] + ["build the case again with this config (--build-only), or run"
                                               " with the config it was built with"])


def set_cycle_damping(cfg):
    """The local damping of the load cycles (``dem.local_damping``) on the NewtonIntegrator.

    The build equilibrates at BUILD_DAMPING and a saved scene keeps the damping it was saved with,
    so every scene loaded from a file (a build, a checkpoint) is given the config's damping again:
    a run from a build made under another damping loads at the damping it was asked for.
    """
    O.engines[-1].damping = cfg["dem"]["local_damping"]


def load_scene(path, cfg):
    """A scene saved by :func:`save_scene`, with what lives only in Python and the cycles' damping."""
    O.load(path)
    scene = Scene.from_json(O.tags["gesc_scene"])
    check_build_settings(cfg, scene, path)
    restore_weight_compensation(cfg, scene)
    set_cycle_damping(cfg)
    return scene


def load_tmp(name, cfg, scene):
    """O.loadTmp(name) with the permanent forces set again: like a file, a saved scene holds none.

    Every in-memory reload (the step calibration's candidates, the benchmark's repeats) goes
    through here, so none of them loads the mass-scaled discs at their scaled weight.
    """
    O.loadTmp(name)
    restore_weight_compensation(cfg, scene)


def resume(out, cfg):
    path = os.path.join(out, "checkpoint.yade.gz")
    if not os.path.exists(path):
        return None
    scene = load_scene(path, cfg)
    scene.resumed_from = list(scene.resumed_from) + [scene.cycle]
    dem2d.log("resumed from the checkpoint after cycle %d" % scene.cycle)
    return scene


def save_built(scene, cfg, out):
    """The equilibrated scene before any load (built.yade.gz) and its build report (built.json)."""
    save_scene(scene, os.path.join(out, "built.yade.gz"))
    write_json(os.path.join(out, "built.json"), {
        "case": scene.case, "scale": cfg["scale"], "seed": scene.seed, "dt_s": scene.dt,
        "build_wall_s": scene.build_wall_s, "build_steps": scene.build_steps,
        "zero_load_drift_mm": scene.zero_load_drift_mm, "zero_load_drift_ok": scene.drift_ok,
        "drift_window_steps": scene.drift_window_steps,
        "particles": {"sand": len(scene.sand), "aggregate": len(scene.aggregate),
                      "encasement": sum(len(c[2]) for c in scene.chains)}, "bonds": len(scene.pairs)})


# ----------------------------------------------------------------------------- step calibration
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


def calibrate_steps(cfg, scene, out, resume=False, stop_after=None):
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
    if os.path.exists(os.path.join(out, "steps.json")):    # an earlier answer is not this one's
        os.remove(os.path.join(out, "steps.json"))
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


# ----------------------------------------------------------------------------- creep test
def creep_test(cfg, scene, ramp_steps, hold_steps, every=None):
    """Settlement under the peak plate load held constant: does the built ground stop settling?

    The force rises over ``ramp_steps`` as the first quarter of the load cycle's sine, then stays at
    ``load.peak_load_N`` for ``hold_steps``. A ground in equilibrium under the load stops
    settling; one that creeps keeps going, and then no number of steps per cycle is quasi-static.
    Returns one row per ``every`` steps of the hold, the discs' positions before the load, at
    the peak and after the hold (:func:`disc_positions`), and the settlement at the peak (mm).
    """
    every = every or CREEP_RECORD_EVERY
    F, t0 = cfg["load"]["peak_load_N"], O.time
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


# ----------------------------------------------------------------------------- single loading
SINGLE_LOADING_RECORDS = 10    # rows per ramp: every tenth of the peak load


def inertial_number(plate_speed, plate_width, grain_diameter, density, pressure):
    """I = gamma_dot d sqrt(rho / p) of the plate's loading (GDR MiDi 2004), dimensionless.

    gamma_dot = v / D, the plate speed over its width (1/s); d the mean grain diameter (m); rho
    the grain density (kg/m3); p the plate pressure (Pa). I << 1e-3: quasi-static.
    """
    if pressure <= 0:
        return float("nan")
    return abs(plate_speed) / plate_width * grain_diameter * math.sqrt(density / pressure)


def single_loading(cfg, scene, ramp_steps, rest_steps, at_peak=None):
    """One slow loading of the built ground: the plate force up to the peak and back, no cycles.

    The force rises linearly from zero to ``load.peak_load_N`` in ``ramp_steps``, falls back to zero
    in as many, and stays at zero for ``rest_steps``. A row at every tenth of the load on the way
    up and on the way down (and one after the rest): settlement, the head stresses and their
    ratio n, the encasement's share of the columns' force, and the inertial number of the ramp
    (:func:`inertial_number`, the plate speed over the last tenth). ``at_peak``: a function called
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
    rows, w_prev, t_start = [], settlement_mm(scene), time.time()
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
                   inertial_number=inertial_number(speed, D, d, rho, force / (D * t)),
                   unbalanced_force=utils.unbalancedForce())
        rows.append(row)
        if at_peak and phase == "loading" and k == SINGLE_LOADING_RECORDS:
            at_peak()
        wall = time.time() - t_start
        done = len(rows) / (len(plan) + 1)
        dem2d.log("single loading: %s %.1f of the peak, settlement %.4f mm, n %.2f, elapsed %.0f s, ETA %.0f s"
                  % (phase, row["load_fraction"], w, row["stress_ratio"], wall, wall * (1 - done) / done))
    O.run(max(1, rest_steps), True)
    rows.append(dict(peak_record(scene, geometry), phase="rest", load_fraction=0.0, steps=O.iter - scene.load_start_iter,
                     model_time_s=O.time - t0, plate_speed_mm_per_s=(settlement_mm(scene) - w_prev) / (
                         max(1, rest_steps) * O.dt), inertial_number=float("nan"),
                     unbalanced_force=utils.unbalancedForce()))
    return rows


def write_single_loading(out, rows, scene, cfg, ramp_steps, rest_steps):
    """single_loading.csv (one row per tenth of the load) and single_loading.json (the summary)."""
    path = os.path.join(out, "single_loading.csv")
    cols = ["phase", "load_fraction", "plate_force_N", "settlement_peak_mm", "pile_stress_kPa", "soil_stress_kPa",
            "stress_ratio", "encasement_load_share", "steps", "model_time_s", "plate_speed_mm_per_s",
            "inertial_number", "unbalanced_force"]
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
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
        "settlement_recovered_mm": peak["settlement_peak_mm"] - rest["settlement_peak_mm"],
        "stress_ratio_peak": peak["stress_ratio"], "encasement_load_share_peak": peak["encasement_load_share"],
        "max_inertial_number": max(inertial) if inertial else float("nan"),
        "zero_load_drift_mm": scene.zero_load_drift_mm, "build_wall_s": scene.build_wall_s})


def disc_materials(scene):
    """{id: 'sand' | 'aggregate' | 'encasement'} of every disc of the scene (not the plate, not the walls)."""
    groups = (("sand", scene.sand), ("aggregate", scene.aggregate), ("encasement", encasement_ids(scene.chains)))
    return {i: name for name, ids in groups for i in ids}


def disc_positions(scene):
    """{id: (x, y)} of every disc of :func:`disc_materials`, m."""
    return {i: (O.bodies[i].state.pos[0], O.bodies[i].state.pos[1]) for i in disc_materials(scene)}


def creep_geometry(cfg, scene):
    """Where the creep test's displacement field is read, mm: the surface, the plate, the column
    footprints (the stress records' own, :func:`stress_geometry`; none in the control)."""
    _, _, xs, half_width, D, _, _ = stress_geometry(cfg, scene)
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


def write_creep(out, test, scene, ramp_steps, cfg):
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
                                                 "hold_steps": rows[-1]["hold_steps"],
                                                 "settlement_rise_mm": rise,
                                                 "settlement_hold_mm": rows[-1]["settlement_mm"] - rise,
                                                 "geometry": creep_geometry(cfg, scene), "complete": True})


# ----------------------------------------------------------------------------- main
def write_json(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
    os.replace(tmp, path)


def main(argv):
    args = parse(argv)
    cfg = load_config(args.config, args.scale, settings=args.set)
    steps = steps_per_cycle(cfg, args)
    check_inputs(cfg, args, steps)
    # the contact micro-parameters: from the biaxial calibration (or the config's, as configured)
    column_case = cfg["cases"][args.case]["column_radius_mm"] is not None
    cfg, micro_source = with_micro_parameters(
        cfg, args.calibration or os.path.join(REPO, "results", cfg["scale"], "calibration"),
        ("sand", "aggregate") if column_case else ("sand",))
    for mat in ("sand", "aggregate"):
        m = cfg["materials"][mat]
        dem2d.log("micro-parameters of the %s (%s): kn %.4g N/m, ks/kn %.3f, friction %.1f deg" % (
            mat, micro_source.get(mat, {}).get("file", "config") if isinstance(micro_source.get(mat), dict)
            else "config", m["contact_normal_stiffness_N_per_m"], m["contact_stiffness_ratio"],
            m["contact_friction_deg"]))
    seed = args.seed if args.seed is not None else cfg["seeds"][0]
    n_cycles = args.cycles or cfg["load"]["cycles"]
    packing_file = args.packing or os.path.join(REPO, "results", cfg["scale"], "packing", "seed%d.txt" % seed)
    if not args.from_built and not os.path.exists(packing_file):
        raise SystemExit("packing file %s does not exist: build it with yade_scripts/packing.py" % packing_file)
    out = args.out
    os.makedirs(out, exist_ok=True)
    # the step calibration resumes from its own files (calibrate_steps), not from a run's checkpoint
    scene = resume(out, cfg) if args.resume and not args.calibrate_steps else None
    if scene is not None:
        restore_records(out, scene.cycle)
    else:
        # a fresh start: files of an earlier run must not be appended to
        for f in RECORD_FILES + ("run.json", "checkpoint.yade.gz"):
            if os.path.exists(os.path.join(out, f)):
                os.remove(os.path.join(out, f))
        remove_record_copies(out)
        if args.from_built:
            scene = load_scene(args.from_built, cfg)
            if scene.case != args.case or scene.seed != seed:
                raise ConfigError(["--from-built %s: holds case %s seed %d, not case %s seed %d"
                                   % (args.from_built, scene.case, scene.seed, args.case, seed)])
            dem2d.log("loaded the built scene of case %s from %s (built in %.1f s)" % (
                scene.case, args.from_built, scene.build_wall_s))
        else:
            scene = build(cfg, args.case, packing_file, seed)
            if args.build_only:
                save_built(scene, cfg, out)
        dem2d.log("built case %s: %d sand, %d aggregate, %d chain discs, %d bonds, dt %.3g s, zero-load drift"
                  " %.4f mm, %.1f s" % (scene.case, len(scene.sand), len(scene.aggregate),
                                        sum(len(c[2]) for c in scene.chains), len(scene.pairs), scene.dt,
                                        scene.zero_load_drift_mm, scene.build_wall_s))
        if args.build_only:
            return
        if args.calibrate_steps:
            result = calibrate_steps(cfg, scene, out, resume=args.resume, stop_after=args.stop_after_cycle)
            if result is not None:
                write_json(os.path.join(out, "steps.json"), result)
            return
        if args.creep_test:
            write_creep(out, creep_test(cfg, scene, steps // 2, args.creep_test), scene, steps // 2, cfg)
            return
        if args.dump_state:
            import state_dump
            state_dump.write_state(out, scene, cfg)
            return
        if args.single_loading:
            rest = args.rest_steps if args.rest_steps is not None else args.single_loading // 5
            scene.load_start_iter, scene.load_start_time = O.iter, O.time
            import state_dump
            peak_dir = os.path.join(out, "at_peak")
            os.makedirs(peak_dir, exist_ok=True)
            rows = single_loading(cfg, scene, args.single_loading, rest,
                                  at_peak=lambda: state_dump.write_state(peak_dir, scene, cfg))
            write_single_loading(out, rows, scene, cfg, args.single_loading, rest)
            return
        start_loading(cfg, scene, steps)
    finished = run_cycles(cfg, scene, steps, n_cycles, out, bare=args.bare, stop_after=args.stop_after_cycle)
    if not finished:
        return
    broken, tension = rec.bond_state(scene.pairs)
    loading_steps = O.iter - scene.load_start_iter
    chain_count = sum(len(c[2]) for c in scene.chains)
    report = {
        "format_version": RUN_FORMAT_VERSION,
        "complete": True, "case": scene.case, "scale": cfg["scale"], "seed": seed, "cycles": n_cycles,
        "particles": {"sand": len(scene.sand), "aggregate": len(scene.aggregate), "encasement": chain_count,
                      "total": len(scene.sand) + len(scene.aggregate) + chain_count},
        "bonds": len(scene.pairs), "broken_bonds": broken, "max_bond_tension_N": tension,
        "columns": len(scene.column_x), "cohesive_interactions": _cohesive_interactions(),
        "rolling_resistance": _rolling_resistance(cfg),
        "bond_strength_N": col.bond_strengths(cfg)[0], "bond_kn_N_per_m": scene.bond_kn,
        "interactions": len([i for i in O.interactions if i.isReal]),
        "dt_s": O.dt, "local_damping": O.engines[-1].damping, "steps": O.iter, "loading_steps": loading_steps,
        "loading_protocol": cfg["dem"]["loading_protocol"],
        # staged: the steps per cycle are the levels' own (stages.csv); this is their mean
        "steps_per_cycle": int(round(loading_steps / n_cycles)) if staged(cfg) else steps,
        "steps_per_cycle_source": "staged levels (stages.csv)" if staged(cfg) else args.steps_per_cycle_source,
        "staged_loading": dict(cfg["dem"]["staged_loading"],
                               levels_not_at_rest=getattr(scene, "levels_not_at_rest", 0)) if staged(cfg) else None,
        "build_wall_s": scene.build_wall_s, "loading_wall_s": scene.loading_wall_s,
        "steps_per_s": loading_steps / max(scene.loading_wall_s, 1e-9),
        "seconds_per_cycle": scene.loading_wall_s / max(1, n_cycles),
        "zero_load_drift_mm": scene.zero_load_drift_mm, "zero_load_drift_ok": scene.drift_ok,
        "threads": O.numThreads, "yade_version": yade.config.version, "bare": args.bare,
        "micro_parameters": {mat: {"kn_N_per_m": cfg["materials"][mat]["contact_normal_stiffness_N_per_m"],
                                   "ks_ratio": cfg["materials"][mat]["contact_stiffness_ratio"],
                                   "friction_deg": cfg["materials"][mat]["contact_friction_deg"],
                                   "source": micro_source.get(mat, "not used")} for mat in ("sand", "aggregate")},
        "resumed_from_cycles": scene.resumed_from, "final_settlement_mm": settlement_mm(scene),
        "plate_y_mm": O.bodies[scene.plate].state.pos[1] / MM,
        "max_particle_excursion_mm": _max_excursion(cfg),
    }
    write_json(os.path.join(out, "run.json"), report)
    ck = os.path.join(out, "checkpoint.yade.gz")
    if os.path.exists(ck):
        os.remove(ck)
    remove_record_copies(out)
    dem2d.log("case %s done: settlement %.3f mm after %d cycles, %.0f steps/s" % (
        scene.case, report["final_settlement_mm"], n_cycles, report["steps_per_s"]))


def _cohesive_interactions():
    """Interactions that carry a bond (adhesion > 0): must be exactly the chain-neighbour pairs."""
    return sum(1 for i in O.interactions if i.isReal and getattr(i.phys, "normalAdhesion", 0.0) > 0)


def _rolling_resistance(cfg):
    """How the disc-disc contacts resist rolling at the end of a run (checks the contact law).

    ``unbonded_capped``: unbonded contacts with a rolling stiffness whose rolling moment is capped
    at min(eta1 R1, eta2 R2) F_n, the etas of the config (to 0.1 %); ``unbonded_other``: unbonded
    disc contacts that are not; ``unbonded_with_moment``: unbonded contacts that carry a rolling
    moment (the law computes it: ``always_use_moment_law``); ``bonds_uncapped``: bonds whose
    bending is elastic and uncapped. Counted once, at the end of a run.
    """
    eta = {m: cfg["materials"][m]["rolling_friction"] for m in ("sand", "aggregate", "encasement")}
    capped = other = bonds = moment = 0
    for i in O.interactions:
        if not i.isReal or not hasattr(i.phys, "maxRollPl"):
            continue
        if getattr(i.phys, "normalAdhesion", 0.0) > 0:
            bonds += i.phys.maxRollPl < 0
            continue
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        cap = min(eta[b1.material.label] * b1.shape.radius, eta[b2.material.label] * b2.shape.radius)
        ok = i.phys.kr > 0 and abs(i.phys.maxRollPl - cap) <= 1e-3 * cap
        capped += ok
        other += not ok
        moment += i.phys.moment_bending.norm() > 0
    return {"unbonded_capped": capped, "unbonded_other": other, "unbonded_with_moment": moment,
            "bonds_uncapped": bonds}


def _max_excursion(cfg):
    """How far (mm) any disc lies outside the model box (0 when every disc is inside)."""
    W = cfg["model"]["width_mm"] * MM
    worst = 0.0
    for b in O.bodies:
        if b.shape.__class__.__name__ != "Sphere":
            continue
        x, y = b.state.pos[0], b.state.pos[1]
        worst = max(worst, -x, x - W, -y)
    return worst / MM


try:
    main(sys.argv[1:])
except ConfigError as err:
    sys.stderr.write(str(err) + "\n")
    raise SystemExit(2)
