"""run.json of a loading run: what was run and how, its cost, and checks of the contact law.
"""

import yade
from yade import *  # noqa: F401,F403

import column as col
import recorders as rec
from gesc.units import MM
from loading import settlement_mm, staged
from scene import particle_counts


# run.json's layout: 1 before 2026-12-17 (no steps_per_cycle_source), 2 with it, 3 with format_version
RUN_FORMAT_VERSION = 3


def run_report(cfg, scene, steps, n_cycles, seed, bare, steps_source, micro_source):
    """run.json of a finished loading run: what was run, how, what it cost, and checks of the contact law."""
    broken, tension = rec.bond_state(scene.pairs)
    loading_steps = O.iter - scene.load_start_iter
    counts = particle_counts(scene)
    report = {
        "format_version": RUN_FORMAT_VERSION,
        "complete": True, "case": scene.case, "scale": cfg["scale"], "seed": seed, "cycles": n_cycles,
        "particles": dict(counts, total=counts["sand"] + counts["aggregate"] + counts["encasement"]),
        "bonds": len(scene.pairs), "broken_bonds": broken, "max_bond_tension_N": tension,
        "columns": len(scene.column_x), "cohesive_interactions": _cohesive_interactions(),
        "rolling_resistance": _rolling_resistance(cfg),
        "bond_strength_N": col.bond_strengths(cfg)[0], "bond_kn_N_per_m": scene.bond_kn,
        "interactions": len([i for i in O.interactions if i.isReal]),
        "dt_s": O.dt, "local_damping": O.engines[-1].damping, "steps": O.iter, "loading_steps": loading_steps,
        "loading_protocol": cfg["dem"]["loading_protocol"],
        # staged: the steps per cycle are the levels' own (stages.csv); this is their mean
        "steps_per_cycle": int(round(loading_steps / n_cycles)) if staged(cfg) else steps,
        "steps_per_cycle_source": "staged levels (stages.csv)" if staged(cfg) else steps_source,
        "cycle_model_time_s": None if staged(cfg) else steps * O.dt,
        "staged_loading": dict(cfg["dem"]["staged_loading"],
                               levels_not_at_rest=getattr(scene, "levels_not_at_rest", 0)) if staged(cfg) else None,
        "build_wall_s": scene.build_wall_s, "loading_wall_s": scene.loading_wall_s,
        "steps_per_s": loading_steps / max(scene.loading_wall_s, 1e-9),
        "seconds_per_cycle": scene.loading_wall_s / max(1, n_cycles),
        "zero_load_drift_mm": scene.zero_load_drift_mm, "zero_load_drift_ok": scene.drift_ok,
        "threads": O.numThreads, "yade_version": yade.config.version, "bare": bare,
        "micro_parameters": {mat: {"kn_N_per_m": cfg["materials"][mat]["contact_normal_stiffness_N_per_m"],
                                   "ks_ratio": cfg["materials"][mat]["contact_stiffness_ratio"],
                                   "friction_deg": cfg["materials"][mat]["contact_friction_deg"],
                                   "source": micro_source.get(mat, "not used")} for mat in ("sand", "aggregate")},
        "resumed_from_cycles": scene.resumed_from, "final_settlement_mm": settlement_mm(scene),
        "plate_y_mm": O.bodies[scene.plate].state.pos[1] / MM,
        "max_particle_excursion_mm": _max_excursion(cfg),
    }
    return report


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
