"""Numerical biaxial tests of one granular material, and the calibration of its micro-parameters (§2.2).

    yade -n -x -j1 yade_scripts/biaxial.py --material sand --scale quick --out results/quick/calibration/sand.json
        [--config FILE] [--seed 1] [--no-search] [--kn N_PER_M --ks-ratio R --friction-deg DEG]

The sample: a rectangle of 2D-constrained discs of the material's gradation (the same gradation,
disc masses, out-of-plane thickness t, contact law with its rolling resistance, and local damping
as the foundation model), between four rigid, frictionless platens (frictionless so that the
ends do not restrain the sample). No gravity.

1. A random cloud in a box that the full-size discs would fill at 86 % (beyond jamming), radii
   grown to full size frictionless, so that the sample jams densely as the foundation's packing
   (grown frictionless); then the four platens, stress-controlled, release it to half the lowest
   confining stress. This state is saved and every test starts from it.
2. Per test: the micro-parameters (kn, ks/kn, friction) are set, all four platens bring the
   sample to the confining stress sigma_3 (isotropic consolidation, with friction).
3. Shearing: the top and bottom platens approach each other at a constant axial strain rate,
   the lateral platens keep sigma_3. The rate is set by an inertial number
   I = eps_dot d_mean sqrt(rho / sigma_3) (config ``calibration.inertial_number``; I <= 1e-3 is
   the quasi-static regime). Quasi-static is checked, not assumed: every record carries the
   difference of the top and bottom platen forces relative to their mean, and the test reports
   its median over the hardening range.

Stress control: a stress-controlled platen is a free rigid body (free along its normal only)
pushed by a constant force sigma L t (a C++ ``ForceEngine``; the force follows the platen length
L every few steps), so the sample's own contact forces balance it, with the model's local damping.
(A velocity servo on the contact force, PFC's, was tried first: stable only at gains so low that
the lateral stress lagged by several times sigma_3 while shearing.)

Stresses are plane stresses: platen force / (platen length x t), t the out-of-plane thickness of
the model; compression and contraction are positive.

Calibration (default; ``--no-search`` runs the tests once with the given micro-parameters): the
tests run at every confining stress of ``calibration.confining_stresses_kPa``, the analysis
(analysis/biaxial.py) reads E, nu, phi, psi, and the micro-parameters are updated, each by the
macro value it governs (E by kn, nu by ks/kn, phi by the contact friction: proportional first,
then secant steps), until every targeted macro value is within ``calibration.tolerance`` of the
config's target or ``calibration.max_iterations`` is reached. The output JSON holds the micro
values used, the macro values measured, the targets, every iteration, and the records of the
chosen iteration are written next to it (``<out stem>_tests.csv``).
"""
import csv
import json
import math
import os
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

import yade  # noqa: E402
from yade import *  # noqa: E402,F401,F403
from yade import pack, utils  # noqa: E402

import dem2d  # noqa: E402
from analysis import biaxial as bx  # noqa: E402
from gesc.calibration import calibration_start  # noqa: E402
from gesc.config import ConfigError, load_config  # noqa: E402
from gesc.units import KPA, MM  # noqa: E402

SHRINK = 0.6
GROWTH_STAGES = 10
STEPS_PER_STAGE = 200
STRESS_TOLERANCE = 0.01   # consolidation ends when every platen stress is within 1 % of its goal ...
FORCE_UPDATE_STEPS = 20   # the platen forces follow the platen lengths this often
PLATEN_MASS_FACTOR = 0.1  # platen mass against the row of discs along it: light, or the lateral platens
                          # lag behind the sample at the start of shearing (measured: at 2.0 the lateral
                          # strain grew as t^2 over the first 0.3 % of axial strain and nu read 0.05)
CONSOLIDATION_UNBALANCED = 0.01   # ... and the unbalanced force ratio is below this
CONSOLIDATION_MAX_STEPS = 200000
RECORDS_PER_TEST = 400    # records over the whole test ...
FINE_STRAIN = 0.005        # ... and as many again over the first 0.5 % of axial strain, where E50 is read

