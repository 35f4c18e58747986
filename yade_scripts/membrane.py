"""The encasement along a column's edge: the path of the ground's discs it runs through, its springs
and bonds, and the hoop ties across the column.

- :func:`grain_chain`: the shortest path of touching discs (or within a gap tolerance, widened until a
  path is found) along a column's U: its left side, its base and its right side;
- :func:`membrane_springs`: the default encasement (``encased_membrane``), axial springs along that
  path in parallel with the discs' contacts, J t / L each (:func:`hand_spring`);
- :func:`set_bond_stiffness`: the paper's bonded chain (``encased_grains``), the path's contacts
  bonded with the printed sheet's axial and bending stiffness; :func:`bond_strengths` its strength;
- :func:`hoop_ties`: springs across the column that pull its sides in as the sheet's hoop tension
  would (plane strain carries no hoop stress).

The mapping of the sheet's J to the springs is in column.py's docstring. SI inside.
"""
import math

from yade import *  # noqa: F401,F403
from yade import utils
from yade.minieigenHP import Vector3

from gesc.units import KN_PER_M, MM


def _u_segments(xc, r, y_lo, y_hi):
    """The footprint's sides and bottom as segments ((x0, y0), (x1, y1)), in chain order (m)."""
    return [("left", (xc - r, y_hi), (xc - r, y_lo)), ("bottom", (xc - r, y_lo), (xc + r, y_lo)),
            ("right", (xc + r, y_lo), (xc + r, y_hi))]


def _segment_distance(x, y, a, b):
    ax, ay = a
    bx, by = b
    L2 = (bx - ax) ** 2 + (by - ay) ** 2
    u = 0.0 if L2 == 0 else max(0.0, min(1.0, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / L2))
    return math.hypot(x - ax - u * (bx - ax), y - ay - u * (by - ay))


def _shortest_path(nodes, start, end, touching, cost):
    """Dijkstra over the touching discs: the id path from start to end, or None."""
    import heapq
    best, back, heap = {start: 0.0}, {}, [(0.0, start)]
    while heap:
        c, i = heapq.heappop(heap)
        if i == end:
            path = [end]
            while path[-1] != start:
                path.append(back[path[-1]])
            return path[::-1]
        if c > best[i]:
            continue
        for j in touching[i]:
            if j in nodes:
                cj = c + cost(i, j)
                if cj < best.get(j, float("inf")):
                    best[j], back[j] = cj, i
                    heapq.heappush(heap, (cj, j))
    return None


def grain_chain(xc, r, y_lo, y_hi, disc_ids, band, gap_tolerances=(0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5)):
    """An encasement made of the ground's own discs: a U path of touching discs along the footprint.

    The footprint's left side, bottom and right side (:func:`_u_segments`) are followed in turn,
    each by the cheapest path through discs in contact or nearly (gap at most a tolerance times the
    smaller radius, the smallest tolerance that connects; a bond holds its pair at the distance it
    is made at) not yet in the chain, whose centres lie within ``band`` (m) of that
    segment; a step costs its length times (1 + 4 d / band), d the mean distance of its two
    centres from the segment, so that the path hugs the line. In a loose ground (coordination
    about 3.3) the discs along a line may touch nowhere across it: the tolerance then goes up to
    1.5 radii, a spring or bond spanning the gap at its length (the build logs the tolerance). No disc is moved, added or removed:
    the ground keeps its state. Returns [(side, [ids])] in chain order, each corner disc in the
    side that reaches it first.
    """
    pos = {}
    for i in disc_ids:
        b = O.bodies[i]
        pos[i] = (b.state.pos[0], b.state.pos[1], b.shape.radius)
    for widen in (1.0, 1.5, 2.0):     # at coarse scales a band of two mean radii may not connect
        found = _grain_chain(pos, xc, r, y_lo, y_hi, widen * band, gap_tolerances)
        if found is not None:
            return found
    raise RuntimeError("grain_chain: no path of touching discs along the column at x = %.1f mm" % (xc / MM))


