"""Plane (2D-constrained) DEM building blocks for Debian's YADE 2023.02a.

Spheres with centres at z = 0 and ``blockedDOFs='zXY'`` move in x, y and spin about z. YADE's
masses are 3D: for a plane model of out-of-plane thickness t every disc gets
m = rho pi r^2 t and the inertia of a disc, 1/2 m r^2 (about z), so that self-weight, plate
load and time step are in proportion.

Contacts between discs (sand, aggregate, encasement chain) are linear springs with Coulomb
friction and rolling resistance (``CohFrictMat`` / ``Law2_ScGeom6D_CohFrictPhys_CohesionMoment``
with ``always_use_moment_law``; see :func:`make_granular_material`); only the chain's bonds are
cohesive. Discs that roll freely, as under the plain linear law, let the ground under a held
plate load creep without end (README, 'Rolling resistance'). The contacts of discs with the
rigid boxes (walls, plate, platens: ``FrictMat``) use the linear law
(``Law2_ScGeom_FrictPhys_CundallStrack``) with stiffnesses set per pair of materials by
``MatchMaker``, and no rolling resistance.
"""
import math
import sys

from yade import *  # noqa: F401,F403  (O, engines, materials, utils)
from yade import utils
from yade.minieigenHP import Vector3

from gesc.units import MM

BLOCKED_2D = "zXY"


def set_disc_mass(body, density, thickness):
    """Mass and inertia of a disc of the body's radius and out-of-plane ``thickness`` (SI)."""
    r = body.shape.radius
    m = density * math.pi * r * r * thickness
    body.state.mass = m
    inertia = 0.5 * m * r * r
    body.state.inertia = Vector3(inertia, inertia, inertia)


def scale_inertia(body, factor, gravity):
    """Scale a disc's mass and inertia by ``factor`` but keep its weight.

    Quasi-static runs may slow the small, stiff particles that set the time step: their inertia
    is multiplied, and a permanent upward force (factor - 1) m g takes back the extra weight, so
    that self-weight stays physical. Must be applied again after a checkpoint is loaded.
    """
    if factor == 1.0:
        return
    m0 = body.state.mass
    body.state.mass = m0 * factor
    body.state.inertia = body.state.inertia * factor
    compensate_weight(body, m0, factor, gravity)


def compensate_weight(body, physical_mass, factor, gravity):
    """The permanent upward force (factor - 1) m g that keeps a scaled disc's weight physical."""
    if factor != 1.0:
        O.forces.setPermF(body.id, Vector3(0, (factor - 1.0) * physical_mass * gravity, 0))


def make_frict_material(label, density, friction_deg, young=1.0e7, poisson=0.5):
    """A FrictMat; young/poisson only matter where no MatchMaker value is set."""
    mat = FrictMat(label=label, density=density, frictionAngle=math.radians(friction_deg),
                   young=young, poisson=poisson)
    return O.materials.append(mat)


def mean_radius_stiffness(kn, reference_radius):
    """The YADE "young" of a disc material whose contact at the reference radius has stiffness kn.

    ``Ip2_CohFrictMat_CohFrictMat_CohFrictPhys`` gives a contact of discs of radii R1, R2 the normal
    stiffness k_n = 2 E R1 R2 / (R1 + R2) (N/m), E R for equal discs: E = kn / R_ref makes a contact of
    two discs of the gradation's mean radius R_ref as stiff as the configured (calibrated) kn, the
    contacts of smaller discs softer, of larger ones stiffer (by at most the gradation's
    r_max / r_min). Between two materials the stiffnesses combine in series (harmonic mean).
    """
    return kn / reference_radius


def make_granular_material(label, density, friction_deg, kn, ks_ratio, reference_radius, rolling_friction,
                           rolling_stiffness_factor):
    """A non-cohesive disc material: linear contact, Coulomb friction, rolling resistance (SI).

    Normal stiffness k_n = 2 E R1 R2 / (R1 + R2) with E from :func:`mean_radius_stiffness`; shear
    k_s = ``ks_ratio`` k_n (YADE's ``poisson`` of a CohFrictMat is ks/kn); rolling: an elastic
    moment of stiffness k_r = alpha k_s R1 R2 (N m/rad) up to the plastic limit
    M_max = eta min(R1, R2) F_n (``etaRoll``); eta = 0 lets the discs roll freely. Between two
    materials YADE takes the harmonic mean of alpha and the smaller eta R.
    """
    mat = CohFrictMat(label=label, density=density, frictionAngle=math.radians(friction_deg),
                      young=mean_radius_stiffness(kn, reference_radius), poisson=ks_ratio, isCohesive=False,
                      momentRotationLaw=True, etaRoll=rolling_friction, alphaKr=rolling_stiffness_factor,
                      alphaKtw=0.0)
    return O.materials.append(mat)


def gradation(cfg, material):
    """(r_min, r_max) of the sand's or the aggregate's discs at the config's scale (m)."""
    p = cfg["packing"]
    key = "sand" if material == "sand" else "aggregate"
    return p["%s_radius_min_mm" % key] * MM, p["%s_radius_max_mm" % key] * MM


def gradation_mean_radius(cfg, material):
    """The reference radius R_mean of :func:`mean_radius_stiffness`: the mean of the gradation (m)."""
    rmin, rmax = gradation(cfg, material)
    return 0.5 * (rmin + rmax)


