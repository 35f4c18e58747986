"""The cycles of several cases beside their control's: settlement against A and n, at the peak and on unloading.

    python -m validation.cycles_table --control A_DIR --run CASE DIR [--run CASE DIR ...] [--by-cycle CASE] [--out FILE]

Each DIR is a finished ``load_case.py`` run (``run.json``, ``history.csv``); all must be of one
deposit (scale and seed), count of cycles and model time per cycle, which is checked. ``--control``
is the pure-sand case's, whose n is its reading in the widest column's footprints. One row per case: the settlement at the first and the last peak, the
last against the control's, n at the peak (first → last cycle), n of the unloading (from each
cycle's peak to its end at zero load: :func:`analysis.stress_ratio.unloading_stress_ratio`; NaN for
a run recorded before the unloaded stresses were), both over the control's reading of the same
cycle, and the membrane's share of the columns' force. ``--by-cycle CASE``: instead, that case's n
cycle by cycle beside the control's. Settlements in mm.
"""
import argparse
import sys

import numpy as np
import pandas as pd

from analysis.case_summary import model_time_per_cycle
from analysis.dem_io import IncompleteRun, read_history, read_run
from analysis.settlement import final_settlement, first_peak_settlement, reduction_vs_control
from analysis.stress_ratio import unloading_stress_ratio


def read_cycles(run_dir):
    """(history, run.json) of one finished run."""
    return read_history(run_dir), read_run(run_dir)


def _cycle_time(run, label):
    """The model time per cycle of a continuous run (s); a run without one is refused."""
    try:
        return float(model_time_per_cycle(run))
    except (KeyError, TypeError) as err:
        raise ValueError("%s: its run.json gives no model time per cycle (a staged run, or one recorded"
                         " before it was kept): compare continuous runs at one rate" % label) from err


def check_control(control_run, label="--control"):
    """Refuse a control that has columns."""
    if control_run.get("columns", 0):
        raise ValueError("%s: case %s has %d columns: the control is the pure-sand case"
                         % (label, control_run.get("case"), control_run["columns"]))


def check_comparable(control_run, run, label):
    """Refuse to set beside the control a run of another case than its label, another deposit (seed,
    scale), another count of cycles or another model time per cycle (1 % apart)."""
    if run.get("case") != label:
        raise ValueError("--run %s: its run.json is of case %s" % (label, run.get("case")))
    for key in ("scale", "seed"):
        if run.get(key) != control_run.get(key):
            raise ValueError("%s: %s %s, the control's %s: compare runs of one deposit"
                             % (label, key, run.get(key), control_run.get(key)))
    if run["cycles"] != control_run["cycles"]:
        raise ValueError("%s: %d cycles, the control %d" % (label, run["cycles"], control_run["cycles"]))
    a, b = _cycle_time(control_run, "the control"), _cycle_time(run, label)
    if abs(b / a - 1.0) > 0.01:
        raise ValueError("%s: its model time per cycle (%.4g s) is not the control's (%.4g s): compare one"
                         " loading rate" % (label, b, a))


def by_cycle(control, column):
    """Per cycle: n at the peak and of the unloading of the column case and of the control, and the
    column's over the control's (two histories)."""
    table = pd.DataFrame({
        "cycle": column["cycle"],
        "n_peak": column["stress_ratio"].to_numpy(),
        "n_unloading": unloading_stress_ratio(column),
        "control_peak": control["stress_ratio"].to_numpy(),
        "control_unloading": unloading_stress_ratio(control),
    })
    table["over_control_peak"] = table["n_peak"] / table["control_peak"]
    table["over_control_unloading"] = table["n_unloading"] / table["control_unloading"]
    return table


def case_row(case, control, column):
    """One case's row (two histories: the control's, the case's)."""
    cycles = by_cycle(control, column)
    first, last = cycles.iloc[0], cycles.iloc[-1]
    w_first, w_last = first_peak_settlement(column), final_settlement(column)
    share = column["encasement_load_share"].to_numpy(dtype=float)
    return {
        "case": case, "cycles": len(column), "w_first_peak_mm": w_first, "w_last_peak_mm": w_last,
        "against_control_pct": -reduction_vs_control(w_last, final_settlement(control)),
        "n_peak_first": first["n_peak"], "n_peak_last": last["n_peak"],
        "n_unloading_first": first["n_unloading"], "n_unloading_last": last["n_unloading"],
        "over_control_peak_first": first["over_control_peak"], "over_control_peak_last": last["over_control_peak"],
        "over_control_unloading_first": first["over_control_unloading"],
        "over_control_unloading_last": last["over_control_unloading"],
        "membrane_share_first": share[0], "membrane_share_last": share[-1],
    }


def cycles_table(control_dir, runs):
    """DataFrame of :func:`case_row`, the control first, for [(case, dir)]."""
    control, control_run = read_cycles(control_dir)
    check_control(control_run)
    rows = [case_row(control_run["case"], control, control)]
    for case, run_dir in runs:
        column, run = read_cycles(run_dir)
        check_comparable(control_run, run, case)
        rows.append(case_row(case, control, column))
    table = pd.DataFrame(rows)
    first = table.index[0]            # the control: over itself and its membrane say nothing
    for c in table.columns:
        if c.startswith(("over_control", "membrane_share")) or c == "against_control_pct":
            table.loc[first, c] = np.nan
    return table


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.cycles_table", description=__doc__.split("\n")[0])
    ap.add_argument("--control", required=True, help="the pure-sand case's run directory")
    ap.add_argument("--run", nargs=2, action="append", default=[], metavar=("CASE", "DIR"),
                    help="a column case's run directory (repeat)")
    ap.add_argument("--by-cycle", metavar="CASE", help="instead: that case's n cycle by cycle beside the control's")
    ap.add_argument("--out", help="write the table as CSV here too")
    args = ap.parse_args(argv)
    try:
        if args.by_cycle:
            runs = dict(args.run)
            if args.by_cycle not in runs:
                sys.stderr.write("--by-cycle %s: no --run %s DIR given\n" % (args.by_cycle, args.by_cycle))
                return 2
            control, control_run = read_cycles(args.control)
            check_control(control_run)
            column, run = read_cycles(runs[args.by_cycle])
            check_comparable(control_run, run, args.by_cycle)
            table = by_cycle(control, column)
        else:
            table = cycles_table(args.control, args.run)
    except (IncompleteRun, ValueError) as err:
        sys.stderr.write("%s\n" % err)
        return 2
    if args.out:
        table.to_csv(args.out, index=False, float_format="%.6g")
    print(table.to_string(index=False, float_format=lambda v: "%.4f" % v))
    return 0


if __name__ == "__main__":
    sys.exit(main())
