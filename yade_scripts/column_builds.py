"""The column builds: how a column enters the ground, one function each, chosen by name
(``columns.build``) from :data:`BUILDS` (scene.build calls :func:`build_columns`).

A build takes the ground's sand discs as loaded from the packing and returns the :class:`Columns`
it made: the sand left, the aggregate discs, the encasement's chains ``(column, side, ids)``, the
springs or bonds ``pairs``, the columns' centres and radius, and the aggregate's material. A new
build is a new function here and a new entry in :data:`BUILDS` (and in the schema's enum).

- ``material_swap``: the sand discs in the footprint take the aggregate's contact parameters;
- ``encased_membrane`` (the default): the same, and a membrane of springs through the ground's
  discs along each column's edge (membrane.py), hoop ties optional;
- ``encased_grains``: the ground's discs along the edge become a bonded chain of the encasement's
  material (the paper's parallel bonds);
- ``encased_in_place``: a bonded chain laid in a band cleared along the edge, the sand reaching
  into the band shrunk towards its far side;
- ``encased``: sand cleared, a bonded chain of the encasement's discs, aggregate grown in.
"""
import time

from yade import *  # noqa: F401,F403

import column as col
import dem2d
import membrane as mb
from gesc.units import MM


class Columns:
    """What a build made (module docstring): sand, aggregate, chains, pairs, xs, radius,
    membrane_gaps (pairs of the membrane left without a spring: in contact), ties (hoop ties),
    agg_mat (the aggregate discs' material id)."""

    def __init__(self, sand, agg_mat, aggregate=(), chains=(), pairs=(), xs=(), radius=None, membrane_gaps=0,
                 ties=()):
        self.sand, self.agg_mat = sand, agg_mat
        self.aggregate, self.chains, self.pairs = list(aggregate), list(chains), list(pairs)
        self.xs, self.radius, self.membrane_gaps, self.ties = list(xs), radius, membrane_gaps, list(ties)


def swap_material(cfg):
    """The disc material of a material-swap column: the aggregate's micro-parameters, with its kn at
    the sand's mean radius (the swapped discs are sand-sized: dem2d.mean_radius_stiffness)."""
    m = cfg["materials"]["aggregate"]
    return dem2d.make_granular_material(
        "aggregate", m["density_kg_m3"], m["contact_friction_deg"], m["contact_normal_stiffness_N_per_m"],
        m["contact_stiffness_ratio"], dem2d.gradation_mean_radius(cfg, "sand"), m["rolling_friction"],
        m["rolling_stiffness_factor"])


def encasement_ids(chains):
    """Ids of every encasement disc, from the (column, side, ids) chains of a scene."""
    return [i for _, _, ids in chains for i in ids]


def mass_scaled_groups(cfg, encasement, aggregate):
    """[(ids, factor)]: the encasement's and the aggregate's discs with their ``dem.*_mass_scale``."""
    return [(encasement, cfg["dem"]["encasement_mass_scale"]),
            (aggregate, cfg["dem"]["aggregate_mass_scale"])]


def apply_mass_scaling(cfg, chains, aggregate):
    """Scale the inertia of the chain and the aggregate, weight kept (dem2d.scale_inertia)."""
    g = cfg["model"]["gravity_m_per_s2"]
    for ids, factor in mass_scaled_groups(cfg, encasement_ids(chains), aggregate):
        for i in ids:
            dem2d.scale_inertia(O.bodies[i], factor, g)


def stage(what, t_start):
    """Log the build's state (coordination, largest overlap and speed, time step) after a stage."""
    z, worst, vmax = dem2d.packing_state()
    dem2d.log("build: %-16s step %7d  coordination %.2f  max overlap/r %.3f  max speed %.3g m/s  dt %.3g s"
              "  (%.0f s)" % (what, O.iter, z, worst, vmax, O.dt, time.time() - t_start))


def _geometry(cfg, case):
    """(column radius m, (y_lo, y_hi) m, the columns' centres m) of a column case."""
    return case["column_radius_mm"] * MM, col.column_extent(cfg, case), col.column_centres(cfg)


