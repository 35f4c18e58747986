"""The biaxial sample of one material and its tests (paper §2.2): the sample grown in a box of four
frictionless, stress-controlled platens, isotropic consolidation, shearing at a constant inertial
number, the records. The calibration that drives it is yade_scripts/biaxial.py."""
import math
import time

from yade import *  # noqa: F401,F403
from yade import pack, utils
from yade.minieigenHP import Vector3

import dem2d
from gesc import biaxial as bx
from gesc import packing_state
from gesc.units import KPA, MM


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

TEST_COLUMNS = ["confining_kPa", "axial_strain", "lateral_strain", "volumetric_strain", "axial_stress_kPa",
                "lateral_stress_kPa", "deviator_kPa", "platen_imbalance", "inertial_number"]


# ----------------------------------------------------------------------------- sample
class Sample:
    """Platen ids and the sample's reference size, kept in Python."""

    def __init__(self, cfg, material, area_fraction=0.86):
        c = cfg["calibration"]
        self.t = cfg["model"]["out_of_plane_thickness_mm"] * MM
        self.density = cfg["materials"][material]["density_kg_m3"]
        self.rmin, self.rmax = dem2d.gradation(cfg, material)
        self.r_ref = dem2d.gradation_mean_radius(cfg, material)
        self.n = int(c["sample_particles"])
        self.aspect = float(c["sample_aspect_ratio"])
        mean_r2 = (self.rmax ** 3 - self.rmin ** 3) / (3 * (self.rmax - self.rmin)) if self.rmax > self.rmin \
            else self.rmin ** 2
        # 86 % (the default): beyond jamming, the growth compacts it; else the stated fraction
        area = self.n * math.pi * mean_r2 / area_fraction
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


def build_sample(cfg, material, seed, preparation=None):
    """Cloud, growth, isotropic compaction; returns the Sample (state saved).

    ``preparation`` (:func:`sample_preparation`): the area fraction of the box the growth fills,
    and the contact friction of the growth and of the compaction (degrees); default: the densest
    state, grown to 86 % and compacted frictionless."""
    prep = preparation or {"area_fraction": 0.86, "growth_friction_deg": 0.0, "compaction_friction_deg": 0.0}
    s = Sample(cfg, material, prep["area_fraction"])
    s.preparation = dict(prep)
    O.reset()
    m = cfg["materials"][material]
    mat = dem2d.granular_material(cfg, material, friction_deg=prep["growth_friction_deg"])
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
    if prep["compaction_friction_deg"] != prep["growth_friction_deg"]:
        set_friction(s, prep["compaction_friction_deg"])
    consolidate(s, 0.5 * sigma_lo)
    s.area_fraction = sum(math.pi * O.bodies[i].shape.radius ** 2 for i in ids) / (s.width() * s.height())
    return s


def sample_preparation(cfg, material, start_friction_deg):
    """How a material's samples are made (``calibration.sample_preparation``): the area fraction
    the growth fills and the friction of the growth and of the compaction. ``frictionless`` (and
    the aggregate always): 0.86, 0, 0. ``as_the_ground`` makes the sand's the way
    ``packing.deposit`` makes the ground, with the search's start friction: ``frictional``
    compacts with friction; ``radius_expansion`` grows and compacts with friction to the
    deposit's stated fraction (``packing.expansion_area_fraction``, else the count's own)."""
    from gesc.config import area_fraction
    dense = {"area_fraction": 0.86, "growth_friction_deg": 0.0, "compaction_friction_deg": 0.0}
    if material != "sand" or cfg["calibration"].get("sample_preparation", "frictionless") == "frictionless":
        return dense
    deposit = cfg["packing"].get("deposit", "frictionless_first")
    if deposit == "frictional":
        return dict(dense, compaction_friction_deg=start_friction_deg)
    if deposit == "radius_expansion":
        fraction = cfg["packing"].get("expansion_area_fraction") or area_fraction(cfg)
        return {"area_fraction": fraction, "growth_friction_deg": start_friction_deg,
                "compaction_friction_deg": start_friction_deg}
    return dense