MATERIALS = ("sand", "aggregate")
TEST_COLUMNS = ["confining_kPa", "axial_strain", "lateral_strain", "volumetric_strain", "axial_stress_kPa",
                "lateral_stress_kPa", "deviator_kPa", "platen_imbalance", "inertial_number"]


def parse(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="biaxial.py", description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=None)
    ap.add_argument("--scale", default=None)
    ap.add_argument("--material", required=True, help="one of %s" % (MATERIALS,))
    ap.add_argument("--seed", type=int, default=None, help="sample seed (default: the first packing seed)")
    ap.add_argument("--out", required=True, help="output JSON (the calibration)")
    ap.add_argument("--no-search", action="store_true", help="one iteration with the given micro-parameters")
    ap.add_argument("--kn", type=float, default=None, help="start contact normal stiffness (N/m)")
    ap.add_argument("--ks-ratio", type=float, default=None, help="start ks/kn")
    ap.add_argument("--friction-deg", type=float, default=None, help="start contact friction angle (deg)")
    return ap.parse_args(argv)


def check_inputs(cfg, args):
    problems = []
    if args.material not in MATERIALS:
        problems.append("--material %r: must be one of %s" % (args.material, list(MATERIALS)))
    if args.kn is not None and not args.kn > 0:
        problems.append("--kn %r: must be > 0 N/m" % args.kn)
    if args.ks_ratio is not None and not 0 < args.ks_ratio <= 1:
        problems.append("--ks-ratio %r: must be in (0, 1]" % args.ks_ratio)
    if args.friction_deg is not None and not 0 <= args.friction_deg < 90:
        problems.append("--friction-deg %r: must be in [0, 90)" % args.friction_deg)
    if problems:
        raise ConfigError(problems)


# ----------------------------------------------------------------------------- sample
class Sample:
    """Platen ids and the sample's reference size, kept in Python."""

    def __init__(self, cfg, material):
        c = cfg["calibration"]
        self.t = cfg["model"]["out_of_plane_thickness_mm"] * MM
        self.density = cfg["materials"][material]["density_kg_m3"]
        self.rmin, self.rmax = dem2d.gradation(cfg, material)
        self.r_ref = dem2d.gradation_mean_radius(cfg, material)
        self.n = int(c["sample_particles"])
        self.aspect = float(c["sample_aspect_ratio"])
        mean_r2 = (self.rmax ** 3 - self.rmin ** 3) / (3 * (self.rmax - self.rmin)) if self.rmax > self.rmin \
            else self.rmin ** 2
        area = self.n * math.pi * mean_r2 / 0.86        # 86 %: beyond jamming, the growth compacts it
        self.w0 = math.sqrt(area / self.aspect)
        self.h0 = self.aspect * self.w0
        self.d_mean = self.rmin + self.rmax
        self.walls = {}

    # platen geometry ------------------------------------------------------------------
    def width(self):
        return (O.bodies[self.walls["right"]].state.pos[0] - O.bodies[self.walls["left"]].state.pos[0]
                - 2 * self.half_thick)

    def height(self):
        return (O.bodies[self.walls["top"]].state.pos[1] - O.bodies[self.walls["bottom"]].state.pos[1]
                - 2 * self.half_thick)

    def stresses(self):
        """(sigma_axial, sigma_lateral, relative top/bottom force difference), plane stresses in Pa."""
        w, h = self.width(), self.height()
        ft, fb = contact_force(self, "top"), contact_force(self, "bottom")
        fl, fr = contact_force(self, "left"), contact_force(self, "right")
        s_ax = 0.5 * (ft + fb) / (w * self.t)
        s_lat = 0.5 * (fl + fr) / (h * self.t)
        imbalance = abs(ft - fb) / max(0.5 * (ft + fb), 1e-30)
        return s_ax, s_lat, imbalance


AXIS = {"top": 1, "bottom": 1, "left": 0, "right": 0}
INWARD = {"top": -1.0, "bottom": 1.0, "left": 1.0, "right": -1.0}


def engine(label):
    return [e for e in O.engines if e.label == label][0]


def contact_force(s, wall):
    """The magnitude of the sample's force on a platen (its total force less the pushing engine's)."""
    f = O.forces.f(s.walls[wall])[AXIS[wall]]
    e = engine("push_" + wall)
    if not e.dead:
        f -= e.force[AXIS[wall]]
    return abs(f)