def _swapped(cfg, xs, radius, y_lo, y_hi, sand, agg_mat, t):
    """The sand discs in the footprints given ``agg_mat``: (aggregate ids, the sand left)."""
    aggregate = col.swap_material(xs, radius, y_lo, y_hi, sand, agg_mat,
                                  cfg["materials"]["aggregate"]["density_kg_m3"], t)
    gone = set(aggregate)
    return aggregate, [i for i in sand if i not in gone]


def _loops(chains, xs):
    """Each column's chain discs in order (left side, bottom, right side)."""
    return [sum((ids for kk, _, ids in chains if kk == k), []) for k in range(len(xs))]


def material_swap(cfg, case, sand, mat, seed, t, t_start):
    radius, (y_lo, y_hi), xs = _geometry(cfg, case)
    agg_mat = swap_material(cfg)
    aggregate, sand = _swapped(cfg, xs, radius, y_lo, y_hi, sand, agg_mat, t)
    apply_mass_scaling(cfg, [], aggregate)
    dem2d.log("build: material-swap columns, %d sand discs given the aggregate's contact parameters"
              % len(aggregate))
    return Columns(sand, agg_mat, aggregate=aggregate, xs=xs, radius=radius)


def encased_membrane(cfg, case, sand, mat, seed, t, t_start):
    radius, (y_lo, y_hi), xs = _geometry(cfg, case)
    agg_mat = swap_material(cfg)
    aggregate, sand = _swapped(cfg, xs, radius, y_lo, y_hi, sand, agg_mat, t)
    band = 2 * dem2d.gradation_mean_radius(cfg, "sand")
    chains = []
    for k, xc in enumerate(xs):
        loop, tol = mb.grain_chain(xc, radius, y_lo, y_hi, sand + aggregate, band)
        chains += [(k, side, ids) for side, ids in loop]
        dem2d.log("build: column %d's membrane through %d of the ground's discs (gap tolerance %.2f of a radius)"
                  % (k, sum(len(ids) for _, ids in loop), tol))
    pairs, touching = mb.membrane_springs(_loops(chains, xs), cfg)
    apply_mass_scaling(cfg, [], aggregate)      # the path's discs are ground discs
    dem2d.log("build: encased membrane, %d sand discs given the aggregate's contact parameters, %d membrane"
              " springs (%d pairs left without one: in contact)" % (len(aggregate), len(pairs), touching))
    ties = []
    if cfg["columns"].get("hoop", "none") == "ties":
        # the ties are springs of the membrane from here on: in the stresses, the encasement's
        # share and the bond counts of run.json; the state dump writes them as kind tie
        ties = mb.hoop_ties(chains, radius, cfg)
        pairs += ties
        dem2d.log("build: %d hoop ties across the columns (the encasement's hoop tension in the plane)" % len(ties))
    stage("membrane linked", t_start)
    return Columns(sand, agg_mat, aggregate=aggregate, chains=chains, pairs=pairs, xs=xs, radius=radius,
                   membrane_gaps=touching, ties=ties)


def encased_grains(cfg, case, sand, mat, seed, t, t_start):
    radius, (y_lo, y_hi), xs = _geometry(cfg, case)
    mats = cfg["materials"]
    band = 2 * dem2d.gradation_mean_radius(cfg, "sand")     # narrower bands leave gaps in the contacts
    chains = []
    for k, xc in enumerate(xs):
        loop, tol = mb.grain_chain(xc, radius, y_lo, y_hi, sand, band)
        for _, ids in loop:
            for i in ids:
                O.bodies[i].material = O.materials[mat["encasement"]]
                dem2d.set_disc_mass(O.bodies[i], mats["encasement"]["density_kg_m3"], t)
        chains += [(k, side, ids) for side, ids in loop]
        dem2d.log("build: column %d's encasement: %d of the ground's discs (gap tolerance %.2f of a radius)"
                  % (k, sum(len(ids) for _, ids in loop), tol))
    in_chain = set(encasement_ids(chains))
    sand = [i for i in sand if i not in in_chain]
    aggregate, sand = _swapped(cfg, xs, radius, y_lo, y_hi, sand, swap_material(cfg), t)
    pairs = col.bond_chain(_loops(chains, xs), cfg)
    mb.set_bond_stiffness(pairs, cfg)
    apply_mass_scaling(cfg, chains, aggregate)
    stage("chain bonded", t_start)
    return Columns(sand, mat["aggregate"], aggregate=aggregate, chains=chains, pairs=pairs, xs=xs, radius=radius)


