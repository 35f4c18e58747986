"""An encased stone column in the sand packing: sand removed, encasement chain, aggregate grown in.

Paper §2.1: 'the soil particles at the position of the encased stone columns are deleted, and
the wrapping material and aggregate particles are generated at the same position'. Deleting
grains and dropping aggregate in leaves voids that collapse slowly and fake settlement, so the
aggregate is placed as a loose cloud at 60 % of its radii and grown back to full size while
the sand and the chain are held still; the whole model is then released and equilibrated.

Encasement (plane model of a geotextile tube): a chain of equal discs on each side of the
column, bonded only to its neighbours in the chain (``CohFrictPhys``: normal and shear bond
strength, moment stiffness). Mapping to the geotextile: a bond of normal stiffness k_n between
chain particles at spacing s = 2 r_g, in a model of out-of-plane thickness t, stretches like a
sheet of tensile stiffness J = k_n s / t, so k_n = J t / (2 r_g); ``Ip2_CohFrictMat_CohFrictMat_
CohFrictPhys`` gives k_n = E r_g for equal discs, hence E = J t / (2 r_g^2). The bond strength is
the sheet's T_ult over the thickness: normal adhesion T_ult t (N), shear adhesion S t.
YADE 2023.02a's cohesive law has a moment stiffness (alphaKr) but no moment capacity: the bonds
resist bending elastically and never fail in bending, unlike PFC's parallel bond. (The chain's
unbonded contacts with grains have the grains' rolling resistance, capped at eta R F_n.)
"""
import math

from yade import *  # noqa: F401,F403
from yade import pack, utils

import dem2d
from gesc.units import KN_PER_M, MM
from membrane import bond_strengths, keep_spring_lengths

SHRINK = 0.6
GROWTH_STAGES = 15
STEPS_PER_STAGE = 200
AGGREGATE_AREA_FRACTION = 0.84   # placed for more than fits: growth stops when jammed
JAM_OVERLAP = 0.003
JAM_COORDINATION = 3.0
RELAX_STEPS = 1500


def column_centres(cfg):
    """x of every column centre (m): a row centred under the plate at the configured spacing."""
    n = cfg["columns"]["count_under_plate"]
    s = cfg["columns"]["spacing_mm"] * MM
    xm = 0.5 * cfg["model"]["width_mm"] * MM
    return [xm + (k - 0.5 * (n - 1)) * s for k in range(n)]


def column_extent(cfg, case):
    """(y_bottom, y_top) of the column (m): from the cushion's base down by its length."""
    top = (cfg["model"]["height_mm"] - cfg["model"]["cushion_thickness_mm"]) * MM
    return top - case["column_length_mm"] * MM, top


def encasement_material(cfg):
    enc, p, t = cfg["materials"]["encasement"], cfg["packing"], cfg["model"]["out_of_plane_thickness_mm"] * MM
    rg = p["encasement_radius_mm"] * MM
    kn = enc["tensile_stiffness_kN_per_m"] * KN_PER_M * t / (2 * rg)
    mat = CohFrictMat(label="encasement", density=enc["density_kg_m3"], young=kn / rg,
                      poisson=1.0 / enc["printed_stiffness_ratio"] if enc.get("printed_stiffness_ratio") else 1.0,
                      frictionAngle=math.radians(enc["contact_friction_deg"]), isCohesive=True,
                      momentRotationLaw=True, alphaKr=enc["bending_stiffness_factor"], alphaKtw=0.0,
                      etaRoll=enc["rolling_friction"],
                      normalCohesion=1e30, shearCohesion=1e30, fragile=True)
    return O.materials.append(mat), kn


def _discs_reaching(x_lo, x_hi, y_lo, y_hi, disc_ids):
    """(id, body, nearest point of the rectangle to the centre, distance) of every live disc that
    reaches into the rectangle (m); distance 0 for a centre inside."""
    for i in list(disc_ids):
        b = O.bodies[i]
        if b is None:
            continue
        x, y = b.state.pos[0], b.state.pos[1]
        px, py = min(max(x, x_lo), x_hi), min(max(y, y_lo), y_hi)
        d = math.hypot(x - px, y - py)
        if d < b.shape.radius:
            yield i, b, (px, py), d