def build_sample(cfg, material, seed):
    """Cloud, frictionless growth, frictionless isotropic compaction; returns the Sample (state saved)."""
    s = Sample(cfg, material)
    O.reset()
    m = cfg["materials"][material]
    mat = dem2d.granular_material(cfg, material, friction_deg=0.0)
    wall_mat = dem2d.make_frict_material("platen", s.density, 0.0)
    sp = pack.SpherePack()
    placed = sp.makeCloud((0, 0, 0), (s.w0, s.h0, 0), rMean=SHRINK * 0.5 * (s.rmin + s.rmax),
                          rRelFuzz=(s.rmax - s.rmin) / (s.rmax + s.rmin), num=s.n, seed=seed)
    if placed != s.n:
        raise SystemExit("biaxial: makeCloud placed %d of %d discs" % (placed, s.n))
    ids = sp.toSimulation(material=mat)
    for i in ids:
        O.bodies[i].state.blockedDOFs = dem2d.BLOCKED_2D
        dem2d.set_disc_mass(O.bodies[i], s.density, s.t)
    thick = 4 * s.rmax
    s.half_thick = thick / 2
    half_z = 2 * s.rmax
    big = 2 * max(s.w0, s.h0)
    s.walls = {
        "bottom": dem2d.make_box((s.w0 / 2, -thick / 2, 0), (big, thick / 2, half_z), wall_mat),
        "top": dem2d.make_box((s.w0 / 2, s.h0 + thick / 2, 0), (big, thick / 2, half_z), wall_mat),
        "left": dem2d.make_box((-thick / 2, s.h0 / 2, 0), (thick / 2, big, half_z), wall_mat),
        "right": dem2d.make_box((s.w0 + thick / 2, s.h0 / 2, 0), (thick / 2, big, half_z), wall_mat),
    }
    kn = m["contact_normal_stiffness_N_per_m"]
    kn_mm, ks_mm = dem2d.stiffness_matchmakers([], kn, kn * m["contact_stiffness_ratio"])
    eng = dem2d.engines(kn_mm, ks_mm, damping=cfg["dem"]["local_damping"], gravity=0.0, timestep_safety=0.8)
    pushers = [ForceEngine(ids=[s.walls[w]], force=(0, 0, 0), dead=True, label="push_" + w) for w in s.walls]
    O.engines = eng[:-1] + pushers + [eng[-1],
                                      PyRunner(command="follow_lengths()", iterPeriod=FORCE_UPDATE_STEPS,
                                               label="lengthRunner"),
                                      PyRunner(command="record()", iterPeriod=1000, dead=True, label="recordRunner")]
    m_disc = s.density * math.pi * (0.5 * s.d_mean) ** 2 * s.t
    for w, i in s.walls.items():
        length = s.w0 if AXIS[w] == 1 else s.h0
        O.bodies[i].dynamic = True      # integrated by Newton; blockedDOFs say along what
        O.bodies[i].state.mass = PLATEN_MASS_FACTOR * m_disc * length / s.d_mean
    O.dt = 1e-7
    s.mat = mat
    s.ids = list(ids)
    grow = (1.0 / SHRINK) ** (1.0 / GROWTH_STAGES)
    BOUNDARY.sample = s
    BOUNDARY.set({})                       # platens fixed while the radii grow
    for _ in range(GROWTH_STAGES):      # (a few O.run calls: each costs ~40 ms)
        utils.growParticles(grow, updateMass=False, dynamicOnly=True)
        for i in ids:
            dem2d.set_disc_mass(O.bodies[i], s.density, s.t)
        dem2d.refresh_contacts()
        O.run(STEPS_PER_STAGE, True)
    sigma_lo = min(cfg["calibration"]["confining_stresses_kPa"]) * KPA
    consolidate(s, 0.5 * sigma_lo)
    s.area_fraction = sum(math.pi * O.bodies[i].shape.radius ** 2 for i in ids) / (s.width() * s.height())
    return s


