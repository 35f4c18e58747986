"""The ground's stiffness in place, layer by layer: strain and stress increments between two states.

    python -m validation.strain_profile BEFORE_DIR AFTER_DIR --layers 0 20 60 120 200 300
        [--x-range X0_MM X1_MM] [--out TABLE.csv]

BEFORE_DIR and AFTER_DIR are state dumps of one model (``build_state.py``: the built ground at
rest; ``single_loading.py``'s ``at_peak/``: the same discs at the peak of the load). The plate's
settlement gives one modulus for the whole depth (validation.unit_cell: M = q H / w); this gives
it for each layer, so that a soft layer (the top grains under the plate, a yielding column head)
is told from the body of the ground. Per layer between the depths (mm below the surface, the
plate's underside) of ``--layers``, over the discs whose centres lie in it and in ``--x-range``
(default: under the plate):

- the vertical strain eps_v, compression positive: the layer's shortening over its thickness,
  from the vertical displacements of its two boundaries (:func:`boundary_displacement`: the
  discs within one mean sand diameter of the boundary, fitted linearly in height and read at it;
  at the surface, the plate's own settlement, so that the top layer's strain holds the plate's
  seating on it);
- the increments of the Love-Weber sigma_v and sigma_h (analysis.ground_state) in the layer,
  its box moved with its boundaries; in the layer at the surface, whose box misses the plate's
  own contacts, d sigma_v is the plate's pressure increment over the x range;
- the secant modulus in place M = d sigma_v / eps_v (MPa, :func:`secant_modulus`): in a cell
  between smooth fixed walls, the constrained modulus of the layer; under a plate narrower than
  the box, a vertical secant stiffness with some lateral strain;
- the coordination and K of the state before;
- the layer's sigma_v and sigma_h after, and the friction they mobilise,
  sin phi_mob = (sigma_v - sigma_h)/(sigma_v + sigma_h) (:func:`mobilised_friction_deg`; sigma_v
  and sigma_h taken as the principal stresses, as on a vertical line of symmetry; no cohesion):
  how near the layer is to its Mohr-Coulomb strength.
"""
import argparse
import math
import sys

import numpy as np
import pandas as pd

from analysis import ground_state as gs

COLUMNS = ["top_mm", "bottom_mm", "discs", "sigma_v_before_kPa", "d_sigma_v_kPa", "d_sigma_h_kPa",
           "vertical_strain", "modulus_MPa", "coordination_before", "K_before", "sigma_v_after_kPa",
           "sigma_h_after_kPa", "mobilised_friction_deg"]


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


def mobilised_friction_deg(sigma_v, sigma_h):
    """phi_mob (deg) of a cohesionless material under principal stresses sigma_v, sigma_h (any one unit,
    compression positive): sin phi = |sigma_v - sigma_h| / (sigma_v + sigma_h); NaN unless both > 0."""
    if not (sigma_v > 0 and sigma_h > 0):
        return float("nan")
    return math.degrees(math.asin(abs(sigma_v - sigma_h) / (sigma_v + sigma_h)))


def plate_traction_kPa(contacts, info, x_range_mm):
    """The plate's vertical pressure on the ground (kPa, compression positive) over ``x_range_mm``:
    its contacts (kind ``wall``, on the plate's underside ``surface_mm``) with a contact point in
    the range, their vertical forces over the range's width and t."""
    tol = 0.1 * info["sand_radius_mm"][0]
    on_plate = (contacts["kind"] == "wall") & ((contacts["cy_mm"] - info["surface_mm"]).abs() < tol) & \
        (contacts["cx_mm"] >= x_range_mm[0]) & (contacts["cx_mm"] <= x_range_mm[1])
    force = -float(contacts.loc[on_plate, "fy_N"].sum())      # fy: the force on the disc, downward
    return force / ((x_range_mm[1] - x_range_mm[0]) * 1e-3 * info["out_of_plane_thickness_mm"] * 1e-3) / 1e3


def check_layers(layers_mm, x_range_mm, info):
    """The depths (sorted) and the x range, or a ValueError naming ``--layers`` / ``--x-range``."""
    depths = sorted(float(z) for z in layers_mm)
    d = gs.mean_sand_diameter(info)
    deepest = info.get("surface_mm", info["height_mm"])
    problems = []
    if len(depths) < 2:
        problems.append("--layers %s: give at least two depths" % list(layers_mm))
    elif depths[0] < 0 or depths[-1] >= deepest:
        problems.append("--layers %s: every depth must be in [0, %g) mm, the depth of the base below the surface"
                        % (list(layers_mm), deepest))
    elif min(b - t for t, b in zip(depths[:-1], depths[1:], strict=True)) < d:
        problems.append("--layers %s: every layer must be at least one mean sand diameter (%g mm) thick: each"
                        " boundary's displacement is read from the discs within that distance of it"
                        % (list(layers_mm), d))
    x0, x1 = x_range_mm
    if not 0 <= x0 < x1 <= info["width_mm"]:
        problems.append("--x-range %g %g: must satisfy 0 <= X0 < X1 <= %g mm (the box)" % (x0, x1, info["width_mm"]))
    if problems:
        raise ValueError("; ".join(problems))
    return depths