def encased_in_place(cfg, case, sand, mat, seed, t, t_start):
    radius, (y_lo, y_hi), xs = _geometry(cfg, case)
    mats, p = cfg["materials"], cfg["packing"]
    rg = p["encasement_radius_mm"] * MM
    erased = resized = 0
    chains = []
    for k, xc in enumerate(xs):
        for band in col.chain_bands(xc, radius, y_lo, y_hi, rg):
            gone, moved = col.make_way(*band, sand, 0.5 * p["sand_radius_min_mm"] * MM,
                                       mats["sand"]["density_kg_m3"], t)
            erased, resized = erased + len(gone), resized + len(moved)
            sand = [i for i in sand if O.bodies[i] is not None]
        loop = col.build_chain(xc, radius, y_lo, y_hi, rg, mat["encasement"], mats["encasement"]["density_kg_m3"], t)
        chains += [(k, side, ids) for side, ids in loop]
    aggregate, sand = _swapped(cfg, xs, radius, y_lo, y_hi, sand, swap_material(cfg), t)
    pairs = col.bond_chain(_loops(chains, xs), cfg)
    apply_mass_scaling(cfg, chains, aggregate)
    dem2d.log("build: encased in place, %d sand discs given the aggregate's contact parameters; for the chains"
              " %d sand discs erased, %d made smaller" % (len(aggregate), erased, resized))
    stage("chain bonded", t_start)
    return Columns(sand, mat["aggregate"], aggregate=aggregate, chains=chains, pairs=pairs, xs=xs, radius=radius)


def encased(cfg, case, sand, mat, seed, t, t_start):
    radius, (y_lo, y_hi), xs = _geometry(cfg, case)
    mats, p = cfg["materials"], cfg["packing"]
    rg = p["encasement_radius_mm"] * MM
    chains, aggregate = [], []
    for k, xc in enumerate(xs):
        col.clear_sand(xc - radius - 2 * rg, xc + radius + 2 * rg, y_lo - 2 * rg, y_hi, sand,
                       0.5 * p["sand_radius_min_mm"] * MM, mats["sand"]["density_kg_m3"], t)
        loop = col.build_chain(xc, radius, y_lo, y_hi, rg, mat["encasement"], mats["encasement"]["density_kg_m3"], t)
        chains += [(k, side, ids) for side, ids in loop]
        aggregate += list(col.fill_aggregate(xc, radius, y_lo, y_hi, cfg, mat["aggregate"], seed * 1000 + k))
    growth = col.grow_aggregate(aggregate, mats["aggregate"]["density_kg_m3"], t)
    stage("aggregate grown", t_start)
    dem2d.log("build: aggregate radii at %.3f of the gradation (growth stops when jammed)" % growth)
    pairs = col.bond_chain(_loops(chains, xs), cfg)
    apply_mass_scaling(cfg, chains, aggregate)
    stage("chain bonded", t_start)
    return Columns(sand, mat["aggregate"], aggregate=aggregate, chains=chains, pairs=pairs, xs=xs, radius=radius)


# columns.build -> its function (the schema's enum lists the same names)
BUILDS = {"material_swap": material_swap, "encased_membrane": encased_membrane, "encased_grains": encased_grains,
          "encased_in_place": encased_in_place, "encased": encased}


def build_columns(cfg, case, sand, mat, seed, t, t_start):
    """The columns of ``case`` built into the ground's ``sand`` discs by ``columns.build``; the
    control (no column) leaves the ground as it is. ``mat``: the scene's material ids; ``t``: the
    out-of-plane thickness (m)."""
    if case["column_radius_mm"] is None:
        return Columns(sand, mat["aggregate"])
    return BUILDS[cfg["columns"]["build"]](cfg, case, sand, mat, seed, t, t_start)
