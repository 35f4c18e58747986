"""The ground's stiffness in place, layer by layer: strain and stress increments between two states.

    python -m analysis.strain_profile BEFORE_DIR AFTER_DIR --layers 0 20 60 120 200 300
        [--x-range X0_MM X1_MM] [--out TABLE.csv]

BEFORE_DIR and AFTER_DIR are state dumps of one model (``build_state.py``: the built ground at
rest; ``single_loading.py``'s ``at_peak/``: the same discs at the peak of the load). The plate's
settlement gives one modulus for the whole depth (analysis.unit_cell: M = q H / w); this gives
it for each layer, so that a soft layer (the top grains under the plate, a yielding column head)
is told from the body of the ground. Per layer between the depths (mm below the surface, the
plate's underside) of ``--layers``, over the discs whose centres lie in it and in ``--x-range``
(default: under the plate):

- the vertical strain eps_v, compression positive: the layer's shortening over its thickness,
  from the vertical displacements of its two boundaries (:func:`boundary_displacement`: the
  discs within one mean sand diameter of the boundary, fitted linearly in height and read at it;
  at the surface, the plate's own settlement, so that the top layer's strain holds the plate's
  seating on it);
- the increments of the Love-Weber sigma_v and sigma_h (analysis.ground_state) in the layer;
- the secant modulus in place M = d sigma_v / eps_v (MPa, :func:`secant_modulus`): in a cell
  between smooth fixed walls, the constrained modulus of the layer; under a plate narrower than
  the box, a vertical secant stiffness with some lateral strain;
- the coordination and K of the state before.
"""
import argparse
import sys

import numpy as np
import pandas as pd

from analysis import ground_state as gs

COLUMNS = ["top_mm", "bottom_mm", "discs", "sigma_v_before_kPa", "d_sigma_v_kPa", "d_sigma_h_kPa",
           "vertical_strain", "modulus_MPa", "coordination_before", "K_before"]


def boundary_displacement(y_mm, dy_mm, y_at_mm, half_width_mm):
    """The vertical displacement (mm) of the ground at height ``y_at_mm``: the discs at heights y
    (mm) moved by dy (mm) within ``half_width_mm`` of it, fitted linearly in y and read at y_at."""
    y, dy = np.asarray(y_mm, float), np.asarray(dy_mm, float)
    near = np.abs(y - y_at_mm) <= half_width_mm
    if near.sum() < 2 or np.ptp(y[near]) == 0:
        return float("nan")
    slope, intercept = np.polyfit(y[near], dy[near], 1)
    return float(slope * y_at_mm + intercept)


def layer_strain(u_top_mm, u_bottom_mm, thickness_mm):
    """eps_v (compression positive) of a layer whose top moved by u_top and bottom by u_bottom (mm, up +)."""
    return (u_bottom_mm - u_top_mm) / thickness_mm


def secant_modulus(d_sigma_kPa, strain):
    """M = d sigma / eps (MPa) of a stress increment (kPa) over a strain (compression positive)."""
    return d_sigma_kPa / strain / 1e3 if strain > 0 else float("nan")


def modulus_profile(before, after, layers_mm, x_range_mm=None):
    """The table (pandas DataFrame, :data:`COLUMNS`) of the layers between consecutive depths of
    ``layers_mm`` (mm below the surface of ``before``) of two state dumps (directories)."""
    d0, c0, i0 = gs.read_state(before)
    d1, c1, i1 = gs.read_state(after)
    if len(d0) != len(d1) or set(d0["id"]) != set(d1["id"]):
        raise ValueError("%s and %s do not hold the same discs (%d and %d): two states of one model are"
                         " needed" % (before, after, len(d0), len(d1)))
    g0, g1 = gs._Ground(d0, c0, i0), gs._Ground(d1, c1, i1)
    moved = d0.merge(d1[["id", "y_mm"]], on="id", suffixes=("", "_after"))
    if x_range_mm is None:
        half = 0.5 * i0["plate_width_mm"]
        x_range_mm = (i0["plate_x_mm"] - half, i0["plate_x_mm"] + half)
    x0, x1 = x_range_mm
    depths = sorted(float(z) for z in layers_mm)
    strip = (moved["x_mm"] >= x0) & (moved["x_mm"] <= x1)
    y, dy = moved["y_mm"][strip], (moved["y_mm_after"] - moved["y_mm"])[strip]
    d_mean = gs.mean_sand_diameter(i0)

    def u(depth):
        if depth == 0:
            return g1.surface - g0.surface        # the plate's underside
        return boundary_displacement(y, dy, g0.surface - depth, d_mean)

    rows = []
    for top, bottom in zip(depths[:-1], depths[1:]):
        y0, y1 = g0.surface - bottom, g0.surface - top
        box = [(x0, x1, y0, y1)]
        own = gs.in_rectangles(moved["x_mm"], moved["y_mm"], box)
        strain = layer_strain(u(top), u(bottom), bottom - top)
        r0, r1 = g0.row(box), g1.row(box)
        dsv = r1["sigma_v_kPa"] - r0["sigma_v_kPa"]
        rows.append({"top_mm": top, "bottom_mm": bottom, "discs": int(own.sum()),
                     "sigma_v_before_kPa": r0["sigma_v_kPa"], "d_sigma_v_kPa": dsv,
                     "d_sigma_h_kPa": r1["sigma_h_kPa"] - r0["sigma_h_kPa"], "vertical_strain": strain,
                     "modulus_MPa": secant_modulus(dsv, strain), "coordination_before": r0["coordination"],
                     "K_before": r0["K"]})
    return pd.DataFrame(rows, columns=COLUMNS)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("before", help="state dump before the load (build_state.py)")
    p.add_argument("after", help="state dump at the load (single_loading.py's at_peak/)")
    p.add_argument("--layers", type=float, nargs="+", required=True,
                   help="depths below the surface, mm, bounding the layers (at least two)")
    p.add_argument("--x-range", type=float, nargs=2, default=None, metavar=("X0_MM", "X1_MM"),
                   help="the discs' x range, mm (default: under the plate)")
    p.add_argument("--out", default=None, help="CSV of the table")
    a = p.parse_args(argv)
    if len(a.layers) < 2 or min(a.layers) < 0:
        p.error("--layers %s: give at least two depths, each >= 0 mm" % a.layers)
    table = modulus_profile(a.before, a.after, a.layers, a.x_range)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    if a.out:
        table.to_csv(a.out, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
