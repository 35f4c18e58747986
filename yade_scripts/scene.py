"""The scene of one case: materials, the sand packing loaded, the columns built in, the ground
equilibrated, the plate placed and its zero-load drift checked (paper §2.1).
"""
import json
import math
import time

from yade import *  # noqa: F401,F403
from yade import pack, utils

import column as col
import column_builds as cb
import dem2d
from column_builds import encasement_ids, mass_scaled_groups
from gesc.config import SWAPPED_BUILDS
from gesc.units import MM


BUILD_DAMPING = 0.9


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
        # the side walls: the sand's friction, or model.side_wall_friction_deg (0: a unit cell's smooth walls)
        "side_wall": dem2d.make_frict_material("side_wall", m["sand"]["density_kg_m3"], cfg["model"].get(
            "side_wall_friction_deg", m["sand"]["contact_friction_deg"])),
        "plate": dem2d.make_frict_material("plate", m["sand"]["density_kg_m3"], m["sand"]["contact_friction_deg"]),
    }
    ids["encasement"], bond_kn = col.encasement_material(cfg)
    kn_s = m["sand"]["contact_normal_stiffness_N_per_m"]
    kn_a = m["aggregate"]["contact_normal_stiffness_N_per_m"]
    ks_s, ks_a = kn_s * m["sand"]["contact_stiffness_ratio"], kn_a * m["aggregate"]["contact_stiffness_ratio"]
    pairs = [
        (ids["wall"], ids["aggregate"], kn_a, ks_a),
        (ids["side_wall"], ids["aggregate"], kn_a, ks_a),
        (ids["plate"], ids["aggregate"], kn_a, ks_a),
    ]
    return ids, dem2d.stiffness_matchmakers(pairs, kn_s, ks_s), bond_kn


