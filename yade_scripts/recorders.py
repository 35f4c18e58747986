"""What the analysis needs from a run: plate settlement, stresses at the column head, the encasement.

Files (all SI inside, mm/N/kPa in the columns, documented in the README):
- history.csv   one row per cycle
- fine.csv      step-by-step rows within the cycles of ``dem.fine_record_cycles``
- encasement.csv every chain particle at cycle 0 (after equilibration) and at snapshot cycles
- stages.csv    (staged cycles only) one row per force level, at rest
The Python loops here run a few times per cycle, never per step.
"""
import csv
import math
import os

from yade import *  # noqa: F401,F403

from gesc.dem_files import ENCASEMENT_COLUMNS, FINE_COLUMNS, HISTORY_COLUMNS, STAGE_COLUMNS  # noqa: F401
from gesc.units import MM


class CsvLog:
    """An append-only CSV with a header, flushed after each row; truncatable on resume."""

    def __init__(self, path, columns):
        self.path, self.columns = path, columns
        if not os.path.exists(path):
            with open(path, "w", newline="") as fh:
                csv.writer(fh).writerow(columns)
        else:
            with open(path, newline="") as fh:
                header = next(csv.reader(fh), None)
            if header != list(columns):
                raise RuntimeError("%s has the columns %s, not %s: it was written by an earlier version;"
                                   " run this job afresh (a new --out) instead of resuming it"
                                   % (path, header, list(columns)))

    def append(self, rows):
        with open(self.path, "a", newline="") as fh:
            w = csv.writer(fh)
            for row in rows:
                w.writerow([_fmt(row[c]) for c in self.columns])

    def truncate_after_cycle(self, cycle):
        """Drop rows written after ``cycle`` (a resumed run writes them again)."""
        with open(self.path, newline="") as fh:
            rows = list(csv.reader(fh))
        keep = [rows[0]] + [r for r in rows[1:] if r and int(r[0]) <= cycle]
        tmp = self.path + ".tmp"
        with open(tmp, "w", newline="") as fh:
            csv.writer(fh).writerows(keep)
        os.replace(tmp, self.path)


def _fmt(v):
    if isinstance(v, float):
        return "nan" if math.isnan(v) else "%.9g" % v
    return v


def is_spring(interaction, springs):
    """Whether an interaction is one of the membrane's springs (``springs``: a set of frozenset id
    pairs, encased_membrane) with its bond intact: a broken spring's pair may touch again later,
    and that contact is the ground's."""
    return frozenset((interaction.id1, interaction.id2)) in springs and \
        not getattr(interaction.phys, "cohesionBroken", True)


def head_stresses(y_head, band_height, column_x, column_half_width, plate_x, plate_width, thickness,
                  encasement_ids=(), membrane_pairs=()):
    """Vertical stresses (Pa) in the band of ``band_height`` below the column-head level, split by footprint.

    Love-Weber average, as PFC's measurement circles: sigma_yy = (1/V) sum f_y l_y over the
    sphere-sphere contacts whose contact point lies in the region (f the contact force on body 2,
    l the branch vector from body 1 to body 2; compression positive), V = width x band x thickness.
    Regions: the columns, |x - x_c| <= column_half_width (the encased column: aggregate and
    encasement), and the soil, the rest under the plate. A band averages over several grain
    layers; a single line through a few grains measures the force chains that happen to cross it.
    Returns (sigma_column, sigma_soil, encasement_share): the last is the fraction of the columns'
    vertical force carried by contacts that involve an encasement disc, or by the membrane's
    springs (``membrane_pairs``, encased_membrane), which count to the column wherever their
    midpoint lies: the sheet is the column's edge.
    """
    y_lo = y_head - band_height
    chain = frozenset(encasement_ids)        # the same object when the caller passes a frozenset
    springs = {frozenset(p) for p in membrane_pairs}
    f_col = f_soil = f_enc = 0.0
    half = 0.5 * plate_width
    for i in O.interactions:
        if not i.isReal:
            continue
        cp = i.geom.contactPoint
        if not y_lo <= cp[1] <= y_head or abs(cp[0] - plate_x) > half:
            continue
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        if b1.shape.__class__.__name__ != "Sphere" or b2.shape.__class__.__name__ != "Sphere":
            continue
        fl = (i.phys.normalForce + i.phys.shearForce)[1] * (b2.state.pos[1] - b1.state.pos[1])
        if springs and is_spring(i, springs):
            f_col += fl
            f_enc += fl
        elif any(abs(cp[0] - xc) <= column_half_width for xc in column_x):
            f_col += fl
            if i.id1 in chain or i.id2 in chain:
                f_enc += fl
        else:
            f_soil += fl
    w_col = len(column_x) * 2 * column_half_width
    w_soil = plate_width - w_col
    sigma_c = f_col / (w_col * band_height * thickness) if w_col > 0 else float("nan")
    sigma_s = f_soil / (w_soil * band_height * thickness) if w_soil > 0 else float("nan")
    share = f_enc / f_col if f_col > 0 else float("nan")
    return sigma_c, sigma_s, share


def encasement_rows(cycle, chains):
    """Rows of encasement.csv for every chain particle now; chains: [(column, side, [ids])]."""
    rows = []
    for column, side, ids in chains:
        for k, i in enumerate(ids):
            b = O.bodies[i]
            if b is None:
                continue
            rows.append({"cycle": cycle, "id": i, "column": column, "side": side, "index": k,
                         "x_mm": b.state.pos[0] / MM, "y_mm": b.state.pos[1] / MM})
    return rows


def bond_state(pairs):
    """(broken bonds, largest bond tension in N) over the bonded chain pairs."""
    broken, tension = 0, 0.0
    for a, b in pairs:
        if not O.interactions.has(a, b):
            broken += 1
            continue
        ph = O.interactions[a, b].phys
        if getattr(ph, "cohesionBroken", False):
            broken += 1
            continue
        # YADE: normalForce = kn * penetrationDepth * normal, penetrationDepth > 0 in compression,
        # so a bond in tension has normalForce . normal < 0 (checked by pulling two bonded discs apart)
        n = O.interactions[a, b].geom.normal
        tension = max(tension, -(ph.normalForce[0] * n[0] + ph.normalForce[1] * n[1]))
    return broken, tension
