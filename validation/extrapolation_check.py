"""Does the settlement law fitted to the first cycles predict the settlement after 1500?

The reduced scales run tens of cycles and the study extrapolates their peak settlement to the
paper's 1500 cycles with the power law of :func:`analysis.settlement.power_law_fit` (and the
logarithmic law of :func:`analysis.settlement.logarithmic_fit` beside it). This
check takes a run in which all cycles were simulated (``make validate-extrapolation``: the
smoke model, 1500 cycles), fits the law to its first ``fit_cycles`` cycles only, as the study
does, and compares the extrapolation with what the run then measured.

    python -m validation.extrapolation_check --run results/long/dem/A/seed1 --fit-cycles 10 20 50 150 \
        --target 1500 --out results/long/extrapolation_A.json --figure results/long/figures/extrapolation_A.png
"""
import argparse
import json
import os
import sys

import numpy as np

from analysis import settlement
from analysis.dem_io import read_history, read_history_so_far


def check(history, fit_cycles, target):
    """One row per fit length: prediction of both laws at ``target`` against the measured value."""
    last = int(history["cycle"].max())
    if target > last:
        raise ValueError("the run has %d cycles, fewer than the target %d" % (last, target))
    measured = float(history.loc[history["cycle"] == target, "settlement_peak_mm"].iloc[0])
    rows = []
    for k in fit_cycles:
        if k < 4 or k > last:
            raise ValueError("fit length %d: must be between 4 and the run's %d cycles" % (k, last))
        part = history[history["cycle"] <= k]
        w1, b, cov = settlement.power_law_fit(part)
        w, lo, hi = settlement.extrapolate(w1, b, cov, target)
        a, c = settlement.logarithmic_fit(part)
        w_log = a + c * np.log(target)
        rows.append({
            "fit_cycles": k, "target_cycles": target, "measured_mm": measured,
            "power_law_w1_mm": w1, "power_law_b": b, "power_law_mm": w, "power_law_lo_mm": lo,
            "power_law_hi_mm": hi, "power_law_error_pct": 100.0 * (w - measured) / measured,
            # (with a rounding allowance: an exact fit has a band of zero width)
            "measured_within_1sd": bool(lo * (1 - 1e-9) <= measured <= hi * (1 + 1e-9)),
            "log_law_a_mm": a, "log_law_c_mm": c, "log_law_mm": float(w_log),
            "log_law_error_pct": float(100.0 * (w_log - measured) / measured),
        })
    return rows


def figure(history, rows, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(history["cycle"], history["settlement_peak_mm"], color="k", lw=1.2, label="DEM, all cycles")
    n = np.logspace(0, np.log10(rows[0]["target_cycles"]), 200)
    for k, r in enumerate(rows):
        colour = "C%d" % k
        ax.plot(n, r["power_law_w1_mm"] * n ** r["power_law_b"], color=colour, ls="--",
                label="power law, fitted to cycles 2-%d" % r["fit_cycles"])
        ax.plot(n, r["log_law_a_mm"] + r["log_law_c_mm"] * np.log(n), color=colour, ls=":",
                label="a + c ln N, cycles 2-%d" % r["fit_cycles"])
    ax.set_xscale("log")
    ax.set_xlabel("load cycle N")
    ax.set_ylabel("plate settlement at the load peak (mm)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.extrapolation_check")
    ap.add_argument("--run", required=True, help="DEM run directory with history.csv")
    ap.add_argument("--fit-cycles", type=int, nargs="+", default=[10, 20, 50, 150])
    ap.add_argument("--target", type=int, default=None,
                    help="the cycle predicted (default 1500; with --so-far the last cycle recorded)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--figure", default=None)
    ap.add_argument("--so-far", action="store_true",
                    help="a run still going (or stopped): check against the last cycle recorded so far; the"
                         " JSON then says complete_run: false")
    a = ap.parse_args(argv)
    history = read_history_so_far(a.run) if a.so_far else read_history(a.run)
    target = a.target or (int(history["cycle"].max()) if a.so_far else 1500)
    try:
        rows = check(history, a.fit_cycles, target)
    except ValueError as err:
        sys.stderr.write("extrapolation check: %s\n" % err)
        return 2
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as fh:
        json.dump({"run": a.run, "complete_run": not a.so_far, "cycles_recorded": int(history["cycle"].max()),
                   "rows": rows}, fh, indent=1)
    for r in rows:
        print("fit to cycles 2-%d: power law %.3f mm (1 sd %.3f-%.3f; %+.1f %%), a + c ln N %.3f mm (%+.1f %%);"
              " measured at %d: %.3f mm" % (r["fit_cycles"], r["power_law_mm"], r["power_law_lo_mm"],
                                            r["power_law_hi_mm"], r["power_law_error_pct"], r["log_law_mm"],
                                            r["log_law_error_pct"], r["target_cycles"], r["measured_mm"]))
    if a.figure:
        figure(history, rows, a.figure, a.run + (" (cycles 1-%d so far)" % history["cycle"].max() if a.so_far else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
