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


def encasement_from_states(before, after):
    """Rows like encasement.csv (cycle 0: ``before``, cycle 1: ``after``) from two state dumps
    (analysis.ground_state.read_state tuples) of one build: the membrane's discs (those its springs
    link) or the chain's (material ``encasement``). Side: ``bottom`` for a disc below the column's
    base plus a mean sand radius, else ``left`` or ``right`` of its column's centre."""
    discs, contacts, info = before
    springs = contacts[contacts["kind"] == "spring"]
    ids = set(springs["id1"]) | set(springs["id2"]) if len(springs) else \
        set(discs.loc[discs["material"] == "encasement", "id"])
    if not ids:
        raise ValueError("the dump has no encasement: a control case has no bulge")
    top = info["height_mm"] - info["cushion_thickness_mm"]
    base = top - info["column_length_mm"] + 0.5 * sum(info["sand_radius_mm"])
    xs = np.asarray(info["column_x_mm"])
    rows = []
    for cycle, (d, _, _) in enumerate((before, after)):
        d = d[d["id"].isin(ids)].set_index("id")
        start = discs[discs["id"].isin(ids)].set_index("id").loc[d.index]
        column = np.abs(start["x_mm"].to_numpy()[:, None] - xs[None, :]).argmin(axis=1)
        side = np.where(start["y_mm"] < base, "bottom", np.where(start["x_mm"] < xs[column], "left", "right"))
        rows.append(pd.DataFrame({"cycle": cycle, "id": d.index, "column": column, "side": side,
                                  "x_mm": d["x_mm"].to_numpy(), "y_mm": d["y_mm"].to_numpy()}))
    return pd.concat(rows, ignore_index=True)


def hoop_tie_pressure(contacts, info):
    """The radial pressure of the hoop ties (``columns.hoop: ties``) in a state dump, kPa: their tension,
    summed over every column, over the columns' sides (count x column length x out-of-plane
    thickness). A tie's tension is its force on body 2 along the branch from body 2 to body 1
    (state_contacts.csv: kind ``tie``); compression counts negative. Returns (pressure in kPa,
    ties, ties in compression); (nan, 0, 0) without ties."""
    ties = contacts[contacts["kind"] == "tie"]
    if ties.empty:
        return float("nan"), 0, 0
    length = np.hypot(ties["lx_mm"], ties["ly_mm"])
    tension = -(ties["fx_N"] * ties["lx_mm"] + ties["fy_N"] * ties["ly_mm"]) / length
    side = len(info["column_x_mm"]) * info["column_length_mm"] * MM * info["out_of_plane_thickness_mm"] * MM
    return float(tension.sum() / side / 1000.0), len(ties), int((tension < 0).sum())


def main(argv=None):
    import argparse
    from analysis.ground_state import read_state
    ap = argparse.ArgumentParser(prog="python -m analysis.bulge", description="The encasement's bulge between two state "
                                 "dumps of one build (the built scene and, e.g., single_loading.py's at_peak/)")
    ap.add_argument("before", help="state dump of the built scene (yade_scripts/build_state.py)")
    ap.add_argument("after", help="a later state dump of the same build")
    ap.add_argument("--bin-mm", type=float, default=10.0, help="depth bin, mm (default 10)")
    ap.add_argument("--config", default="config.yaml", help="the config whose phi_a sets Brauns' l0 (default config.yaml)")
    a = ap.parse_args(argv)
    before, after = read_state(a.before), read_state(a.after)
    info = before[2]
    profile = bulge_profile(encasement_from_states(before, after), info["height_mm"] - info["cushion_thickness_mm"],
                            a.bin_mm)
    widening, depth = maximum_bulge(profile)
    from gesc.config import load_config
    phi = load_config(a.config, info["scale"])["materials"]["aggregate"]["friction_angle_deg"]
    l0, re = fitted_equivalent_radius(profile, info["column_radius_mm"], phi, info["column_length_mm"])
    print(profile.to_markdown(index=False, floatfmt=".4f"))
    print("largest widening %.4f mm at %.0f mm below the head; r_e - r = %.4f mm over l0 = %.0f mm (phi_a %.0f deg)"
          % (widening, depth, re - info["column_radius_mm"], l0, phi))
    print("mean widening over the depth bins %.5f mm" % profile["widening_mm"].mean())
    for name, (_, contacts, state_info) in (("before", before), ("after", after)):
        p, n, compressed = hoop_tie_pressure(contacts, state_info)
        if n:
            print("hoop ties %s: %d (%d in compression), radial pressure %.3f kPa" % (name, n, compressed, p))


if __name__ == "__main__":
    main()
