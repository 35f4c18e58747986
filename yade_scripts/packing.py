"""Build the sand packing of one (scale, seed), once, for every case to start from.

    yade -n -x -j1 yade_scripts/packing.py --config CFG --seed 1 --out results/quick/packing/seed1.txt

Method (found by experiment to reach a dense packing fast; gravity deposition from a tall
cloud is far slower):
1. a random cloud of the gradation at 60 % of its radii in the closed model box (seeded:
   ``makeCloud(seed=...)``; one thread makes every later step bit-identical too);
2. the radii grown back to full size in stages, frictionless and without gravity;
   (the contact law throughout is the sand's: its calibrated kn and ks/kn with
   ``calibration.micro_parameters: calibrated``, as the ground is loaded with; else the config's);
3. gravity switched on and the deposit settled, frictionless first or with friction at once
   (``packing.deposit``); ``radius_expansion`` is PFC2D's way of making a sand of a stated
   porosity instead: the radii are multiplied so that the discs cover
   ``packing.expansion_area_fraction`` of the closed box, and grown to that size with the sand's
   contact friction on (a frictional assembly jams looser, and keeps fewer contacts, than a
   frictionless one), then gravity settles it with friction on; with ``packing.surface: levelled`` the lid stays on, free to move down,
   pressing the surface at ``packing.levelling_pressure_kPa`` (a screed: the surface grains
   conform to a flat plane, so that the plate later bears on the whole top layer), and is
   removed once the deposit has friction and is at rest; with ``free`` it is removed at once;
4. grains standing above the model height removed.
The file holds x, y, r of every disc (``SpherePack.save``); ``<out>.json`` the statistics.
"""
import json
import math
import os
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

from yade import *  # noqa: E402,F401,F403
from yade import pack, utils  # noqa: E402

import dem2d  # noqa: E402
from gesc.calibration import with_micro_parameters  # noqa: E402
from gesc.config import area_fraction, load_config, packing_inputs  # noqa: E402
from gesc.units import MM  # noqa: E402

SHRINK = 0.6          # cloud radii relative to the gradation
GROWTH_STAGES = 20
STEPS_PER_STAGE = 300
SETTLE_CHUNK = 1000
SETTLE_MAX_CHUNKS = 40
UNBALANCED_LIMIT = 0.02


def parse(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="packing.py")
    ap.add_argument("--config", default=None)
    ap.add_argument("--scale", default=None)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--materials", default=None,
                    help="directory of the material calibration (default: results/<scale>/materials); its"
                         " sand.json gives the contact law when calibration.micro_parameters is 'calibrated'")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a config key for this run (dotted key, YAML value; validated like the file),"
                         " e.g. --set packing.deposit=frictional")
    return ap.parse_args(argv)


def radius_multiplier(cfg):
    """The factor on every radius of the gradation that makes the sand's discs cover
    ``packing.expansion_area_fraction`` of the model box (1 for the other deposits, and for the
    radius expansion without a stated fraction: the count's own): PFC2D's radius expansion to a
    stated porosity n = 1 - area fraction, at the config's count."""
    p = cfg["packing"]
    if p.get("deposit") != "radius_expansion" or p.get("expansion_area_fraction") is None:
        return 1.0
    return math.sqrt(p["expansion_area_fraction"] / area_fraction(cfg))


