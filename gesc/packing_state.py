"""The state of a disc packing: area fraction measured in place, mechanical coordination.

Pure numpy (1.24 and 2.x), so that the biaxial samples (yade_scripts/biaxial_sample.py, Debian's
Python) and the built ground (analysis/ground_state.py, the venv) are measured by the same
definitions. Lengths in any one unit; positions and radii as arrays.
"""
import math

import numpy as np

RATTLER_CONTACTS = 2      # a frictional disc in 2D needs two force-carrying contacts to be held
GRID_FRACTION = 0.05      # raster cell / smallest radius


def solid_raster(x, y, r, x0, y0, width, height, h):
    """Boolean grid (rows y, columns x) over [x0, x0 + width] x [y0, y0 + height] of cell centres
    covered by a disc; cell size h. Returns (grid, cell centres in x, cell centres in y)."""
    nx, ny = int(math.ceil(width / h)), int(math.ceil(height / h))
    grid = np.zeros((ny, nx), dtype=bool)
    xc = x0 + (np.arange(nx) + 0.5) * h
    yc = y0 + (np.arange(ny) + 0.5) * h
    for xi, yi, ri in zip(np.asarray(x, float), np.asarray(y, float), np.asarray(r, float), strict=True):
        i0, i1 = max(0, int((xi - ri - x0) / h)), min(nx, int((xi + ri - x0) / h) + 2)
        j0, j1 = max(0, int((yi - ri - y0) / h)), min(ny, int((yi + ri - y0) / h) + 2)
        if i0 >= i1 or j0 >= j1:
            continue
        dx = xc[i0:i1][None, :] - xi
        dy = yc[j0:j1][:, None] - yi
        grid[j0:j1, i0:i1] |= dx * dx + dy * dy <= ri * ri
    return grid, xc, yc


def covered_fraction(grid, xc, yc, rects):
    """Solid fraction of the cells whose centres lie in the rectangles [(x0, x1, y0, y1)] (nan if none)."""
    covered = total = 0
    for x0, x1, y0, y1 in rects:
        cells = grid[np.ix_((yc >= y0) & (yc <= y1), (xc >= x0) & (xc <= x1))]
        covered += int(cells.sum())
        total += cells.size
    return covered / total if total else float("nan")


def area_fraction(x, y, r, rect, h=None):
    """The area fraction of the rectangle (x0, x1, y0, y1) covered by the discs, measured in place
    (rasterised at h, default a twentieth of the smallest radius)."""
    x0, x1, y0, y1 = rect
    h = h or GRID_FRACTION * float(np.min(r))
    grid, xc, yc = solid_raster(x, y, r, x0, y0, x1 - x0, y1 - y0, h)
    return covered_fraction(grid, xc, yc, [rect])


def mechanical_contacts(n_discs, a, b):
    """Contacts per disc and the rattlers, for ``n_discs`` discs and the force-carrying contacts
    between disc indices ``a[k]`` and ``b[k]`` (-1: a wall, a platen or the plate).

    Rattlers, discs with fewer than :data:`RATTLER_CONTACTS` contacts, are removed and their
    contacts taken off their neighbours' counts until none is left. Returns (count, rattler mask).
    """
    a, b = np.asarray(a, dtype=int), np.asarray(b, dtype=int)
    alive = np.ones(n_discs, dtype=bool)
    while True:
        live = ((a < 0) | alive[np.maximum(a, 0)]) & ((b < 0) | alive[np.maximum(b, 0)])
        count = np.bincount(a[live & (a >= 0)], minlength=n_discs) + \
            np.bincount(b[live & (b >= 0)], minlength=n_discs)
        rattler = alive & (count < RATTLER_CONTACTS)
        if not rattler.any():
            return count, ~alive
        alive &= ~rattler


def coordination(count, rattler, among=None):
    """Mean contacts of the discs that are not rattlers (optionally only those in the mask ``among``)."""
    keep = ~np.asarray(rattler)
    if among is not None:
        keep &= np.asarray(among)
    return float(np.mean(np.asarray(count)[keep])) if keep.any() else float("nan")