def modulus_profile(before, after, layers_mm, x_range_mm=None):
    """The table (pandas DataFrame, :data:`COLUMNS`) of the layers between consecutive depths of
    ``layers_mm`` (mm below the surface of ``before``) of two state dumps (directories) of one model.

    Each layer's stresses are read in its box as it is in each state (moved with its boundaries).
    In a layer at the surface the Love-Weber box misses the plate's own contacts: there d sigma_v
    is the plate's pressure increment over the x range (:func:`plate_traction_kPa`), and the
    stresses before and after are not given.
    """
    d0, c0, i0 = gs.read_state(before)
    d1, c1, i1 = gs.read_state(after)
    if (len(d0) != len(d1) or set(d0["id"]) != set(d1["id"])
            or any(i0.get(k) != i1.get(k) for k in ("case", "seed", "scale"))):
        raise ValueError("%s and %s are not two states of one model (case, seed, scale %s and %s; %d and %d discs)"
                         % (before, after, [i0.get(k) for k in ("case", "seed", "scale")],
                            [i1.get(k) for k in ("case", "seed", "scale")], len(d0), len(d1)))
    x0, x1 = x_range_mm if x_range_mm is not None else gs.plate_span(i0)
    depths = check_layers(layers_mm, (x0, x1), i0)
    if depths[0] == 0 and not ("surface_mm" in i0 and "surface_mm" in i1):
        raise ValueError("a layer at the surface needs the plate's position in both dumps (state.json surface_mm):"
                         " %s or %s was written before it was recorded" % (before, after))
    g0, g1 = gs.Ground(d0, c0, i0), gs.Ground(d1, c1, i1)
    moved = d0.merge(d1[["id", "y_mm"]], on="id", suffixes=("", "_after"))
    strip = (moved["x_mm"] >= x0) & (moved["x_mm"] <= x1)
    y, dy = moved["y_mm"][strip], (moved["y_mm_after"] - moved["y_mm"])[strip]
    d_mean = gs.mean_sand_diameter(i0)

    def u(depth):
        if depth == 0:
            return g1.surface - g0.surface        # the plate's underside
        return boundary_displacement(y, dy, g0.surface - depth, d_mean)

    nan = float("nan")
    rows = []
    for top, bottom in zip(depths[:-1], depths[1:], strict=True):
        y0, y1 = g0.surface - bottom, g0.surface - top
        box = [(x0, x1, y0, y1)]
        u_top, u_bottom = u(top), u(bottom)
        own = gs.in_rectangles(moved["x_mm"], moved["y_mm"], box)
        strain = layer_strain(u_top, u_bottom, bottom - top)
        r0, r1 = g0.row(box), g1.row([(x0, x1, y0 + u_bottom, y1 + u_top)])
        if top == 0:
            dsv = plate_traction_kPa(c1, i1, (x0, x1)) - plate_traction_kPa(c0, i0, (x0, x1))
            sv0 = sv1 = sh1 = dsh = nan
        else:
            sv0, sv1, sh1 = r0["sigma_v_kPa"], r1["sigma_v_kPa"], r1["sigma_h_kPa"]
            dsv, dsh = sv1 - sv0, sh1 - r0["sigma_h_kPa"]
        rows.append({"top_mm": top, "bottom_mm": bottom, "discs": int(own.sum()),
                     "sigma_v_before_kPa": sv0, "d_sigma_v_kPa": dsv, "d_sigma_h_kPa": dsh,
                     "vertical_strain": strain, "modulus_MPa": secant_modulus(dsv, strain),
                     "coordination_before": r0["coordination"], "K_before": r0["K"] if top else nan,
                     "sigma_v_after_kPa": sv1, "sigma_h_after_kPa": sh1,
                     "mobilised_friction_deg": mobilised_friction_deg(sv1, sh1)})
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
    try:
        table = modulus_profile(a.before, a.after, a.layers, a.x_range)
    except ValueError as e:
        p.error(str(e))
    print(table.to_markdown(index=False, floatfmt=".4g"))
    if a.out:
        table.to_csv(a.out, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
