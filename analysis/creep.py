"""Creep under the held peak load (``foundation.py --creep-test``): how the settlement goes on.

    python -m analysis.creep results/.../creep.csv

A ground in equilibrium under the plate stops settling; a creeping one does not, and then the
settlement of a load cycle depends on how many steps the cycle lasts. The increments of
settlement over the hold are fitted by a power law in the time held.
"""
import argparse
import json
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


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.creep")
    ap.add_argument("creep_csv")
    a = ap.parse_args(argv)
    df = pd.read_csv(a.creep_csv)
    steps, w = df["hold_steps"].to_numpy(), df["settlement_mm"].to_numpy()
    try:
        amp, b, dw = creep_power_law(steps, w)
    except ValueError as err:
        sys.stderr.write("%s: %s\n" % (a.creep_csv, err))
        return 2
    print(json.dumps({"rows": len(df), "hold_steps": int(steps[-1]), "settlement_start_mm": float(w[0]),
                      "settlement_end_mm": float(w[-1]), "increment_mm": dw, "power_law_a": amp,
                      "power_law_b": b, "mm_per_decade_last": creep_rate_per_decade(steps, w)}, indent=1))


if __name__ == "__main__":
    sys.exit(main())
