"""The state of the built ground by region: packing density, contacts and stresses where they matter.

    python -m analysis.ground_state RUN_DIR [RUN_DIR ...] [--out TABLE.csv]
    python -m analysis.ground_state RUN_DIR [RUN_DIR ...] --profile BAND_MM BIN_MM
    python -m analysis.ground_state RUN_DIR [RUN_DIR ...] --depth-profile LAYER_MM DEPTH_MM


RUN_DIR holds ``state_discs.csv``, ``state_contacts.csv`` and ``state.json``, written from a built
scene by ``yade_scripts/build_state.py --from-built FILE --out RUN_DIR`` (yade_scripts/state_dump.py).
Regions, all within the depth of the columns unless named otherwise:

- ``column``: the aggregate, |x - x_c| <= r (in the control, the sand in the same footprints);
- ``sand 0-1 d``, ``sand 1-2 d``, ``sand 2-4 d``, ``sand > 4 d``: the sand at that distance from the
  encased column's outer edge, |x - x_c| - (r + 2 r_g), in mean sand-grain diameters d (the
  control reads the same windows around the footprints of the study's widest and longest column);
- ``cushion``: the cushion layer under the plate, from the columns' heads to the plate's underside.

Per region: the area fraction measured in place (the discs rasterised onto a grid of a twentieth
of the smallest radius, clipped to the region: not the nominal value of the packing); the
mechanical coordination (rattlers excluded: discs with fewer than two force-carrying contacts,
removed until none is left, as is usual for frictional discs in 2D); the Love-Weber stresses
sigma_v, sigma_h (compression positive, over the contacts whose contact point lies in the region)
and K = sigma_h / sigma_v; and sigma_v of the overburden, rho_s phi g (surface - y), for a check.
"""
import argparse
import json
import math
import os
import sys

import numpy as np
import pandas as pd

from gesc import packing_state as ps

REGIONS = ("column", "sand 0-1 d", "sand 1-2 d", "sand 2-4 d", "sand > 4 d", "cushion")
STRIPS = {"sand 0-1 d": (0.0, 1.0), "sand 1-2 d": (1.0, 2.0), "sand 2-4 d": (2.0, 4.0)}
FORCE_FLOOR_N = 1e-9          # a contact carries force above this
SPRING_KINDS = ("spring", "tie")  # state_contacts.csv rows that are the membrane's, not contacts: in sigma only


class IncompleteState(RuntimeError):
    """A run directory without a complete state dump."""


def read_state(run_dir):
    """(discs, contacts, info) of a state dump: two DataFrames and the state.json dict."""
    path = os.path.join(run_dir, "state.json")
    if not os.path.exists(path):
        raise IncompleteState("%s has no state.json: dump it with yade_scripts/build_state.py" % run_dir)
    with open(path) as fh:
        info = json.load(fh)
    if not info.get("complete"):
        raise IncompleteState("%s/state.json does not say complete" % run_dir)
    discs = pd.read_csv(os.path.join(run_dir, "state_discs.csv"))
    contacts = pd.read_csv(os.path.join(run_dir, "state_contacts.csv"))
    return discs, contacts, info


def disc_mass_errors(discs, info):
    """Largest relative error of every disc's mass against rho pi r^2 t (its weight) and against that
    times its group's mass scale (its inertia); a disc built right has both near zero."""
    t = info["out_of_plane_thickness_mm"] * 1e-3
    rho = discs["material"].map(info["density_kg_m3"])
    scale = discs["material"].map(info["mass_scale"])
    own = rho * math.pi * (discs["r_mm"] * 1e-3) ** 2 * t
    weight = float((discs["weight_mass_kg"] / own - 1).abs().max())
    inertia = float((discs["mass_kg"] / (own * scale) - 1).abs().max())
    return weight, inertia


def column_geometry(info, reference=None):
    """(centres mm, r mm, outer half-width mm, y bottom mm, y top mm) of the columns, or of the
    ``reference`` (r, l) for the control."""
    r, l = info["column_radius_mm"], info["column_length_mm"]
    if r is None:
        if reference is None:
            raise ValueError("case %s has no column: give the reference column (r, l) to read its windows"
                             % info["case"])
        r, l = reference
    xs = info["column_x_mm"] or reference_centres(info)
    top = info["height_mm"] - info["cushion_thickness_mm"]
    return xs, r, r + 2 * info["encasement_radius_mm"], top - l, top