def clear_sand(x_lo, x_hi, y_lo, y_hi, sand_ids, min_radius, density, thickness):
    """Make room for a column: the sand inside the rectangle goes, the sand across its edge shrinks.

    A disc whose centre lies inside is erased. A disc that only reaches across the edge is
    shrunk until it touches the edge, and erased if that leaves it smaller than ``min_radius``:
    erasing every disc that touches the rectangle would leave voids of up to a grain's
    diameter around the column, into which the aggregate leaks. A shrunk disc gets the mass and
    inertia of its new radius (``density``, out-of-plane ``thickness``; SI), and its contacts are
    made anew at that radius. Returns the erased ids.
    """
    gone, shrunk = [], []
    for i, b, _, dist in _discs_reaching(x_lo, x_hi, y_lo, y_hi, sand_ids):
        if dist == 0.0 or dist < min_radius:          # a centre inside, or too little left outside
            O.bodies.erase(i)
            gone.append(i)
        else:
            b.shape.radius = dist
            dem2d.set_disc_mass(b, density, thickness)
            shrunk.append(i)
    # a contact's stiffness and rolling cap are set from the radii when it is created
    dem2d.renew_contacts(shrunk)
    return gone


def chain_bands(xc, r, y_lo, y_hi, rg):
    """The rectangles (x_lo, x_hi, y_lo, y_hi; m) the chain of :func:`build_chain` occupies: a band one
    chain disc (2 rg) wide down each side of the footprint |x - xc| <= r and one under its bottom."""
    return [(xc - r - 2 * rg, xc - r, y_lo - 2 * rg, y_hi), (xc + r, xc + r + 2 * rg, y_lo - 2 * rg, y_hi),
            (xc - r - 2 * rg, xc + r + 2 * rg, y_lo - 2 * rg, y_lo)]


def make_way(x_lo, x_hi, y_lo, y_hi, sand_ids, min_radius, density, thickness):
    """Clear a thin band for the chain, taking as little solid as possible from the ground around it.

    A disc whose centre lies in the band is erased. A disc that reaches into it keeps its far side:
    its radius becomes (r + d)/2, d the distance from its centre to the band, and its centre moves
    away from the band by what the radius lost, so that it touches the band's edge and its
    neighbours on the far side are still touched (shrinking in place, as :func:`clear_sand` does,
    opens a gap all round). A disc left smaller than ``min_radius`` is erased. Mass and inertia
    follow the new radius (``density``, ``thickness``; SI); contacts are made anew. Returns the
    (erased, resized) ids.
    """
    gone, moved = [], []
    for i, b, (px, py), d in _discs_reaching(x_lo, x_hi, y_lo, y_hi, sand_ids):
        x, y, r = b.state.pos[0], b.state.pos[1], b.shape.radius
        r_new = 0.5 * (r + d)
        if d == 0.0 or r_new < min_radius:
            O.bodies.erase(i)
            gone.append(i)
            continue
        ux, uy = (x - px) / d, (y - py) / d
        b.state.pos = (x + ux * (r - r_new), y + uy * (r - r_new), b.state.pos[2])
        b.shape.radius = r_new
        dem2d.set_disc_mass(b, density, thickness)
        moved.append(i)
    dem2d.renew_contacts(moved)
    return gone, moved


def swap_material(xs, r, y_lo, y_hi, sand_ids, mat_id, density, thickness):
    """The reference column: the sand discs whose centres lie in a footprint take the aggregate's material.

    No disc is removed, moved or resized, so the ground around the column is left as it was;
    there is no encasement. Footprints |x - x_c| <= r, y_lo <= y <= y_hi (m) for every centre in
    ``xs``. The swapped discs get the aggregate's ``density`` (mass and inertia for the out-of-plane
    ``thickness``). Returns their ids. It bounds what the encased build costs the column.
    """
    swapped = []
    for i in sand_ids:
        b = O.bodies[i]
        x, y = b.state.pos[0], b.state.pos[1]
        if y_lo <= y <= y_hi and any(abs(x - xc) <= r for xc in xs):
            b.material = O.materials[mat_id]
            dem2d.set_disc_mass(b, density, thickness)
            swapped.append(i)
    return swapped


INSTALLATION_STAGES = 20           # the installation's expansion is applied in this many equal steps ...
INSTALLATION_STEPS_PER_STAGE = 100  # ... each followed by this many time steps (the ground follows it)