def build_packing(cfg, seed):
    m, p, sand = cfg["model"], cfg["packing"], cfg["materials"]["sand"]
    W, H, t = m["width_mm"] * MM, m["height_mm"] * MM, m["out_of_plane_thickness_mm"] * MM
    scale = radius_multiplier(cfg)
    rmin, rmax = scale * p["sand_radius_min_mm"] * MM, scale * p["sand_radius_max_mm"] * MM
    n = p["particle_count"]
    expansion = p.get("deposit") == "radius_expansion"
    O.reset()
    sand_id = dem2d.make_frict_material("sand", sand["density_kg_m3"], 0.0)
    wall_id = dem2d.make_frict_material("wall", sand["density_kg_m3"], 0.0)
    sp = pack.SpherePack()
    placed = sp.makeCloud((0, 0, 0), (W, H, 0), rMean=SHRINK * 0.5 * (rmin + rmax),
                          rRelFuzz=(rmax - rmin) / (rmax + rmin), num=n, seed=seed)
    if placed != n:
        raise SystemExit("packing: makeCloud placed %d of %d discs; reduce packing.particle_count" % (placed, n))
    ids = sp.toSimulation(material=sand_id)
    for i in ids:
        b = O.bodies[i]
        b.state.blockedDOFs = dem2d.BLOCKED_2D
        dem2d.set_disc_mass(b, sand["density_kg_m3"], t)
    thick = 10 * rmax
    half_z = 2 * rmax
    walls = {
        "bottom": dem2d.make_box((W / 2, -thick / 2, 0), (W / 2 + thick, thick / 2, half_z), wall_id),
        "left": dem2d.make_box((-thick / 2, H, 0), (thick / 2, H + thick, half_z), wall_id),
        "right": dem2d.make_box((W + thick / 2, H, 0), (thick / 2, H + thick, half_z), wall_id),
        "top": dem2d.make_box((W / 2, H + thick / 2, 0), (W / 2 + thick, thick / 2, half_z), wall_id),
    }
    kn = sand["contact_normal_stiffness_N_per_m"]
    ks = kn * sand["contact_stiffness_ratio"]
    kn_mm, ks_mm = dem2d.stiffness_matchmakers([], kn, ks)
    O.engines = dem2d.engines(kn_mm, ks_mm, damping=0.7, gravity=0.0, timestep_safety=0.8)
    O.dt = 1e-7
    if expansion:
        # the radius expansion is frictional from the start: PFC2D's generation of a sand at a porosity
        O.materials[sand_id].frictionAngle = math.radians(sand["contact_friction_deg"])
        dem2d.log("packing: radius expansion with friction %.1f deg to an area fraction of %.3f (radii x %.4f)"
                  % (sand["contact_friction_deg"], scale ** 2 * area_fraction(cfg), scale))
    grow = (1.0 / SHRINK) ** (1.0 / GROWTH_STAGES)
    t0 = time.time()
    for _stage in range(GROWTH_STAGES):
        utils.growParticles(grow, updateMass=False, dynamicOnly=True)
        for i in ids:
            dem2d.set_disc_mass(O.bodies[i], sand["density_kg_m3"], t)
        O.run(STEPS_PER_STAGE, True)
    dem2d.log("packing: grown to full size in %.1f s" % (time.time() - t0))
    newton = O.engines[-1]
    newton.gravity = (0, -m["gravity_m_per_s2"], 0)
    levelled = p.get("surface", "free") == "levelled"
    if levelled:
        lid = O.bodies[walls["top"]]
        lid.state.blockedDOFs = "xzXYZ"
        lid.dynamic = True
        # the lid's weight is the levelling pressure over the box's top (force per thickness t)
        lid.state.mass = p["levelling_pressure_kPa"] * 1e3 * W * t / m["gravity_m_per_s2"]
    else:
        O.bodies.erase(walls["top"])
    if p.get("deposit", "frictional") == "frictionless_first":
        # the deposit settles under gravity frictionless first, as the biaxial samples are compacted
        # frictionless: a denser, better connected network, then friction holds it
        for chunk in range(SETTLE_MAX_CHUNKS):
            O.run(SETTLE_CHUNK, True)
            if utils.unbalancedForce() < UNBALANCED_LIMIT and chunk >= 2:
                break
        dem2d.log("packing: settled frictionless, unbalanced force %.4f after %d steps"
                  % (utils.unbalancedForce(), O.iter))
    O.materials[sand_id].frictionAngle = math.radians(sand["contact_friction_deg"])
    for inter in O.interactions:
        inter.phys.tangensOfFrictionAngle = math.tan(math.radians(sand["contact_friction_deg"]))
    unbalanced = None
    for chunk in range(SETTLE_MAX_CHUNKS):
        O.run(SETTLE_CHUNK, True)
        unbalanced = utils.unbalancedForce()
        if unbalanced < UNBALANCED_LIMIT and chunk >= 2:
            break
    dem2d.log("packing: settled, unbalanced force %.4f after %d steps" % (unbalanced, O.iter))
    if levelled:
        surface = O.bodies[walls["top"]].state.pos[1] - thick / 2
        O.bodies.erase(walls["top"])
        for chunk in range(SETTLE_MAX_CHUNKS):
            O.run(SETTLE_CHUNK, True)
            unbalanced = utils.unbalancedForce()
            if unbalanced < UNBALANCED_LIMIT and chunk >= 1:
                break
        dem2d.log("packing: lid at %.2f mm removed, settled again, unbalanced force %.4f after %d steps"
                  % (surface / MM, unbalanced, O.iter))
    # grains standing above the model height are not part of the model
    for i in ids:
        b = O.bodies[i]
        if b.state.pos[1] + b.shape.radius > H:
            O.bodies.erase(i)
    out = pack.SpherePack()
    out.fromSimulation()
    area = sum(math.pi * r * r for _, r in out)
    stats = {
        "contact_law": {"kn_N_per_m": kn, "ks_ratio": sand["contact_stiffness_ratio"],
                        "friction_deg": sand["contact_friction_deg"]},
        "seed": seed, "scale": cfg["scale"], "particles_requested": n, "particles": len(out),
        "area_fraction": area / (W * H), "unbalanced_force": unbalanced, "steps": O.iter,
        "deposit": p.get("deposit", "frictional"), "radius_multiplier": scale,
        "wall_time_s": time.time() - t0, "threads": O.numThreads,
        "mean_coordination": 2.0 * sum(1 for i in O.interactions if i.isReal and O.bodies[i.id1].shape.__class__.__name__ == "Sphere" and O.bodies[i.id2].shape.__class__.__name__ == "Sphere") / max(1, len(out)),
    }
    return out, stats


def main(argv):
    args = parse(argv)
    cfg = packing_inputs(load_config(args.config, args.scale, settings=args.set))   # nothing else may matter
    cfg, source = with_micro_parameters(cfg, args.materials or os.path.join(REPO, "results", cfg["scale"], "materials"),
                                        ("sand",))
    sand = cfg["materials"]["sand"]
    dem2d.log("packing: the sand's contact law (%s): kn %.4g N/m, ks/kn %.3f, friction %.1f deg"
              % (source["sand"]["file"] if isinstance(source["sand"], dict) else "config",
                 sand["contact_normal_stiffness_N_per_m"], sand["contact_stiffness_ratio"], sand["contact_friction_deg"]))
    if O.numThreads != 1:
        dem2d.log("packing: running on %d threads; only one thread gives bit-identical packings" % O.numThreads)
    sp, stats = build_packing(cfg, args.seed)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    sp.save(tmp)
    with open(args.out + ".json.tmp", "w") as fh:
        json.dump(stats, fh, indent=1, sort_keys=True)
    os.replace(args.out + ".json.tmp", args.out + ".json")
    os.replace(tmp, args.out)
    dem2d.log("packing: %d discs, area fraction %.3f, %.1f s" % (stats["particles"], stats["area_fraction"],
                                                                  stats["wall_time_s"]))


main(sys.argv[1:])
