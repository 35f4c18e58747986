"""The calibration sample of one material in an oedometer: its constrained modulus, measured.

    yade -n -x -j1 yade_scripts/oedometer.py --material aggregate --scale quick
        --materials results/quick/materials --out OUT.json [--config FILE] [--seed 1]
        [--prepare-kPa 1] [--start-kPa 2] [--increment-kPa 5] [--levels 5]

The foundation's column and ground are loaded nearly as in an oedometer (the unit cell measures
them so, validation.unit_cell); the calibration measures E and nu in biaxial tests, and the
continuum turns them into a constrained modulus M = E(1 - nu)/((1 + nu)(1 - 2 nu)). This test
measures M of the same sample directly, so that the two readings can be set side by side:

1. The calibration's sample (yade_scripts/biaxial_sample.py: the same cloud, growth, platens
   and seed), compacted frictionless to ``--prepare-kPa`` (default half of sigma_0, as the
   calibration prepares at half its lowest confining stress), then given the calibration's
   micro-parameters (``--materials``: the calibration JSON) and consolidated isotropically to
   ``--start-kPa`` (sigma_0). A sample prepared above sigma_0 and unloaded to it has lost
   contacts: its coordination is not the calibration sample's.
2. The lateral platens are then held fixed (no lateral strain), and the top and bottom platens,
   stress-controlled, take the axial stress up to sigma_0 + ``--increment-kPa`` in ``--levels``
   equal steps and back down to sigma_0 in the same steps. Each level is held until the axial
   stress is within 1 % of its goal, the unbalanced force ratio is below 0.01 and the last 1,000
   steps moved the platens by at most 1 % of the level's own movement (a staged test: no
   loading rate enters).
3. Recorded at every level: the axial strain, the axial and lateral stresses, the sample's width
   (held: it does not change) and the tangent M from the level before. The output JSON gives M
   on loading (the secant from sigma_0 to the top), M on unloading (the stress and strain
   recovered from the top to the end), K = d sigma_lat / d sigma_ax on loading, the consolidated
   state, the sample's gradation and config, and the calibration's plane-strain E and nu.

Stresses are plane stresses (platen force / (platen length x t)); compression positive.
"""
import json
import os
import sys
import time

AS_SCRIPT = __name__ == "__main__"
REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

import yade  # noqa: E402
from yade import *  # noqa: E402,F401,F403

import dem2d  # noqa: E402
from gesc.calibration import GRANULAR as MATERIALS, read_calibration  # noqa: E402
from gesc.config import ConfigError, exit_on_config_error, load_config  # noqa: E402
from gesc.units import KPA, MM  # noqa: E402
# the PyRunners of the sample call follow_lengths() and record() in this, the main, namespace
import biaxial_sample as bs  # noqa: E402
from biaxial_sample import follow_lengths, record  # noqa: E402,F401

CHUNK = 1000
REST_FRACTION = 0.01     # ... and the last CHUNK steps moved the platens by at most 1 % of the level's own


def parse(argv):
    import argparse
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--config", default=None)
    p.add_argument("--scale", default=None)
    p.add_argument("--material", required=True, help="one of %s" % (MATERIALS,))
    p.add_argument("--materials", required=True, help="directory of the calibration JSONs (micro-parameters)")
    p.add_argument("--seed", type=int, default=None, help="sample seed (default: the first packing seed)")
    p.add_argument("--start-kPa", type=float, default=2.0, help="isotropic consolidation stress sigma_0, kPa")
    p.add_argument("--prepare-kPa", type=float, default=None,
                   help="stress of the frictionless preparation, kPa (default: half of --start-kPa)")
    p.add_argument("--increment-kPa", type=float, default=5.0, help="axial stress added at the top, kPa")
    p.add_argument("--levels", type=int, default=5, help="load steps up (and as many down)")
    p.add_argument("--out", required=True, help="output JSON")
    return p.parse_args(argv)


def check_inputs(args):
    problems = []
    if args.material not in MATERIALS:
        problems.append("--material %r: must be one of %s" % (args.material, list(MATERIALS)))
    if not 0.5 <= args.start_kPa <= 100:
        problems.append("--start-kPa %r: must be in [0.5, 100] kPa" % args.start_kPa)
    if args.prepare_kPa is not None and not 0.1 <= args.prepare_kPa <= args.start_kPa:
        problems.append("--prepare-kPa %r: must be in [0.1, --start-kPa = %r] kPa (a sample is consolidated"
                        " from below: unloading a frictional sample opens its contacts)"
                        % (args.prepare_kPa, args.start_kPa))
    if not 0 < args.increment_kPa <= 100:
        problems.append("--increment-kPa %r: must be in (0, 100] kPa" % args.increment_kPa)
    if not 1 <= args.levels <= 50:
        problems.append("--levels %r: must be in [1, 50]" % args.levels)
    if problems:
        raise ConfigError(problems)