# ----------------------------------------------------------------------------- platens
class _Boundary:
    """Which platen is stress-controlled (free, pushed by sigma L t), moved at a set velocity, or fixed."""

    def __init__(self):
        self.sample = None
        self.goals = {}

    def set(self, goals, velocities=None):
        """Stress goals {wall: Pa}; velocities {wall: m/s, positive outward}; every other platen is fixed."""
        s = self.sample
        self.goals = dict(goals)
        for wall, body_id in s.walls.items():
            b = O.bodies[body_id]
            e = engine("push_" + wall)
            if wall in self.goals:
                b.state.blockedDOFs = "yzXYZ" if AXIS[wall] == 0 else "xzXYZ"
                e.dead = False
            else:
                b.state.blockedDOFs = "xyzXYZ"
                e.dead = True
                v = -INWARD[wall] * (velocities or {}).get(wall, 0.0)
                b.state.vel = Vector3(0, v, 0) if AXIS[wall] == 1 else Vector3(v, 0, 0)
        self.follow()

    def follow(self):
        """Each pushing force = goal x current platen length x t, pointing into the sample."""
        s = self.sample
        if s is None or not self.goals:
            return
        w, h = s.width(), s.height()
        for wall, goal in self.goals.items():
            f = INWARD[wall] * goal * (w if AXIS[wall] == 1 else h) * s.t
            engine("push_" + wall).force = Vector3(0, f, 0) if AXIS[wall] == 1 else Vector3(f, 0, 0)


BOUNDARY = _Boundary()


def follow_lengths():
    BOUNDARY.follow()


def consolidate(s, sigma, chunk=2000):
    """All four platens stress-controlled at ``sigma`` until it holds and the sample is at rest.

    (Each ``O.run`` call costs about 40 ms of overhead in this YADE: run in chunks of thousands.)
    """
    BOUNDARY.set({w: sigma for w in s.walls})
    done = 0
    while done < CONSOLIDATION_MAX_STEPS:
        O.run(chunk, True)
        done += chunk
        s_ax, s_lat, _ = s.stresses()
        if (abs(s_ax - sigma) < STRESS_TOLERANCE * sigma and abs(s_lat - sigma) < STRESS_TOLERANCE * sigma
                and utils.unbalancedForce() < CONSOLIDATION_UNBALANCED):
            dem2d.log("biaxial: consolidated to %.2f kPa in %d steps" % (sigma / KPA, done))
            return done
    raise SystemExit("biaxial: consolidation to %.1f kPa did not converge in %d steps (axial %.2f, lateral %.2f kPa)"
                     % (sigma / KPA, done, s_ax / KPA, s_lat / KPA))


def set_micro(s, kn, ks_ratio, friction_deg):
    """Contact stiffnesses and friction for new contacts (material, Ip2 MatchMaker) and existing ones.

    kn is the stiffness of a contact of two discs of the mean radius (dem2d.make_granular_material);
    the rolling resistance is the config's, not searched.
    """
    loop = [e for e in O.engines if e.label == "interactionLoop"][0]
    ip2 = [f for f in loop.physDispatcher.functors if f.label == "ip2frict"][0]
    ip2.kn, ip2.ks = dem2d.stiffness_matchmakers([], kn, kn * ks_ratio)      # disc-platen contacts
    mat = O.materials[s.mat]
    mat.young, mat.poisson = dem2d.mean_radius_stiffness(kn, s.r_ref), ks_ratio
    mat.frictionAngle = math.radians(friction_deg)
    tan_phi = math.tan(math.radians(friction_deg))
    for i in O.interactions:
        if not i.isReal:
            continue
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        platen = b1.shape.__class__.__name__ == "Box" or b2.shape.__class__.__name__ == "Box"
        if platen:
            i.phys.kn, i.phys.ks = kn, kn * ks_ratio
        else:
            dem2d.granular_contact_stiffness(i.phys, b1.shape.radius, b2.shape.radius, mat)
        i.phys.tangensOfFrictionAngle = 0.0 if platen else tan_phi


