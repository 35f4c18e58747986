"""Single loadings of the control and a column case at several resolutions, side by side.

    python -m validation.resolution --run LABEL CONTROL_DIR COLUMN_DIR [--run ...] [--upper-from 0.3] [--out FILE]

Each DIR is a ``single_loading.py`` output (``single_loading.json``) of one built model; give the
runs from the coarsest resolution to the finest. Per resolution: the time step and the ramp, the
peak settlement of both models and the column case's against the control's, the stress ratio n
at the peak of both (the control's read in the column case's footprints), the settlement
recovered on unloading, the plate's contacts at the peak, the ramp's largest inertial number,
each build's zero-load drift in its last window (µm, downward positive: a deposit still sinking
under the plate's weight when the loading starts), the settlement of both at a tenth of the load
and that of the upper part of the load alone, from ``--upper-from`` (a fraction of the peak
force, 0.3 unless given) to the peak, of both and of the column case against the control. A
deposit whose surface gives way under the plate's first tenths settles several times the
elastic twin's at a tenth; what that adds to the peak is not in the upper part. Settlements in mm.
"""
import argparse

import numpy as np
import pandas as pd

from analysis.dem_io import read_single_loading, read_single_loading_tenths


def settlement_at_load_fraction(tenths, fraction):
    """The plate's settlement on the loading at ``fraction`` of the peak force (a tenth), mm, from
    a single loading's rows tenth by tenth (:func:`analysis.dem_io.read_single_loading_tenths`);
    None if there are none or that tenth is not among them."""
    if tenths is None:
        return None
    rows = tenths[tenths["phase"].isin(["start", "loading"])]
    at = rows[np.isclose(rows["load_fraction"], fraction, atol=1e-6)]
    return None if at.empty else float(at["settlement_peak_mm"].iloc[0])


def settlement_over_upper_load(tenths, from_fraction):
    """The plate's settlement on the loading from ``from_fraction`` of the peak force to the peak, mm
    (:func:`settlement_at_load_fraction` at both); None if either is not there."""
    at, peak = settlement_at_load_fraction(tenths, from_fraction), settlement_at_load_fraction(tenths, 1.0)
    return None if at is None or peak is None else peak - at


def resolution_row(label, control, column, upper=(None, None), tenth=(None, None)):
    """One row from the two single_loading.json dicts of one resolution; ``upper``: the two
    settlements over the upper part of the load (:func:`settlement_over_upper_load`), ``tenth``:
    the two at a tenth of it, if read."""
    if abs(control["ramp_time_s"] / column["ramp_time_s"] - 1.0) > 0.01:
        raise ValueError("%s: the control's ramp (%.4g s) and the column case's (%.4g s) differ: compare one"
                         " loading rate" % (label, control["ramp_time_s"], column["ramp_time_s"]))
    return {
        "resolution": label, "dt_control_s": control["dt_s"],
        "dt_column_s": column["dt_s"], "ramp_s": control["ramp_time_s"],
        "w_control_mm": control["settlement_peak_mm"], "w_column_mm": column["settlement_peak_mm"],
        "column_against_control_pct": 100.0 * (column["settlement_peak_mm"] / control["settlement_peak_mm"] - 1.0),
        "n_control": control["stress_ratio_peak"], "n_column": column["stress_ratio_peak"],
        "n_column_over_control": column["stress_ratio_peak"] / control["stress_ratio_peak"],
        "recovered_control_mm": control["settlement_recovered_mm"],
        "recovered_column_mm": column["settlement_recovered_mm"],
        "membrane_share": column.get("encasement_load_share_peak"),
        "plate_contacts": "%s, %s" % (control.get("plate_contacts_peak"), column.get("plate_contacts_peak")),
        "I_max": max(control["max_inertial_number"], column["max_inertial_number"]),
        "drift_control_um": _drift_um(control), "drift_column_um": _drift_um(column),
        "w_tenth_control_mm": tenth[0], "w_tenth_column_mm": tenth[1],
        "w_upper_control_mm": upper[0], "w_upper_column_mm": upper[1],
        "upper_column_against_control_pct": (100.0 * (upper[1] / upper[0] - 1.0)
                                             if None not in upper and upper[0] > 0 else None),
    }


def _drift_um(run):
    """The build's zero-load drift of a single_loading.json, in µm (None if it holds none)."""
    drift = run.get("zero_load_drift_mm")
    return None if drift is None else 1000.0 * drift


def resolution_table(runs, upper_from=0.3):
    """DataFrame of :func:`resolution_row` for [(label, control_dir, column_dir)], the upper part of
    the load from ``upper_from`` of the peak force."""
    rows = []
    for label, a, b in runs:
        control, column = read_single_loading(a), read_single_loading(b)
        tenths = (read_single_loading_tenths(a), read_single_loading_tenths(b))
        rows.append(resolution_row(label, control, column,
                                   tuple(settlement_over_upper_load(t, upper_from) for t in tenths),
                                   tuple(settlement_at_load_fraction(t, 0.1) for t in tenths)))
    return pd.DataFrame(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.resolution", description=__doc__.split("\n")[0])
    ap.add_argument("--run", nargs=3, action="append", required=True, metavar=("LABEL", "CONTROL_DIR", "COLUMN_DIR"),
                    help="one resolution: its label and the two single loadings' directories")
    ap.add_argument("--upper-from", type=float, default=0.3,
                    help="the upper part of the load starts at this fraction of the peak force, a tenth (default 0.3)")
    ap.add_argument("--out", default=None, help="write the table as CSV here too")
    a = ap.parse_args(argv)
    if not 0.0 <= a.upper_from < 1.0 or abs(10 * a.upper_from - round(10 * a.upper_from)) > 1e-6:
        ap.error("--upper-from = %g: must be a tenth of the load, 0 to 0.9" % a.upper_from)
    table = resolution_table(a.run, a.upper_from)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    if a.out:
        table.to_csv(a.out, index=False)


if __name__ == "__main__":
    main()