def build(cfg, case_name, packing_file, seed):
    """Build and equilibrate the scene of one case; returns a :class:`Scene`."""
    t_start = time.time()
    m, d = cfg["model"], cfg["dem"]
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
    dem2d.make_box((-thick / 2, H, 0), (thick / 2, H + thick, half_z), mat["side_wall"])
    dem2d.make_box((W + thick / 2, H, 0), (thick / 2, H + thick, half_z), mat["side_wall"])

    # the columns, by columns.build (column_builds.BUILDS)
    built = cb.build_columns(cfg, cfg["cases"][case_name], sand, mat, seed, t, t_start)
    sand, aggregate, chains, pairs, agg_mat = built.sand, built.aggregate, built.chains, built.pairs, built.agg_mat
    xs, radius, membrane_gaps, ties = built.xs, built.radius, built.membrane_gaps, built.ties
    sand = [i for i in sand if O.bodies[i] is not None]
    # columns.consolidation: frictionless: a swapped column (material_swap, encased_membrane) first
    # settles frictionless under its own contact law, as the calibration samples are compacted
    consolidate = bool(aggregate) and cfg["columns"].get("consolidation", "none") == "frictionless" and \
        cfg["columns"]["build"] in SWAPPED_BUILDS
    if consolidate:
        set_aggregate_friction(aggregate, 0.0, agg_mat)
        # columns.installation_expansion: the column compacted as it is installed (column.expand_column)
        grown = col.expand_column(aggregate, cfg["columns"].get("installation_expansion", 0.0),
                                  mats["aggregate"]["density_kg_m3"], t, d["aggregate_mass_scale"],
                                  m["gravity_m_per_s2"], springs=pairs)
        if grown:
            cb.stage("column expanded", t_start)
    # the aggregate first settles into the bag frictionless (dense), then gets its friction
    settle(d["settle_steps"], d["settle_unbalanced_force"], max_factor=d["settle_max_factor"])
    if (aggregate and chains and cfg["columns"]["build"] == "encased") or consolidate:
        cb.stage("settled, no friction", t_start)
        set_aggregate_friction(aggregate, math.radians(mats["aggregate"]["contact_friction_deg"]), agg_mat)
        settle(d["settle_steps"], d["settle_unbalanced_force"], max_factor=d["settle_max_factor"])
    cb.stage("settled", t_start)

    # the rigid plate on the surface, free only vertically: on the highest disc under it, of any kind
    # (a column that reaches the surface, as in Balaam & Booker's cell, has its aggregate and chain there)
    xm = W / 2
    ground = sand + list(aggregate) + [i for _, _, ids in chains for i in ids]
    top = max(O.bodies[i].state.pos[1] + O.bodies[i].shape.radius for i in ground
              if O.bodies[i] is not None and abs(O.bodies[i].state.pos[0] - xm) < D / 2)
    plate = O.bodies.append(utils.box(center=(xm, top + tp / 2, 0), extents=(D / 2, tp / 2, half_z), fixed=False,
                                      material=mat["plate"], wire=True))
    pb = O.bodies[plate]
    pb.state.blockedDOFs = "xzXYZ"
    pb.state.mass = cfg["plate"]["mass_kg"]
    settle(max(200, d["settle_steps"] // 2), d["settle_unbalanced_force"], max_factor=d["settle_max_factor"])
    cb.stage("plate placed", t_start)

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
                 aggregate=aggregate, chains=chains, pairs=pairs, membrane_gaps=membrane_gaps, hoop_ties=ties, column_x=xs,
                 column_radius=radius, plate_x=xm,
                 y_ref=pb.state.pos[1], dt=dt,
                 zero_load_drift_mm=drift / MM, drift_window_steps=window, drift_ok=abs(drift) < limit,
                 build_wall_s=time.time() - t_start, build_steps=O.iter, bond_kn=bond_kn, cycle=0,
                 load_start_iter=None, load_start_time=None, loading_wall_s=0.0, resumed_from=[])


def set_aggregate_friction(aggregate, phi, mat_id):
    """Give the aggregate its friction angle, for new contacts and for the existing ones."""
    O.materials[mat_id].frictionAngle = phi
    agg = set(aggregate)
    for inter in O.interactions:
        if inter.isReal and (inter.id1 in agg or inter.id2 in agg):
            other = inter.id2 if inter.id1 in agg else inter.id1
            phi_o = O.bodies[other].material.frictionAngle
            inter.phys.tangensOfFrictionAngle = math.tan(min(phi, phi_o))


def has_membrane(scene):
    """Whether the scene's encasement is a membrane of springs through ground discs (encased_membrane),
    as its build settings say."""
    return scene.build_settings["columns"]["build"] == "encased_membrane"


def encasement_bodies(scene):
    """Ids of the discs that are encasement material: the chain's discs, or none where the encasement
    is a membrane of springs through ground discs that keep their own material (encased_membrane)."""
    return [] if has_membrane(scene) else encasement_ids(scene.chains)


def particle_counts(scene):
    """{sand, aggregate, encasement} disc counts of a scene, each disc once; with a membrane
    (encased_membrane) also ``membrane_path``: the ground discs its springs link, counted in sand
    or aggregate."""
    counts = {"sand": len(scene.sand), "aggregate": len(scene.aggregate), "encasement": len(encasement_bodies(scene))}
    if has_membrane(scene):
        counts["membrane_path"] = len(encasement_ids(scene.chains))
        counts["membrane_gaps"] = getattr(scene, "membrane_gaps", 0)
    return counts


def hoop_tie_pairs(scene):
    """The hoop ties across the columns (``columns.hoop: ties``), a subset of the membrane's spring
    pairs; none for a scene built without them (or before 2026-12-23)."""
    return [tuple(p) for p in getattr(scene, "hoop_ties", [])]


def membrane_pairs(scene):
    """The membrane's spring pairs (encased_membrane), else none."""
    return [tuple(p) for p in scene.pairs] if has_membrane(scene) else []


def restore_weight_compensation(cfg, scene):
    """Permanent forces are not part of a checkpoint: set them again after loading one."""
    g = cfg["model"]["gravity_m_per_s2"]
    for ids, factor in mass_scaled_groups(cfg, encasement_bodies(scene), scene.aggregate):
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


def reference_radius(cfg):
    """Footprint radius for the control case's stresses: the largest column of the study."""
    radii = [c["column_radius_mm"] for c in cfg["cases"].values() if c["column_radius_mm"] is not None]
    return max(radii) * MM if radii else 0.0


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


def set_cycle_damping(cfg):
    """The local damping of the load cycles (``dem.local_damping``) on the NewtonIntegrator.

    The build equilibrates at BUILD_DAMPING and a saved scene keeps the damping it was saved with,
    so every scene loaded from a file (a build, a checkpoint) is given the config's damping again:
    a run from a build made under another damping loads at the damping it was asked for.
    """
    O.engines[-1].damping = cfg["dem"]["local_damping"]
