"""Numerical biaxial tests of one granular material, and the calibration of its micro-parameters (§2.2).

    yade -n -x -j1 yade_scripts/biaxial.py --material sand --scale quick --out results/quick/materials/sand.json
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
(gesc/biaxial.py) reads E, nu, phi, psi, and the micro-parameters are updated, each by the
macro value it governs (E by kn, nu by ks/kn, phi by the contact friction: proportional first,
then secant steps), until every targeted macro value is within ``calibration.tolerance`` of the
config's target or ``calibration.max_iterations`` is reached. The output JSON holds the micro
values used, the macro values measured, the targets, every iteration, and the records of the
chosen iteration are written next to it (``<out stem>_tests.csv``).
"""
import csv
import json
import os
import sys
import time


# `from yade import *` rebinds __name__ (to "yade"): whether this file runs as the script is read first
AS_SCRIPT = __name__ == "__main__"
REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

import yade  # noqa: E402
from yade import *  # noqa: E402,F401,F403

import dem2d  # noqa: E402
from gesc import biaxial as bx  # noqa: E402
from gesc.calibration import GRANULAR as MATERIALS, calibration_start  # noqa: E402
from gesc.config import ConfigError, exit_on_config_error, load_config  # noqa: E402
from gesc.units import MM  # noqa: E402
# the PyRunners of the sample call follow_lengths() and record() in this, the main, namespace
from biaxial_sample import (TEST_COLUMNS, build_sample, follow_lengths, record, run_tests,  # noqa: E402,F401
                            sample_preparation)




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
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a config value (repeatable), e.g. --set calibration.sample_preparation=as_the_ground")
    ap.add_argument("--compaction-friction-deg", type=float, default=None,
                    help="the contact friction the sample is compacted with where its preparation compacts with"
                         " friction (as_the_ground, frictional: default the tests' start friction); e.g. the sand's,"
                         " to test the aggregate's law on a sample made as the column is (sand discs deposited as"
                         " the ground, then given the aggregate's law)")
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
                   "preparation": cfg["calibration"].get("sample_preparation", "frictionless"),
                   "grown_to_area_fraction": s.preparation["area_fraction"],
                   "growth_friction_deg": s.preparation["growth_friction_deg"],
                   "compaction_friction_deg": s.preparation["compaction_friction_deg"],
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
    cfg = load_config(args.config, args.scale, settings=args.set)
    check_inputs(cfg, args)
    start = calibration_start(cfg, args.material)
    for k, v in (("kn_N_per_m", args.kn), ("ks_ratio", args.ks_ratio), ("friction_deg", args.friction_deg)):
        if v is not None:
            start[k] = v
    seed = args.seed if args.seed is not None else cfg["seeds"][0]
    t0 = time.time()
    prep = sample_preparation(cfg, args.material, start["friction_deg"])
    if args.compaction_friction_deg is not None:
        if prep["compaction_friction_deg"] == 0.0:
            raise ConfigError(["--compaction-friction-deg: this sample is compacted frictionless"
                               " (calibration.sample_preparation %s, packing.deposit %s); it applies to a"
                               " preparation that compacts with friction" % (
                                   cfg["calibration"].get("sample_preparation", "frictionless"),
                                   cfg["packing"].get("deposit", "frictionless_first"))])
        prep["compaction_friction_deg"] = args.compaction_friction_deg
    s = build_sample(cfg, args.material, seed, prep)
    O.saveTmp("sample")
    dem2d.log("biaxial %s: %d discs, %.1f x %.1f mm, area fraction %.3f after the compaction (grown to %.3f with"
              " friction %.1f deg, compacted with %.1f deg; %.0f s)" % (
                  args.material, len(s.ids), s.width() / MM, s.height() / MM, s.area_fraction, prep["area_fraction"],
                  prep["growth_friction_deg"], prep["compaction_friction_deg"], time.time() - t0))
    best, iterations = calibrate(cfg, args.material, s, start, search=not args.no_search)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    res = write_outputs(args.out, cfg, args.material, s, best, iterations, time.time() - t0)
    dem2d.log("biaxial %s: %s after %d iterations, %.0f s: %s" % (
        args.material, "within tolerance" if res["converged"] else "NOT within tolerance", len(iterations),
        res["wall_time_s"], json.dumps(res["relative_errors"])))


if AS_SCRIPT:
    exit_on_config_error(main, sys.argv[1:])
