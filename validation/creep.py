"""Creep under the held peak load (``yade_scripts/creep_test.py``): how the settlement goes on.

    python -m validation.creep results/.../creep.csv [--field [--bin-mm 10] [--csv FILE]]

A ground in equilibrium under the plate stops settling; a creeping one does not, and then the
settlement of a load cycle depends on how many steps the cycle lasts. The increments of
settlement over the hold are fitted by a power law in the time held. With ``--field`` the
discs' displacements (``creep_field.csv`` beside it) give the settlement profile with depth
under the plate, in the column footprints and in the soil between them, during the rise of the
load and during the hold: where the ground settles, and where it goes on settling.
"""
import argparse
import json
import os
import sys

import numpy as np
import pandas as pd


def creep_power_law(hold_steps, settlement_mm):
    """Fit w(s) - w(s0) = a (s - s0)^b over the hold, s in steps (any time unit fits the same b).

    s0 is the first row. Returns (a in mm per step^b, b, the settlement increment over the whole
    hold in mm). b near 0: the ground has stopped; b = 1: it settles at a constant rate.
    """
    s = np.asarray(hold_steps, dtype=float)
    w = np.asarray(settlement_mm, dtype=float)
    ds, dw = s[1:] - s[0], w[1:] - w[0]
    keep = (ds > 0) & (dw > 0)
    if keep.sum() < 3:
        raise ValueError("creep fit needs at least 3 rows with a positive settlement increment, got %d"
                         % keep.sum())
    b, log_a = np.polyfit(np.log(ds[keep]), np.log(dw[keep]), 1)
    return float(np.exp(log_a)), float(b), float(w[-1] - w[0])


def creep_rate_per_decade(hold_steps, settlement_mm):
    """Settlement per tenfold of the time held (mm): the slope of w against log10(s), last decade."""
    s = np.asarray(hold_steps, dtype=float)
    w = np.asarray(settlement_mm, dtype=float)
    last = s >= s[-1] / 10.0
    return float(np.polyfit(np.log10(s[last]), w[last], 1)[0])


def settlement_profile(field, geometry, bin_mm=10.0):
    """Mean settlement of the discs under the plate in layers of ``bin_mm`` from the surface, mm.

    ``field``: creep_field.csv (x_mm, y_mm before the load; dy_load_mm over the rise of the load,
    dy_hold_mm over the hold; y up). ``geometry``: creep.json's (surface_y_mm, plate_x_mm,
    plate_width_mm, column_x_mm, column_half_width_mm). Like settlement gauges at depth: a disc's
    settlement is its downward displacement; the zone is ``column`` within a column's footprint
    (|x - x_c| <= half width, cushion above it included), ``soil`` elsewhere under the plate.
    Discs outside the plate's width are left out. Returns one row per (layer, zone): depth_top_mm,
    depth_bottom_mm, zone, discs, load_mm, hold_mm.
    """
    if not bin_mm > 0:
        raise ValueError("bin_mm %r: must be > 0" % bin_mm)
    x, y = field["x_mm"].to_numpy(float), field["y_mm"].to_numpy(float)
    under = np.abs(x - geometry["plate_x_mm"]) <= geometry["plate_width_mm"] / 2.0
    in_column = np.zeros(len(x), dtype=bool)
    for xc in geometry.get("column_x_mm") or []:
        in_column |= np.abs(x - xc) <= geometry["column_half_width_mm"]
    depth = geometry["surface_y_mm"] - y
    layer = np.floor(np.clip(depth, 0.0, None) / bin_mm).astype(int)
    down_load, down_hold = -field["dy_load_mm"].to_numpy(float), -field["dy_hold_mm"].to_numpy(float)
    rows = []
    for k in np.unique(layer[under]):
        for zone, mask in (("column", in_column), ("soil", ~in_column)):
            pick = under & mask & (layer == k)
            if pick.any():
                rows.append({"depth_top_mm": k * bin_mm, "depth_bottom_mm": (k + 1) * bin_mm, "zone": zone,
                             "discs": int(pick.sum()),
                             "load_mm": float(down_load[pick].mean()), "hold_mm": float(down_hold[pick].mean())})
    return pd.DataFrame(rows, columns=["depth_top_mm", "depth_bottom_mm", "zone", "discs", "load_mm", "hold_mm"])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.creep")
    ap.add_argument("creep_csv")
    ap.add_argument("--field", action="store_true",
                    help="also the settlement profile with depth (creep_field.csv and creep.json beside creep_csv)")
    ap.add_argument("--bin-mm", type=float, default=10.0, help="layer thickness of the profile, mm (> 0)")
    ap.add_argument("--csv", default=None, help="write the profile here")
    a = ap.parse_args(argv)
    if not a.bin_mm > 0:
        ap.error("--bin-mm %r: must be > 0" % a.bin_mm)
    df = pd.read_csv(a.creep_csv)
    steps, w = df["hold_steps"].to_numpy(), df["settlement_mm"].to_numpy()
    status = 0
    try:
        amp, b, dw = creep_power_law(steps, w)
        print(json.dumps({"rows": len(df), "hold_steps": int(steps[-1]), "settlement_start_mm": float(w[0]),
                          "settlement_end_mm": float(w[-1]), "increment_mm": dw, "power_law_a": amp,
                          "power_law_b": b, "mm_per_decade_last": creep_rate_per_decade(steps, w)}, indent=1))
    except ValueError as err:             # a ground that stopped: no fit, but the profile still tells where
        sys.stderr.write("%s: %s\n" % (a.creep_csv, err))
        status = 2
    if a.field:
        here = os.path.dirname(os.path.abspath(a.creep_csv))
        with open(os.path.join(here, "creep.json")) as fh:
            info = json.load(fh)
        profile = settlement_profile(pd.read_csv(os.path.join(here, "creep_field.csv")), info["geometry"], a.bin_mm)
        if a.csv:
            profile.to_csv(a.csv, index=False, float_format="%.5f")
        print("settlement under the plate by layer (mm; plate: %.4f during the rise, %.4f during the hold)"
              % (info["settlement_rise_mm"], info["settlement_hold_mm"]))
        print(profile.to_string(index=False, float_format=lambda v: "%.4f" % v))
    return status


if __name__ == "__main__":
    sys.exit(main())