# ----------------------------------------------------------------------------- one test
def shear_test(cfg, s, sigma3, kn, ks_ratio, friction_deg):
    """Consolidate to sigma3 with the given micro-parameters, then shear; returns the records."""
    c = cfg["calibration"]
    O.loadTmp("sample")
    BOUNDARY.sample = s
    set_micro(s, kn, ks_ratio, friction_deg)
    BOUNDARY.set({})
    dem2d.freeze_timestep(60)          # dt of this stiffness, frozen for the test
    consolidate(s, sigma3)
    w0, h0 = s.width(), s.height()
    rate = bx.strain_rate_at_inertial_number(c["inertial_number"], s.d_mean, s.density, sigma3)   # axial, 1/s
    v = 0.5 * rate * h0
    BOUNDARY.set({"left": sigma3, "right": sigma3}, {"top": -v, "bottom": -v})
    eps_max = c["max_axial_strain"]
    total_steps = int(math.ceil(eps_max / (rate * O.dt)))
    fine_steps = min(total_steps, int(math.ceil(FINE_STRAIN / (rate * O.dt))))
    O.run(1, True)      # the platen forces of a step under the new control before the first record
    rows = [_record(s, sigma3, w0, h0, rate)]
    RECORDER.update(sample=s, sigma3=sigma3, w0=w0, h0=h0, rate=rate, rows=rows)
    # records are taken in the simulation loop (a PyRunner); two O.run calls: fine, then coarse records
    runner = engine("recordRunner")
    for steps in (fine_steps - 1, total_steps - fine_steps):
        if steps <= 0:
            continue
        runner.iterPeriod, runner.iterLast, runner.dead = max(1, steps // RECORDS_PER_TEST), O.iter, False
        O.run(steps, True)
    runner.dead = True
    rows.append(_record(s, sigma3, w0, h0, rate))
    return rows, {"steps": total_steps, "dt_s": O.dt, "axial_strain_rate_per_s": rate,
                  "sample_width_mm": w0 / MM, "sample_height_mm": h0 / MM}


RECORDER = {}


def record():
    r = RECORDER
    r["rows"].append(_record(r["sample"], r["sigma3"], r["w0"], r["h0"], r["rate"]))


def _record(s, sigma3, w0, h0, rate):
    s_ax, s_lat, imb = s.stresses()
    e_ax = (h0 - s.height()) / h0
    e_lat = (w0 - s.width()) / w0
    e_vol = 1.0 - (s.width() * s.height()) / (w0 * h0)
    inertial = bx.inertial_number(rate, s.d_mean, s.density, max(s_lat, 1e-9))
    return {"confining_kPa": sigma3 / KPA, "axial_strain": e_ax, "lateral_strain": e_lat, "volumetric_strain": e_vol,
            "axial_stress_kPa": s_ax / KPA, "lateral_stress_kPa": s_lat / KPA, "deviator_kPa": (s_ax - s_lat) / KPA,
            "platen_imbalance": imb, "inertial_number": inertial}


def run_tests(cfg, s, micro):
    """The tests at every confining stress; returns (records by confinement, macro values, test info)."""
    c = cfg["calibration"]
    records, info = {}, {}
    for sigma_kpa in c["confining_stresses_kPa"]:
        t0 = time.time()
        rows, meta = shear_test(cfg, s, sigma_kpa * KPA, micro["kn_N_per_m"], micro["ks_ratio"],
                                micro["friction_deg"])
        meta["wall_time_s"] = time.time() - t0
        records[sigma_kpa] = rows
        info[sigma_kpa] = meta
    macro = bx.macro_properties({k: bx.as_arrays(v) for k, v in records.items()}, c["reference_confining_kPa"])
    return records, macro, info


# ----------------------------------------------------------------------------- calibration search
def targets(cfg, material):
    m = cfg["materials"][material]
    t = {"youngs_modulus_MPa": m["youngs_modulus_MPa"], "poisson_ratio": m["poisson_ratio"]}
    if "friction_angle_deg" in m:
        t["friction_angle_deg"] = m["friction_angle_deg"]
    return t


def calibrate(cfg, material, s, start, search=True):
    c = cfg["calibration"]
    goal = targets(cfg, material)
    tol = c["tolerance"]
    micro = dict(start)
    iterations, history = [], []
    best = None
    n_iter = c["max_iterations"] if search else 1
    for k in range(1, n_iter + 1):
        t0 = time.time()
        records, macro, info = run_tests(cfg, s, micro)
        errors = bx.relative_errors(macro, goal)
        worst = float(max(abs(e) for e in errors.values()))
        entry = {"iteration": k, "micro": dict(micro), "macro": macro, "relative_errors": errors,
                 "within_tolerance": bool(worst <= tol), "wall_time_s": time.time() - t0, "tests": info}
        iterations.append(entry)
        history.append((dict(micro), macro))
        dem2d.log("calibration %s: iteration %d of at most %d: kn %.4g N/m  ks/kn %.3f  friction %.1f deg -> "
                  "E %.2f MPa  nu %.3f  phi %.1f deg  (worst error %.1f %%, %.0f s)" % (
                      material, k, n_iter, micro["kn_N_per_m"], micro["ks_ratio"], micro["friction_deg"],
                      macro["youngs_modulus_MPa"], macro["poisson_ratio"], macro["friction_angle_deg"],
                      100 * worst, entry["wall_time_s"]))
        if best is None or worst < best[0]:
            best = (worst, entry, records)
        if worst <= tol:
            break
        micro = bx.next_micro(history, goal, bounds=c["search_bounds"])
    return best, iterations


def write_outputs(out, cfg, material, s, best, iterations, wall):
    worst, entry, records = best
    goal = targets(cfg, material)
    result = {
        "material": material, "scale": cfg["scale"],
        "micro": entry["micro"], "macro": entry["macro"], "targets": goal,
        "relative_errors": entry["relative_errors"], "tolerance": cfg["calibration"]["tolerance"],
        "converged": bool(entry["within_tolerance"]), "chosen_iteration": entry["iteration"],
        "iterations": iterations,
        "method": bx.METHOD,
        "sample": {"particles": len(s.ids), "area_fraction_start": s.area_fraction,
                   "radius_min_mm": s.rmin / MM, "radius_max_mm": s.rmax / MM,
                   "out_of_plane_thickness_mm": s.t / MM, "platen_friction_deg": 0.0,
                   "local_damping": cfg["dem"]["local_damping"],
                   "inertial_number": cfg["calibration"]["inertial_number"]},
        "confining_stresses_kPa": list(cfg["calibration"]["confining_stresses_kPa"]),
        "wall_time_s": wall, "threads": O.numThreads, "yade_version": yade.config.version,
    }
    stem = os.path.splitext(out)[0]
    tmp_csv = stem + "_tests.csv.tmp"
    with open(tmp_csv, "w", newline="") as fh:
        wr = csv.DictWriter(fh, fieldnames=TEST_COLUMNS)
        wr.writeheader()
        for sigma in sorted(records):
            for row in records[sigma]:
                wr.writerow({k: "%.8g" % row[k] for k in TEST_COLUMNS})
    os.replace(tmp_csv, stem + "_tests.csv")
    tmp = out + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(result, fh, indent=1, sort_keys=True)
    os.replace(tmp, out)
    return result


def main(argv):
    args = parse(argv)
    cfg = load_config(args.config, args.scale)
    check_inputs(cfg, args)
    start = calibration_start(cfg, args.material)
    for k, v in (("kn_N_per_m", args.kn), ("ks_ratio", args.ks_ratio), ("friction_deg", args.friction_deg)):
        if v is not None:
            start[k] = v
    seed = args.seed if args.seed is not None else cfg["seeds"][0]
    t0 = time.time()
    s = build_sample(cfg, args.material, seed)
    O.saveTmp("sample")
    dem2d.log("biaxial %s: %d discs, %.1f x %.1f mm, area fraction %.3f after frictionless compaction (%.0f s)" % (
        args.material, len(s.ids), s.width() / MM, s.height() / MM, s.area_fraction, time.time() - t0))
    best, iterations = calibrate(cfg, args.material, s, start, search=not args.no_search)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    res = write_outputs(args.out, cfg, args.material, s, best, iterations, time.time() - t0)
    dem2d.log("biaxial %s: %s after %d iterations, %.0f s: %s" % (
        args.material, "within tolerance" if res["converged"] else "NOT within tolerance", len(iterations),
        res["wall_time_s"], json.dumps(res["relative_errors"])))


try:
    main(sys.argv[1:])
except ConfigError as err:
    sys.stderr.write(str(err) + "\n")
    raise SystemExit(2)
