"""What the analysis needs from a run: plate settlement, stresses at the column head, the encasement.

Files (all SI inside, mm/N/kPa in the columns, documented in the README):
- history.csv   one row per cycle
- fine.csv      step-by-step rows within the cycles of ``dem.fine_record_cycles``
- encasement.csv every chain particle at cycle 0 (after equilibration) and at snapshot cycles
The Python loops here run a few times per cycle, never per step.
"""
import csv
import math
import os

from yade import *  # noqa: F401,F403

from gesc.dem_files import ENCASEMENT_COLUMNS, FINE_COLUMNS, HISTORY_COLUMNS  # noqa: F401
from gesc.units import MM


class CsvLog:
    """An append-only CSV with a header, flushed after each row; truncatable on resume."""

    def __init__(self, path, columns):
        self.path, self.columns = path, columns
        if not os.path.exists(path):
            with open(path, "w", newline="") as fh:
                csv.writer(fh).writerow(columns)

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


def horizon_stresses(y_horizon, column_x, column_radius, plate_x, plate_width, thickness):
    """Vertical stresses (Pa) across the horizontal line y = y_horizon, split by footprint.

    Every sphere-sphere contact whose two centres lie on opposite sides of the line carries its
    vertical force across it. Contacts whose point lies within a column footprint
    (|x - x_c| <= r) count for the column, the others under the plate for the soil. Stress =
    force / (footprint width x thickness). Returns (sigma_column, sigma_soil).
    """
    f_col = f_soil = 0.0
    half = 0.5 * plate_width
    for i in O.interactions:
        if not i.isReal:
            continue
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        if (b1.state.pos[1] - y_horizon) * (b2.state.pos[1] - y_horizon) >= 0:
            continue
        if b1.shape.__class__.__name__ != "Sphere" or b2.shape.__class__.__name__ != "Sphere":
            continue
        x = i.geom.contactPoint[0]
        fy = abs((i.phys.normalForce + i.phys.shearForce)[1])
        if any(abs(x - xc) <= column_radius for xc in column_x):
            f_col += fy
        elif abs(x - plate_x) <= half:
            f_soil += fy
    w_col = len(column_x) * 2 * column_radius
    w_soil = plate_width - w_col
    sigma_c = f_col / (w_col * thickness) if w_col > 0 else float("nan")
    sigma_s = f_soil / (w_soil * thickness) if w_soil > 0 else float("nan")
    return sigma_c, sigma_s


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