def granular_material(cfg, material, friction_deg=None):
    """The sand's or the aggregate's disc material (:func:`make_granular_material`) from the config.

    ``friction_deg`` overrides the contact friction (the aggregate is grown in frictionless).
    """
    m = cfg["materials"][material]
    return make_granular_material(
        material, m["density_kg_m3"], m["contact_friction_deg"] if friction_deg is None else friction_deg,
        m["contact_normal_stiffness_N_per_m"], m["contact_stiffness_ratio"], gradation_mean_radius(cfg, material),
        m["rolling_friction"], m["rolling_stiffness_factor"])


def granular_contact_stiffness(phys, r1, r2, mat):
    """Set an existing contact of two discs of material ``mat`` as the Ip2 would create it now.

    For the calibration, which changes the material between tests: k_n = 2 E R1 R2 / (R1 + R2),
    k_s = (ks/kn) k_n, k_r = alpha k_s R1 R2, cap eta min(R1, R2), all read from the material.
    """
    phys.kn = 2.0 * mat.young * r1 * r2 / (r1 + r2)
    phys.ks = mat.poisson * phys.kn
    phys.kr = mat.alphaKr * phys.ks * r1 * r2
    phys.maxRollPl = mat.etaRoll * min(r1, r2)


def make_box(center, half_size, mat_id, fixed=True):
    return O.bodies.append(utils.box(center=center, extents=half_size, fixed=fixed, material=mat_id, wire=True))


def stiffness_matchmakers(pairs, default_kn, default_ks):
    """MatchMaker kn and ks keyed by material ids: pairs is [(id1, id2, kn, ks), ...]."""
    kn = MatchMaker(matches=[(a, b, k) for a, b, k, _ in pairs], algo="val", val=default_kn)
    ks = MatchMaker(matches=[(a, b, s) for a, b, _, s in pairs], algo="val", val=default_ks)
    return kn, ks


def engines(kn, ks, damping, gravity, timestep_safety, verlet=-0.5, target_interval=100):
    """The engine list of every run: collider, contact loop, time stepper, integrator.

    The cohesive-frictional law serves every disc-disc contact (bonded or not) and computes the
    rolling moment of the unbonded ones too (``always_use_moment_law``). The collider starts with
    YADE's defaults for the build (grains move a lot);
    :func:`tune_collider_for_loading` switches it for the cycles. ScGeom6D without rotation
    updates is enough for the incremental cohesive law with no twist.
    """
    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=verlet, targetInterv=target_interval,
                              label="collider"),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom6D(updateRotations=False), Ig2_Box_Sphere_ScGeom6D()],
            [Ip2_FrictMat_FrictMat_FrictPhys(kn=kn, ks=ks, label="ip2frict"),
             Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False, setCohesionOnNewContacts=False,
                                                      label="ip2coh")],
            [Law2_ScGeom_FrictPhys_CundallStrack(),
             Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True, always_use_moment_law=True,
                                                       label="law2coh")],
            label="interactionLoop"),
        GlobalStiffnessTimeStepper(active=True, timeStepUpdateInterval=1, timestepSafetyCoefficient=timestep_safety,
                                   defaultDt=1e-6, label="timestepper"),
        # (loading.install_load puts the plate's force engine here, before the integrator)
        NewtonIntegrator(damping=damping, gravity=(0, -gravity, 0), label="newton"),
    ]


def tune_collider_for_loading(verlet=-0.1):
    """Collider settings for the cyclic phase, once the scene is built and dense.

    With the default ``targetInterv=100`` a few creeping grains trigger a full collider run
    every few steps; ``targetInterv=0`` with a small sweep margin (a fraction of the smallest
    radius) runs it far less often (see the benchmark in the README).
    """
    c = O.engines[[e.label for e in O.engines].index("collider")]
    c.targetInterv = 0
    c.verletDist = verlet
    c.doSort = True


def refresh_contacts():
    """Make the collider recompute every bound at the next step.

    The collider reruns when a body has moved past its bound's sweep margin; a radius
    changed in place (particle growth) is not motion, so its new contacts would be missed
    without a forced run.
    """
    O.engines[[e.label for e in O.engines].index("collider")].doSort = True


def renew_contacts(ids):
    """Erase the contacts of the given discs so that the next step creates them anew (Ip2 at the
    current radii) after their radii changed in place; the collider is told to rerun."""
    ids = set(ids)
    gone = [(i.id1, i.id2) for i in O.interactions if i.id1 in ids or i.id2 in ids]
    for a, b in gone:
        O.interactions.erase(a, b)
    refresh_contacts()
    return len(gone)


def freeze_timestep(steps=60):
    """Let the time stepper adapt for ``steps`` steps (it raises dt by ~5 % per update), then freeze."""
    O.engines[[e.label for e in O.engines].index("timestepper")].active = True
    O.run(steps, True)
    O.engines[[e.label for e in O.engines].index("timestepper")].active = False
    return O.dt


def log(msg):
    """Progress goes to stderr (stdout carries YADE's banner); Snakemake's log collects both."""
    sys.stderr.write(msg.rstrip() + "\n")
    sys.stderr.flush()


def packing_state():
    """(mean coordination of the discs, largest overlap / radius, largest disc speed m/s)."""
    n_disc = 0
    vmax = 0.0
    for b in O.bodies:
        if b.shape.__class__.__name__ == "Sphere":
            n_disc += 1
            vmax = max(vmax, b.state.vel.norm())
    contacts, worst = 0, 0.0
    for i in O.interactions:
        if not i.isReal:
            continue
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        if b1.shape.__class__.__name__ != "Sphere" or b2.shape.__class__.__name__ != "Sphere":
            continue
        contacts += 1
        worst = max(worst, i.geom.penetrationDepth / min(b1.shape.radius, b2.shape.radius))
    return 2.0 * contacts / max(1, n_disc), worst, vmax