def hold_axial(s, sigma):
    """Top and bottom platens pushed at ``sigma``, the lateral ones fixed, until at rest; steps taken."""
    return bs.hold(s, {"top": sigma, "bottom": sigma}, "oedometer level %.2f kPa" % (sigma / KPA), CHUNK,
                   creep_fraction=REST_FRACTION)


def main(argv):
    args = parse(argv)
    cfg = load_config(args.config, args.scale)
    check_inputs(args)
    cal = read_calibration(args.materials, args.material)
    micro = cal["micro"]
    seed = args.seed if args.seed is not None else cfg["seeds"][0]
    t0 = time.time()
    prepare = args.prepare_kPa if args.prepare_kPa is not None else 0.5 * args.start_kPa
    cfg["calibration"]["confining_stresses_kPa"] = [2.0 * prepare]   # build_sample prepares at half the lowest
    s = bs.build_sample(cfg, args.material, seed)
    bs.set_micro(s, micro["kn_N_per_m"], micro["ks_ratio"], micro["friction_deg"])
    bs.BOUNDARY.set({})
    dem2d.freeze_timestep(60)
    sigma0 = args.start_kPa * KPA
    bs.consolidate(s, sigma0)
    state = bs.consolidated_state(s)
    h0 = s.height()
    goals = [sigma0 + args.increment_kPa * KPA * k / args.levels for k in range(1, args.levels + 1)]
    goals += goals[-2::-1] + [sigma0]
    s_ax, s_lat, _ = s.stresses()
    rows = [{"level": 0, "goal_kPa": sigma0 / KPA, "axial_stress_kPa": s_ax / KPA, "lateral_stress_kPa": s_lat / KPA,
             "axial_strain": 0.0, "width_mm": s.width() / MM, "tangent_modulus_MPa": None, "steps": 0}]
    for k, g in enumerate(goals, start=1):
        steps = hold_axial(s, g)
        s_ax, s_lat, _ = s.stresses()
        strain = (h0 - s.height()) / h0
        d_strain = strain - rows[-1]["axial_strain"]
        tangent = (s_ax / KPA - rows[-1]["axial_stress_kPa"]) * KPA / d_strain / 1e6 if d_strain else None
        rows.append({"level": k, "goal_kPa": g / KPA, "axial_stress_kPa": s_ax / KPA,
                     "lateral_stress_kPa": s_lat / KPA, "axial_strain": strain, "width_mm": s.width() / MM,
                     "tangent_modulus_MPa": tangent, "steps": steps})
        dem2d.log("oedometer %s: level %d of %d, %.2f kPa, axial strain %.3e, lateral %.2f kPa, %d steps, %.0f s"
                  % (args.material, k, len(goals), s_ax / KPA, rows[-1]["axial_strain"], s_lat / KPA, steps,
                     time.time() - t0))
    top = rows[args.levels]
    end = rows[-1]
    d_sig = (top["axial_stress_kPa"] - rows[0]["axial_stress_kPa"]) * KPA
    d_sig_back = (top["axial_stress_kPa"] - end["axial_stress_kPa"]) * KPA
    result = {
        "material": args.material, "scale": cfg["scale"], "seed": seed, "micro": micro,
        "config": os.path.abspath(args.config) if args.config else "config.yaml",
        "radius_min_mm": s.rmin / MM, "radius_max_mm": s.rmax / MM,
        "calibration": {"file": os.path.join(args.materials, "%s.json" % args.material),
                        "plane_strain_equivalent": cal["macro"]["plane_strain_equivalent"],
                        "youngs_modulus_MPa": cal["macro"]["youngs_modulus_MPa"],
                        "poisson_ratio": cal["macro"]["poisson_ratio"],
                        "reference_confining_kPa": cal["macro"].get("reference_confining_kPa")},
        "prepare_kPa": prepare, "start_kPa": args.start_kPa, "increment_kPa": args.increment_kPa, "levels": args.levels,
        "consolidated": state, "dt_s": O.dt, "sample_height_mm": h0 / MM,
        "constrained_modulus_loading_MPa": d_sig / top["axial_strain"] / 1e6,
        "constrained_modulus_unloading_MPa": d_sig_back / (top["axial_strain"] - end["axial_strain"]) / 1e6,
        "lateral_stress_ratio_loading": (top["lateral_stress_kPa"] - rows[0]["lateral_stress_kPa"])
        / (top["axial_stress_kPa"] - rows[0]["axial_stress_kPa"]),
        "residual_axial_strain": end["axial_strain"],
        "levels_table": rows, "wall_time_s": time.time() - t0, "yade_version": yade.config.version,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(result, fh, indent=1, sort_keys=True)
    os.replace(tmp, args.out)
    dem2d.log("oedometer %s: M loading %.2f MPa, unloading %.2f MPa, K %.3f (%.0f s)" % (
        args.material, result["constrained_modulus_loading_MPa"], result["constrained_modulus_unloading_MPa"],
        result["lateral_stress_ratio_loading"], result["wall_time_s"]))


if AS_SCRIPT:
    exit_on_config_error(main, sys.argv[1:])