def expand_column(aggregate_ids, radial_strain, density, thickness, mass_scale, gravity, springs=()):
    """Compact a swapped column as it is installed: its discs grow by ``radial_strain`` in radius.

    A stone column is rammed or vibrated in, and displaces the ground beside it: the lateral stress
    around a compacted column is above the deposit's. Here every disc of the column grows by the
    factor (1 + radial_strain), in ``INSTALLATION_STAGES`` equal steps with the ground free to move
    (a cavity expansion of the footprint), its mass and inertia reset for the new radius (density,
    kg/m3; out-of-plane ``thickness``, m) and scaled again by ``mass_scale``, its weight kept
    (dem2d.scale_inertia, ``gravity`` m/s2). The column's area grows by about 2 radial_strain of its
    solid; the contact stiffness and rolling cap, set from the radii when a contact is made, keep
    their values (a change of the same relative size); the springs of a membrane and its ties
    (``springs``: id pairs) keep their rest lengths (:func:`keep_spring_lengths`). The growth, at
    most 1 % of a radius, stays inside the collider's sweep margin of the build (half the smallest
    radius), so no collider run is forced as the larger growths do (dem2d.refresh_contacts).
    Returns the number of discs grown.
    """
    if radial_strain <= 0.0:
        return 0
    step = (1.0 + radial_strain) ** (1.0 / INSTALLATION_STAGES)
    for _ in range(INSTALLATION_STAGES):
        grown = {}
        for i in aggregate_ids:
            b = O.bodies[i]
            grown[i] = b.shape.radius * (step - 1.0)
            b.shape.radius *= step
            dem2d.set_disc_mass(b, density, thickness)
            dem2d.scale_inertia(b, mass_scale, gravity)
        keep_spring_lengths(springs, grown)
        O.run(INSTALLATION_STEPS_PER_STAGE, True)
    return len(aggregate_ids)


def build_chain(xc, r, y_lo, y_hi, rg, mat_id, density, thickness):
    """A U-shaped chain of touching discs around the column: down the left, along the bottom, up the right.

    Returns [(side, [ids])] for the sides 'left', 'bottom', 'right' in chain order (a corner
    disc belongs to the side that reaches it first). Closing the bottom is a deviation from a
    tube open at both ends: at the reduced scales the sand is coarser than the aggregate, whose
    grains would otherwise percolate into the sand's pores below the column. The head stays
    open, so that the cushion follows the aggregate as it compacts (a closed top left a void
    under it, into which the plate sank).
    """
    x0, x1 = xc - r - rg, xc + r + rg          # centre lines of the side chains
    y0 = y_lo - rg                             # centre line of the bottom row
    y1 = y0 + 2 * rg * int(round((y_hi - rg - y0) / (2 * rg)))   # the top disc ends at the column head
    def run(a, b, n):
        # n points from a towards b at the spacing (b - a)/m, m the number of gaps on that side
        m = max(1, int(round(math.hypot(b[0] - a[0], b[1] - a[1]) / (2 * rg))))
        return [(a[0] + (b[0] - a[0]) * k / m, a[1] + (b[1] - a[1]) * k / m) for k in range(n)]
    nx = max(1, int(round((x1 - x0) / (2 * rg))))
    ny = max(1, int(round((y1 - y0) / (2 * rg))))
    edges = [("left", (x0, y1), (x0, y0), ny), ("bottom", (x0, y0), (x1, y0), nx),
             ("right", (x1, y0), (x1, y1), ny + 1)]
    chains = []
    for side, a, b, n in edges:
        ids = []
        for x, y in run(a, b, n):
            body = utils.sphere((x, y, 0), rg, material=mat_id)
            body.state.blockedDOFs = dem2d.BLOCKED_2D
            ids.append(O.bodies.append(body))
            dem2d.set_disc_mass(O.bodies[ids[-1]], density, thickness)
        chains.append((side, ids))
    return chains


def fill_aggregate(xc, r, y_lo, y_hi, cfg, mat_id, seed):
    """A loose seeded cloud of aggregate discs at 60 % of their radii inside the column."""
    p = cfg["packing"]
    amin, amax = p["aggregate_radius_min_mm"] * MM, p["aggregate_radius_max_mm"] * MM
    mean_area = math.pi * (amin ** 2 + amin * amax + amax ** 2) / 3.0
    n = int(AGGREGATE_AREA_FRACTION * 2 * r * (y_hi - y_lo) / mean_area)
    sp = pack.SpherePack()
    sp.makeCloud((xc - r, y_lo, 0), (xc + r, y_hi, 0), rMean=SHRINK * 0.5 * (amin + amax),
                 rRelFuzz=(amax - amin) / (amax + amin), num=n, seed=seed)
    ids = sp.toSimulation(material=mat_id)
    for i in ids:
        O.bodies[i].state.blockedDOFs = dem2d.BLOCKED_2D
    return ids


