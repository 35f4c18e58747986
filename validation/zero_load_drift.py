"""The zero-load drift of built models, continued: does a build stay at rest under the plate's weight?

    python -m validation.zero_load_drift DIR_A DIR_B ... [--control A] [--window 1000] [--out FILE]

Each DIR is a ``creep_test.py --zero-load`` run on a saved build (``creep.csv``, ``creep.json``):
the plate's weight alone, at the loading's damping and frozen time step, for many of the build's
drift windows. The build itself checks one window, right after the plate is placed, at the
build's damping; this continues it. The table gives, per case, the drift over the first window,
the largest over any later window, the whole hold's, each as a ratio to the control's, and the
drift against a scale that matters, the control's first peak settlement (``--peak-mm``).
Settlement positive downward, mm.
"""
import argparse

import numpy as np
import pandas as pd

from analysis.dem_io import read_creep


def window_drifts(hold_steps, settlement_mm, window):
    """The plate's drift (mm, downward positive) over consecutive windows of ``window`` steps.

    ``hold_steps``, ``settlement_mm``: the rows of a zero-load hold, the settlement from the saved
    build's state (zero at the first window's start). Rows must fall
    on the windows' ends (creep.csv every CREEP_RECORD_EVERY steps, a divisor of ``window``).
    """
    s = np.asarray(hold_steps, dtype=int)
    w = np.asarray(settlement_mm, dtype=float)
    ends = {int(k): float(v) for k, v in zip(s, w, strict=True)}
    marks = [0] + [k for k in range(window, int(s.max()) + 1, window)]
    missing = [k for k in marks[1:] if k not in ends]
    if missing:
        raise ValueError("zero-load hold: no row at %d steps (window %d); rows every %s steps"
                         % (missing[0], window, sorted(set(np.diff(s)))))
    level = [0.0] + [ends[k] for k in marks[1:]]
    return np.diff(level)


def drift_row(run_dir, window):
    """One row of the table from a ``creep_test.py --zero-load`` directory (its case from creep.json)."""
    info, rows = read_creep(run_dir)
    if info.get("held_force_N", None) != 0.0:
        raise ValueError("%s: not a zero-load hold (creep_test.py --zero-load); held force %r"
                         % (run_dir, info.get("held_force_N")))
    # settlement from the build's state: the first window also holds the ramp's steps (zero force)
    d = window_drifts(rows["hold_steps"], rows["settlement_mm"].to_numpy(), window)
    return {"case": info["case"], "dt_s": info["dt_s"], "windows": len(d), "first_window_mm": d[0],
            "largest_later_window_mm": float(d[1:][np.argmax(np.abs(d[1:]))]) if len(d) > 1 else float("nan"),
            "whole_hold_mm": float(d.sum()), "unbalanced_force_end": float(rows["unbalanced_force"].iloc[-1])}


def drift_table(run_dirs, window, control="A", peak_mm=None):
    """DataFrame of :func:`drift_row` for the holds in ``run_dirs``, with each drift over the control's."""
    table = pd.DataFrame([drift_row(d, window) for d in run_dirs])
    if control in set(table["case"]):
        ref = table.set_index("case").loc[control]
        for col in ("first_window_mm", "whole_hold_mm"):
            table[col.replace("_mm", "_over_control")] = table[col] / ref[col] if ref[col] != 0 else float("nan")
    if peak_mm:
        table["whole_hold_over_peak"] = table["whole_hold_mm"] / peak_mm
    return table


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.zero_load_drift", description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="creep_test.py --zero-load output directories (each names its case in creep.json)")
    ap.add_argument("--window", type=int, default=1000, help="steps per drift window (the build's: 1000)")
    ap.add_argument("--control", default="A")
    ap.add_argument("--peak-mm", type=float, default=None, help="a settlement to compare the drift with (mm)")
    ap.add_argument("--out", default=None, help="write the table as CSV here too")
    a = ap.parse_args(argv)
    if a.window <= 0:
        ap.error("--window %d: must be > 0 steps" % a.window)
    table = drift_table(a.runs, a.window, a.control, a.peak_mm)
    print(table.to_markdown(index=False, floatfmt=".3g"))
    if a.out:
        table.to_csv(a.out, index=False)


if __name__ == "__main__":
    main()