def _grain_chain(pos, xc, r, y_lo, y_hi, band, gap_tolerances):
    """:func:`grain_chain` in one band: (chains, gap tolerance) or None."""
    segments = _u_segments(xc, r, y_lo, y_hi)
    near = [i for i in pos if min(_segment_distance(pos[i][0], pos[i][1], a, b) for _, a, b in segments) <= band]
    for tol in gap_tolerances:
        touching = {i: [] for i in near}
        for n, i in enumerate(near):
            xi, yi, ri = pos[i]
            for j in near[n + 1:]:
                xj, yj, rj = pos[j]
                if math.hypot(xi - xj, yi - yj) - ri - rj <= tol * min(ri, rj):
                    touching[i].append(j)
                    touching[j].append(i)
        chains, start, ok, used = [], None, True, set()
        for side, a, b in segments:
            nodes = {i for i in near if _segment_distance(pos[i][0], pos[i][1], a, b) <= band and i not in used}
            if not nodes:
                ok = False
                break
            if start is None:
                start = min(nodes, key=lambda i: math.hypot(pos[i][0] - a[0], pos[i][1] - a[1]))
            end = min(nodes, key=lambda i: math.hypot(pos[i][0] - b[0], pos[i][1] - b[1]))
            nodes.add(start)
            def cost(i, j, a=a, b=b):
                d = 0.5 * (_segment_distance(pos[i][0], pos[i][1], a, b) + _segment_distance(pos[j][0], pos[j][1], a, b))
                return math.hypot(pos[i][0] - pos[j][0], pos[i][1] - pos[j][1]) * (1.0 + 4.0 * d / band)
            path = _shortest_path(nodes, start, end, touching, cost)
            if path is None:
                ok = False
                break
            chains.append((side, path if not chains else path[1:]))
            used.update(path)
            start = end
        if ok:
            seen = [i for _, ids in chains for i in ids]
            if len(seen) == len(set(seen)):
                return chains, tol
    return None


def set_bond_stiffness(pairs, cfg):
    """Give every bond of a grain chain the printed sheet's axial and bending stiffness.

    A bond between disc centres a distance L apart is a piece of sheet of length L: k_n = J t / L
    (J the tensile stiffness, t the out-of-plane thickness), k_s = k_n / (printed kn/ks), and a
    bending stiffness k_r = EI / L with EI that of the printed chain of discs of radius r_g
    (alphaKr k_s0 r_g^2 over a bond length 2 r_g), whatever the size of the grains. SI.
    """
    enc, t = cfg["materials"]["encasement"], cfg["model"]["out_of_plane_thickness_mm"] * MM
    rg = cfg["packing"]["encasement_radius_mm"] * MM
    J = enc["tensile_stiffness_kN_per_m"] * KN_PER_M
    ratio = enc.get("printed_stiffness_ratio") or 1.0
    kn0 = J * t / (2 * rg)
    EI = enc["bending_stiffness_factor"] * (kn0 / ratio) * rg ** 2 * 2 * rg
    for a, b in pairs:
        L = (O.bodies[a].state.pos - O.bodies[b].state.pos).norm()
        ph = O.interactions[a, b].phys
        ph.kn = J * t / L
        ph.ks = ph.kn / ratio
        ph.kr = EI / L


def hand_spring(a, b, kn, strength):
    """A spring between discs ``a`` and ``b`` wherever they are: a YADE cohesive interaction set by hand
    at zero force (its rest length their distance now), normal stiffness ``kn`` (N/m) in extension and
    compression alike, no shear or bending stiffness, breaking in tension at ``strength`` (N).

    Set by hand because the Ip2's initCohesion gives a non-cohesive material a zero adhesion, and
    the law breaks such a bond at once. The law reads the stretch from the penetration depth
    r_a + r_b - d against ``unp``: a disc that grows must move ``unp`` with it (:func:`keep_spring_lengths`).
    """
    if O.interactions.has(a, b):
        O.interactions.erase(a, b)
    utils.createInteraction(a, b)
    inter = O.interactions[a, b]
    ph = inter.phys
    ph.cohesionBroken = False
    ph.initCohesion = False
    ph.fragile = True
    ph.unp = inter.geom.penetrationDepth
    ph.kn = kn
    ph.ks = 0.0
    ph.kr = 0.0
    ph.maxRollPl = -1.0
    ph.normalForce = Vector3(0, 0, 0)
    ph.shearForce = Vector3(0, 0, 0)
    ph.normalAdhesion = strength
    ph.shearAdhesion = 1e30


def keep_spring_lengths(pairs, grown):
    """Keep the rest length of the springs ``pairs`` (hand_spring) across a growth of discs: ``grown``
    {disc id: radius added, m}. A spring's force is k_n (r_a + r_b - d - unp); its unp takes the
    radii added, so that growing a disc does not stretch or squeeze the springs on it."""
    for a, b in pairs:
        if (a in grown or b in grown) and O.interactions.has(a, b) and O.interactions[a, b].isReal:
            O.interactions[a, b].phys.unp += grown.get(a, 0.0) + grown.get(b, 0.0)


