"""Bulge profile of the encasement (Fig 6) and the equivalent radius of the bulging zone (Eqs 2-4).

From each chain particle's initial (cycle 0, after equilibration) and final position: the
outward lateral displacement (left side: x0 - x; right side: x - x0) against the initial
depth below the column head, averaged in depth bins over the columns under the plate.
The total width increase at a depth is the sum of both sides' outward displacements; that is
the y(x) of Eq 3 in the reading of theory.equivalent_radius.
"""
import math

import numpy as np
import pandas as pd

from gesc.units import MM
from theory.bulging import bulging_length, equivalent_radius


def bulge_profile(encasement, column_top_mm, bin_mm, cycle=None):
    """Binned lateral displacement against depth below the column head.

    encasement : the rows of encasement.csv; column_top_mm : y of the column head (mm);
    bin_mm : depth bin (mm); cycle : the cycle to compare with cycle 0 (default: the last).
    Returns a DataFrame: depth_mm (bin centre), left_mm, right_mm (outward, mean over the
    columns), widening_mm (left + right), n (particles in the bin).
    """
    sides = encasement[encasement["side"].isin(["left", "right"])]
    if sides.empty:
        raise ValueError("no left/right encasement particles: a control case has no bulge")
    last = cycle if cycle is not None else int(sides["cycle"].max())
    start = sides[sides["cycle"] == 0].set_index("id")
    end = sides[sides["cycle"] == last].set_index("id")
    common = start.index.intersection(end.index)
    s, e = start.loc[common], end.loc[common]
    outward = np.where(s["side"] == "left", s["x_mm"] - e["x_mm"], e["x_mm"] - s["x_mm"])
    depth = column_top_mm - s["y_mm"].to_numpy()
    df = pd.DataFrame({"depth_mm": depth, "side": s["side"].to_numpy(), "column": s["column"].to_numpy(),
                       "outward_mm": outward})
    edges = np.arange(0.0, df["depth_mm"].max() + bin_mm, bin_mm)
    df["bin"] = np.clip(np.digitize(df["depth_mm"], edges) - 1, 0, len(edges) - 2)
    per_side = df.groupby(["bin", "side"])["outward_mm"].mean().unstack("side")
    out = pd.DataFrame({"depth_mm": 0.5 * (edges[per_side.index] + edges[per_side.index + 1]),
                        "left_mm": per_side.get("left"), "right_mm": per_side.get("right")}).reset_index(drop=True)
    out["widening_mm"] = out["left_mm"].fillna(0) + out["right_mm"].fillna(0)
    out["n"] = df.groupby("bin").size().to_numpy()
    out["cycle"] = last
    return out


def maximum_bulge(profile):
    """(largest total widening in mm, its depth in mm)."""
    k = int(np.argmax(profile["widening_mm"].to_numpy()))
    return float(profile["widening_mm"].iloc[k]), float(profile["depth_mm"].iloc[k])


def fitted_equivalent_radius(profile, radius_mm, friction_angle_deg, length_mm):
    """(l0 in mm, r_e in mm): Brauns' l0 (Eq 2, capped at the column length) and r_e (Eqs 3-4).

    The profile is integrated over 0..l0 with the widening taken as 0 at the head.
    """
    l0 = min(bulging_length(radius_mm * MM, math.radians(friction_angle_deg)) / MM, length_mm)
    depth = np.concatenate([[0.0], profile["depth_mm"].to_numpy(), [l0]])
    widen = np.concatenate([[0.0], profile["widening_mm"].to_numpy(), [np.interp(l0, profile["depth_mm"],
                                                                                    profile["widening_mm"])]])
    order = np.argsort(depth, kind="stable")
    depth, widen = depth[order], widen[order]
    re = equivalent_radius(radius_mm * MM, depth * MM, widen * MM, l0 * MM) / MM
    return l0, re