def set_friction(s, friction_deg):
    """The contact friction of the sample's material and of its existing disc-disc contacts (degrees;
    the platens stay frictionless)."""
    O.materials[s.mat].frictionAngle = math.radians(friction_deg)
    tan_phi = math.tan(math.radians(friction_deg))
    for i in O.interactions:
        if i.isReal and "Box" not in (O.bodies[i.id1].shape.__class__.__name__, O.bodies[i.id2].shape.__class__.__name__):
            i.phys.tangensOfFrictionAngle = tan_phi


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


def hold(s, goals, what, chunk=2000, creep_fraction=None):
    """The platens of ``goals`` ({wall: Pa}) stress-controlled, the others fixed, until every goal
    holds within STRESS_TOLERANCE, the unbalanced force ratio is below CONSOLIDATION_UNBALANCED and,
    with ``creep_fraction``, the last ``chunk`` steps changed the sample's height and width by at most
    that fraction of their change since the start; the steps taken. ``what`` names it in the error.

    (Each ``O.run`` call costs about 40 ms of overhead in this YADE: run in chunks of thousands.)
    """
    BOUNDARY.set(goals)
    start = last = (s.height(), s.width())
    done = 0
    while done < CONSOLIDATION_MAX_STEPS:
        O.run(chunk, True)
        done += chunk
        s_ax, s_lat, _ = s.stresses()
        held = all(abs((s_ax if AXIS[w] == 1 else s_lat) - g) < STRESS_TOLERANCE * g for w, g in goals.items())
        size = (s.height(), s.width())
        resting = creep_fraction is None or all(
            abs(now - before) <= creep_fraction * max(abs(now - first), 1e-12)
            for now, before, first in zip(size, last, start, strict=True))
        last = size
        if held and resting and utils.unbalancedForce() < CONSOLIDATION_UNBALANCED:
            return done
    raise SystemExit("biaxial: %s did not come to rest in %d steps (axial %.3f, lateral %.3f kPa, unbalanced %.3g)"
                     % (what, done, s_ax / KPA, s_lat / KPA, utils.unbalancedForce()))


def consolidate(s, sigma, chunk=2000):
    """All four platens stress-controlled at ``sigma`` until it holds and the sample is at rest (:func:`hold`)."""
    done = hold(s, {w: sigma for w in s.walls}, "consolidation to %.1f kPa" % (sigma / KPA), chunk)
    dem2d.log("biaxial: consolidated to %.2f kPa in %d steps" % (sigma / KPA, done))
    return done


def consolidated_state(s):
    """The sample after consolidation, measured as the ground is (gesc.packing_state): the area
    fraction inside the platens, the mechanical coordination and the share of rattlers."""
    index = {i: k for k, i in enumerate(s.ids)}
    a, b = [], []
    for it in O.interactions:
        if it.isReal and (it.phys.normalForce + it.phys.shearForce).norm() > 0:
            a.append(index.get(it.id1, -1))
            b.append(index.get(it.id2, -1))
    count, rattler = packing_state.mechanical_contacts(len(s.ids), a, b)
    bodies = [O.bodies[i] for i in s.ids]
    left = O.bodies[s.walls["left"]].state.pos[0] + s.half_thick
    bottom = O.bodies[s.walls["bottom"]].state.pos[1] + s.half_thick
    phi = packing_state.area_fraction([d.state.pos[0] for d in bodies], [d.state.pos[1] for d in bodies],
                                      [d.shape.radius for d in bodies],
                                      (left, left + s.width(), bottom, bottom + s.height()))
    return {"area_fraction": phi, "coordination": packing_state.coordination(count, rattler),
            "rattler_fraction": float(rattler.mean())}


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
    state = consolidated_state(s)
    dem2d.log("biaxial: consolidated at %.2f kPa: area fraction %.3f, coordination %.2f, rattlers %.1f %%" % (
        sigma3 / KPA, state["area_fraction"], state["coordination"], 100 * state["rattler_fraction"]))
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
                  "sample_width_mm": w0 / MM, "sample_height_mm": h0 / MM, "consolidated": state}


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