def grow_aggregate(aggregate_ids, density, thickness):
    """Grow the aggregate towards full size under gravity with everything else held still, frictionless.

    Growth stops early once the aggregate is jammed (mean overlap above ``JAM_OVERLAP`` of the
    radius): a narrow column between bumpy chains holds less than an open packing, and growing
    on would press the grains into each other and blow the bag up on release. The rest is held
    by blocking all its degrees of freedom, not by making it non-dynamic (the collider does not
    enlarge the bounds of non-dynamic bodies, and contacts with them would be missed once they
    move again). Returns the radius factor reached against the gradation.
    """
    agg = set(aggregate_ids)
    held = [b for b in O.bodies if b.dynamic and b.id not in agg]
    for b in held:
        b.state.blockedDOFs = "xyzXYZ"
        b.state.vel = (0, 0, 0)
    newton = O.engines[-1]
    gravity = tuple(newton.gravity)   # a copy: the attribute is returned by reference
    newton.gravity = (0, 0, 0)    # no free fall inside the bag while it fills
    grow = (1.0 / SHRINK) ** (1.0 / GROWTH_STAGES)
    factor = SHRINK
    for _ in range(GROWTH_STAGES):
        step = min(grow, 1.0 / factor)
        for i in agg:
            b = O.bodies[i]
            b.shape.radius *= step
            dem2d.set_disc_mass(b, density, thickness)
        factor *= step
        dem2d.refresh_contacts()
        O.run(STEPS_PER_STAGE, True)
        if _mean_overlap_ratio(agg) > JAM_OVERLAP and _coordination(agg) > JAM_COORDINATION:
            break
    O.run(RELAX_STEPS, True)      # let the grown aggregate come to rest before the rest is released
    # take back the overlap the growth pressed in, so that the release does not blow the bag up
    overlap = _mean_overlap_ratio(agg)
    for i in agg:
        b = O.bodies[i]
        b.shape.radius *= 1.0 - overlap
        dem2d.set_disc_mass(b, density, thickness)
    factor *= 1.0 - overlap
    # contact stiffness and rolling cap are set from the radii when a contact is created: renew
    # the aggregate's contacts so that none keeps the values of a radius it no longer has
    dem2d.renew_contacts(agg)
    O.run(STEPS_PER_STAGE, True)
    for b in held:
        b.state.blockedDOFs = dem2d.BLOCKED_2D
        b.state.vel = (0, 0, 0)
    for i in agg:
        O.bodies[i].state.vel = (0, 0, 0)
    newton.gravity = gravity
    return factor


def _mean_overlap_ratio(ids):
    """Mean penetration depth / radius over the contacts that involve the given discs."""
    total, n = 0.0, 0
    for i in O.interactions:
        if i.isReal and (i.id1 in ids or i.id2 in ids) and hasattr(i.geom, "penetrationDepth"):
            total += i.geom.penetrationDepth / min(O.bodies[i.id1].shape.radius, O.bodies[i.id2].shape.radius)
            n += 1
    return total / n if n else 0.0


def _coordination(ids):
    """Contacts per disc among the given discs and their neighbours."""
    n = sum(1 for i in O.interactions if i.isReal and (i.id1 in ids or i.id2 in ids))
    return 2.0 * n / max(1, len(ids))


def bond_chain(chains, cfg):
    """Bond each chain disc to its neighbours in its chain only; returns the bonded pairs.

    ``chains`` is a list of id lists, each one open chain in order.
    """
    pairs = []
    for ids in chains:
        for a, b in zip(ids[:-1], ids[1:], strict=True):
            # touching neighbours may already be in contact (a frictional CohFrictPhys)
            if not (O.interactions.has(a, b) and O.interactions[a, b].isReal):
                if O.interactions.has(a, b):
                    O.interactions.erase(a, b)
                utils.createInteraction(a, b)
            O.interactions[a, b].phys.initCohesion = True
            pairs.append((a, b))
    O.run(1, True)   # the cohesive law initialises the bonds at their current geometry
    normal, shear = bond_strengths(cfg)
    for a, b in pairs:
        ph = O.interactions[a, b].phys
        ph.normalAdhesion = normal
        ph.shearAdhesion = shear
        # the material's etaRoll caps the rolling moment of the chain's contacts with grains; a bond
        # carries its bending elastically (YADE would cap it at eta R |Fn|, zero for a slack bond)
        ph.maxRollPl = -1.0
    return pairs