def mean_sand_diameter(info):
    """The sand's mean grain diameter d (mm): r_min + r_max, that of a uniform gradation of radii."""
    return sum(info["sand_radius_mm"])


def reference_centres(info):
    """The control's column centres: those of the column cases (state.json's reference_column_x_mm)."""
    if not info.get("reference_column_x_mm"):
        raise ValueError("state.json of %s lists no reference column centres" % info["case"])
    return info["reference_column_x_mm"]


def region_rectangles(info, reference=None):
    """{region: [(x0, x1, y0, y1), ...] in mm} (see the module docstring); ``> 4 d`` is what the
    other rectangles leave of the columns' depth range."""
    xs, r, edge, y0, y1 = column_geometry(info, reference)
    d = mean_sand_diameter(info)
    rects = {"column": [(xc - r, xc + r, y0, y1) for xc in xs]}
    for name, (a, b) in STRIPS.items():
        rects[name] = [box for xc in xs for box in ((xc - edge - b * d, xc - edge - a * d, y0, y1),
                                                    (xc + edge + a * d, xc + edge + b * d, y0, y1))]
    rects["sand > 4 d"] = _complement(xs, edge + 4 * d, 0.0, info["width_mm"], y0, y1)
    half = 0.5 * info["plate_width_mm"]
    surface = info.get("surface_mm", info["height_mm"])   # the plate's underside (older dumps: the box top)
    rects["cushion"] = [(info["plate_x_mm"] - half, info["plate_x_mm"] + half, y1, surface)]
    return rects


def _complement(xs, reach, x_min, x_max, y0, y1):
    """The parts of [x_min, x_max] x [y0, y1] farther than ``reach`` from every centre."""
    out, x = [], x_min
    for xc in sorted(xs):
        if xc - reach > x:
            out.append((x, xc - reach, y0, y1))
        x = max(x, xc + reach)
    if x < x_max:
        out.append((x, x_max, y0, y1))
    return out