def membrane_springs(loops, cfg):
    """The encasement as a membrane through the ground's discs: axial springs in parallel with their contacts.

    A geotextile sheet (1.5 mm thick in the paper) lies between the column's edge grains and the
    sand; the grains on either side still touch and keep their contacts. A bond of YADE's cohesive
    law between two neighbours of the path would replace their contact, so the sheet is two
    interleaved strings of springs along each path (``loops``: id lists in chain order), each
    linking every second disc (j to j + 2). A spring of length L (centre to centre, m) has
    k_n = (J / 2) t / L, so that the two strings together stretch like the sheet (J t / L per piece of
    length L), no shear and no bending stiffness (a sheet has next to none), and breaks at half the
    sheet's T_ult t. A spring resists compression as stiffly as tension (YADE's law is linear;
    a real sheet buckles): its share of the column's force shows whether that matters. A pair j,
    j + 2 already in contact keeps its contact and gets no spring (YADE holds one interaction per
    pair; the other string spans that stretch); a pair that comes into contact later meets
    through its spring's soft k_n. Returns (spring pairs, how many pairs were left without one
    because they touch). SI.
    """
    enc, t = cfg["materials"]["encasement"], cfg["model"]["out_of_plane_thickness_mm"] * MM
    J = enc["tensile_stiffness_kN_per_m"] * KN_PER_M
    normal, _ = bond_strengths(cfg)
    pairs, touching = [], 0
    O.run(1, True)       # the contacts of the ground exist, so that a spring across one is counted
    for ids in loops:
        for a, b in zip(ids[:-2], ids[2:], strict=True):
            if O.interactions.has(a, b) and O.interactions[a, b].isReal:
                touching += 1          # their contact stays: no spring replaces it
                continue
            hand_spring(a, b, 0.5 * J * t / (O.bodies[a].state.pos - O.bodies[b].state.pos).norm(), 0.5 * normal)
            pairs.append((a, b))
    return pairs, touching


def hoop_tie_stiffness(J, r, h, thickness):
    """The normal stiffness (N/m) of a tie across a plane column that stands for the hoop tension of
    its encasement over a height ``h``.

    An encased column of radius r (m) that widens by u feels from its sheet of tensile stiffness J
    (N/m) the hoop tension T = J u / r and so a radial pressure p = T / r = J u / r^2 (membrane
    theory, as the analytical models of encased columns take it: Raithel & Kempfert 2000). In
    the plane both edges move out by u, a tie from edge to edge stretches by 2u, and the pressure
    on an edge's height h (m) over the out-of-plane ``thickness`` (m) is p h t: so k = J h t / (2 r^2).
    """
    return J * h * thickness / (2.0 * r * r)


def hoop_ties(chains, r, cfg):
    """Ties across each column from its left edge to its right (encased_membrane): the encasement's hoop
    tension, which a plane model has not (:func:`hoop_tie_stiffness`).

    ``chains``: [(column, side, ids)] of the membrane's paths. Every disc of a left edge is tied to
    the disc of the same column's right edge nearest in height; its tie stands for the height
    halfway to its neighbours on the left edge (the first and last disc: from their own height, so
    that the ties span the left edge's discs, about a grain short of the column's length) and
    breaks at T_ult h t / r (the sheet's strength); a pair already joined (a contact, a membrane
    spring: the foot of a narrow column) gets no tie. A tie is a spring of YADE's cohesive law set at
    zero force as the column is built, linear in extension and compression (it pushes the edges
    apart if the column narrows below its built width), no shear, no bending. Returns the pairs. SI.
    """
    enc, t = cfg["materials"]["encasement"], cfg["model"]["out_of_plane_thickness_mm"] * MM
    J = enc["tensile_stiffness_kN_per_m"] * KN_PER_M
    T_ult = enc["tensile_strength_kN_per_m"] * KN_PER_M
    pairs = []
    for k in sorted({c for c, _, _ in chains}):
        left = sorted((i for c, side, ids in chains if c == k and side == "left" for i in ids),
                      key=lambda i: O.bodies[i].state.pos[1])
        right = [i for c, side, ids in chains if c == k and side == "right" for i in ids]
        ys = [O.bodies[i].state.pos[1] for i in left]
        for n, a in enumerate(left):
            lo = ys[0] if n == 0 else 0.5 * (ys[n - 1] + ys[n])
            hi = ys[-1] if n == len(left) - 1 else 0.5 * (ys[n] + ys[n + 1])
            h = max(hi - lo, 1e-12)
            b = min(right, key=lambda j: abs(O.bodies[j].state.pos[1] - ys[n]))
            if O.interactions.has(a, b) and O.interactions[a, b].isReal:
                continue           # a contact or a membrane spring already joins them (a narrow column's foot)
            hand_spring(a, b, hoop_tie_stiffness(J, r, h, t), T_ult * h * t / r)
            pairs.append((a, b))
    return pairs


def bond_strengths(cfg):
    """(normal, shear) adhesion of one bond (N): the sheet's strengths (kN/m) times the thickness t."""
    enc, t = cfg["materials"]["encasement"], cfg["model"]["out_of_plane_thickness_mm"] * MM
    return enc["tensile_strength_kN_per_m"] * KN_PER_M * t, enc["shear_strength_kN_per_m"] * KN_PER_M * t