def in_rectangles(x, y, rects):
    """Boolean mask of the points (x, y) (arrays, mm) inside any rectangle."""
    x, y = np.asarray(x), np.asarray(y)
    inside = np.zeros(x.shape, dtype=bool)
    for x0, x1, y0, y1 in rects:
        inside |= (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
    return inside


def force_contacts(discs, contacts):
    """Contacts per disc that carry force, with rattlers removed until none is left
    (gesc.packing_state.mechanical_contacts). Returns (contacts per disc, rattler mask), both
    indexed like ``discs``; a disc's contacts with walls and the plate count."""
    if "kind" in contacts:
        contacts = contacts[~contacts["kind"].isin(SPRING_KINDS)]      # a membrane spring or tie is no contact
    carrying = contacts[np.hypot(contacts["fx_N"], contacts["fy_N"]) > FORCE_FLOOR_N]
    index = {int(i): k for k, i in enumerate(discs["id"])}
    a = [index.get(int(i), -1) for i in carrying["id1"]]
    b = [index.get(int(i), -1) for i in carrying["id2"]]
    return ps.mechanical_contacts(len(discs), a, b)


def love_weber_stress(contacts, rects, area_mm2, thickness_mm):
    """(sigma_xx, sigma_yy) in kPa, compression positive: sum f l over the disc-disc contacts (and
    membrane springs) whose contact point lies in the rectangles, over the region's area times the
    thickness."""
    c = contacts[contacts["kind"].isin(("disc",) + SPRING_KINDS)]
    inside = in_rectangles(c["cx_mm"], c["cy_mm"], rects)
    c = c[inside]
    volume = area_mm2 * thickness_mm * 1e-9                       # m3
    sxx = float((c["fx_N"] * c["lx_mm"] * 1e-3).sum()) / volume
    syy = float((c["fy_N"] * c["ly_mm"] * 1e-3).sum()) / volume
    return sxx / 1e3, syy / 1e3


class Ground:
    """What every table reads of one state: the solid raster, the contacts per disc with rattlers
    removed, and the surface (the plate's underside; older dumps: the box top)."""

    def __init__(self, discs, contacts, info):
        self.discs, self.contacts, self.info = discs, contacts, info
        h = ps.GRID_FRACTION * info["sand_radius_mm"][0]
        self.grid, self.xc, self.yc = ps.solid_raster(discs["x_mm"], discs["y_mm"], discs["r_mm"], 0.0, 0.0,
                                                      info["width_mm"], info["height_mm"], h)
        self.count, self.rattler = force_contacts(discs, contacts)
        self.surface = info.get("surface_mm", info["height_mm"])

    def row(self, boxes):
        """The state of the ground in the rectangles ``boxes``: area fraction in place, rattlers,
        mechanical coordination, Love-Weber sigma_v, sigma_h, K and the overburden's sigma_v,
        rho_s phi g (surface - y) at the boxes' mean height."""
        info = self.info
        area = sum((x1 - x0) * (y1 - y0) for x0, x1, y0, y1 in boxes)
        own = in_rectangles(self.discs["x_mm"], self.discs["y_mm"], boxes)
        sxx, syy = love_weber_stress(self.contacts, boxes, area, info["out_of_plane_thickness_mm"])
        phi = ps.covered_fraction(self.grid, self.xc, self.yc, boxes)
        y_mid = sum(0.5 * (y0 + y1) * (x1 - x0) * (y1 - y0) for x0, x1, y0, y1 in boxes) / area if area else 0.0
        rho, g = info["density_kg_m3"]["sand"], info["gravity_m_per_s2"]
        return {
            "area_mm2": area, "discs": int(own.sum()), "area_fraction": phi,
            "rattler_fraction": float(self.rattler[own].mean()) if own.any() else float("nan"),
            "coordination": ps.coordination(self.count, self.rattler, own),
            "sigma_v_kPa": syy, "sigma_h_kPa": sxx, "K": sxx / syy if syy > 0 else float("nan"),
            "sigma_v_overburden_kPa": rho * phi * g * (self.surface - y_mid) * 1e-3 / 1e3,
        }


def region_table(discs, contacts, info, reference=None):
    """One row per region (:data:`REGIONS`): see the module docstring."""
    ground = Ground(discs, contacts, info)
    rects = region_rectangles(info, reference)
    return pd.DataFrame([dict({"case": info["case"], "region": name}, **ground.row(rects[name]))
                         for name in REGIONS])


def head_band_profile(contacts, info, band_mm, bin_mm):
    """sigma_v (kPa) across the model in the band of ``band_mm`` below the column-head level, in bins of
    ``bin_mm``: the Love-Weber average of each bin (the contacts whose contact point lies in it).
    Returns a DataFrame ``x_mm`` (bin centre), ``sigma_v_kPa``, ``contacts``."""
    top = info["height_mm"] - info["cushion_thickness_mm"]
    edges = np.arange(0.0, info["width_mm"] + 0.5 * bin_mm, bin_mm)
    rows = []
    for x0, x1 in zip(edges[:-1], edges[1:], strict=True):
        box = [(x0, x1, top - band_mm, top)]
        _, syy = love_weber_stress(contacts, box, (x1 - x0) * band_mm, info["out_of_plane_thickness_mm"])
        c = contacts[contacts["kind"] == "disc"]
        rows.append({"x_mm": 0.5 * (x0 + x1), "sigma_v_kPa": syy,
                     "contacts": int(in_rectangles(c["cx_mm"], c["cy_mm"], box).sum())})
    return pd.DataFrame(rows)


def plate_span(info):
    """(x0, x1), mm: the plate's extent across the box."""
    half = 0.5 * info["plate_width_mm"]
    return info["plate_x_mm"] - half, info["plate_x_mm"] + half


def depth_profile(discs, contacts, info, layer_mm, depth_mm):
    """The ground under the plate layer by layer from its surface down: one row per horizontal layer
    ``layer_mm`` thick (the last one cut at ``depth_mm`` and at the base), across the plate's width,
    with the columns (to their outer edge) taken out over their own depth range; the control keeps
    all its sand. Per layer, as in :func:`region_table`: the in-place area fraction, the mechanical
    coordination of the discs whose centre lies in it, the rattler fraction, sigma_v, sigma_h, K and
    the overburden's sigma_v.

    It separates what a free surface does to the layer at the top (discs with neighbours on one side)
    from what the low stress near the surface does over several grains."""
    ground = Ground(discs, contacts, info)
    x0, x1 = plate_span(info)
    surface = ground.surface
    if info["column_radius_mm"] is not None:
        xs, _, edge, col_bottom, col_top = column_geometry(info)
    else:
        xs, edge, col_bottom, col_top = [], 0.0, 0.0, 0.0
    d = mean_sand_diameter(info)
    rows = []
    top = 0.0
    while top < min(depth_mm, surface) - 1e-9:
        bottom = min(top + layer_mm, depth_mm, surface)
        y1, y0 = surface - top, surface - bottom
        boxes = []
        # the layer's parts beside the columns (cut out) and away from their depth (the full width)
        cuts = sorted({y0, y1} | {y for y in (col_bottom, col_top) if xs and y0 < y < y1})
        for lo, hi in zip(cuts[:-1], cuts[1:], strict=True):
            if xs and lo >= col_bottom - 1e-9 and hi <= col_top + 1e-9:
                boxes += _complement(xs, edge, x0, x1, lo, hi)
            else:
                boxes.append((x0, x1, lo, hi))
        rows.append(dict({"case": info["case"], "depth_top_mm": top, "depth_bottom_mm": bottom,
                          "depth_grains": 0.5 * (top + bottom) / d}, **ground.row(boxes)))
        top = bottom
    return pd.DataFrame(rows)


def reference_column(infos):
    """(r, l) in mm of the widest, then longest, column among the dumps: the control's windows."""
    cols = [(i["column_radius_mm"], i["column_length_mm"]) for i in infos if i["column_radius_mm"] is not None]
    return max(cols) if cols else None


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.ground_state", description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="directories with a state dump (yade_scripts/build_state.py)")
    ap.add_argument("--reference", nargs=2, type=float, metavar=("R_MM", "L_MM"),
                    help="the column whose windows the control reads (default: the widest, longest dumped)")
    ap.add_argument("--out", help="write the table as CSV here too")
    ap.add_argument("--profile", type=float, nargs=2, metavar=("BAND_MM", "BIN_MM"),
                    help="instead: sigma_v across the model in the band below the column heads, per bin")
    ap.add_argument("--depth-profile", type=float, nargs=2, metavar=("LAYER_MM", "DEPTH_MM"),
                    help="instead: the ground under the plate layer by layer, from its surface to DEPTH_MM")
    args = ap.parse_args(argv)
    try:
        states = [read_state(d) for d in args.runs]
    except IncompleteState as err:
        sys.stderr.write("%s\n" % err)
        return 2
    if args.profile:
        table = pd.concat([head_band_profile(c, i, *args.profile).assign(case=i["case"], run=d)
                           for (_, c, i), d in zip(states, args.runs, strict=True)], ignore_index=True)
        wide = table.pivot_table(index="x_mm", columns="run", values="sigma_v_kPa")
        if args.out:
            table.to_csv(args.out, index=False, float_format="%.6g")
        print(wide.to_string(float_format=lambda v: "%.2f" % v))
        return 0
    if args.depth_profile:
        layer, depth = args.depth_profile
        if not (layer > 0 and depth >= layer):
            sys.stderr.write("--depth-profile LAYER_MM DEPTH_MM: LAYER_MM > 0 and DEPTH_MM >= LAYER_MM, got %g %g\n"
                             % (layer, depth))
            return 2
        table = pd.concat([depth_profile(d, c, i, layer, depth).assign(run=r)
                           for (d, c, i), r in zip(states, args.runs, strict=True)], ignore_index=True)
        if args.out:
            table.to_csv(args.out, index=False, float_format="%.6g")
        print(table.to_markdown(index=False, floatfmt=".3f") if _has_tabulate() else table.to_string(index=False))
        return 0
    ref = tuple(args.reference) if args.reference else reference_column([s[2] for s in states])
    tables = []
    for discs, contacts, info in states:
        if info["column_radius_mm"] is None and ref is None:
            sys.stderr.write("%s: a control alone has no column windows; dump a column case beside it or give"
                             " --reference R_MM L_MM\n" % info["case"])
            return 2
        table = region_table(discs, contacts, info, ref)
        weight, inertia = disc_mass_errors(discs, info)
        table["mass_error"] = max(weight, inertia)
        table["column_build"] = info.get("column_build", "encased")
        tables.append(table)
    out = pd.concat(tables, ignore_index=True)
    if args.out:
        out.to_csv(args.out, index=False, float_format="%.6g")
    print(out.to_markdown(index=False, floatfmt=".3f") if _has_tabulate() else out.to_string(index=False))
    return 0


def _has_tabulate():
    try:
        import tabulate  # noqa: F401
        return True
    except ImportError:
        return False


if __name__ == "__main__":
    sys.exit(main())
