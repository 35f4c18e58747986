"""Single loadings of the control and a column case at several resolutions, side by side.

    python -m analysis.resolution --run LABEL CONTROL_DIR COLUMN_DIR [--run ...] [--out FILE]

Each DIR is a ``single_loading.py`` output (``single_loading.json``) of one built model; give the
runs from the coarsest resolution to the finest. Per resolution: the time step and
the ramp, the peak settlement of both models and the column case's against the control's, the
stress ratio n at the peak of both (the control's read in the column case's footprints), the
settlement recovered on unloading, the plate's contacts at the peak and the ramp's largest
inertial number. Settlements in mm.
"""
import argparse

import pandas as pd

from analysis.dem_io import read_single_loading


def resolution_row(label, control, column):
    """One row from the two single_loading.json dicts of one resolution."""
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
    }


def resolution_table(runs):
    """DataFrame of :func:`resolution_row` for [(label, control_dir, column_dir)]."""
    return pd.DataFrame([resolution_row(label, read_single_loading(a), read_single_loading(b)) for label, a, b in runs])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.resolution", description=__doc__.split("\n")[0])
    ap.add_argument("--run", nargs=3, action="append", required=True, metavar=("LABEL", "CONTROL_DIR", "COLUMN_DIR"),
                    help="one resolution: its label and the two single loadings' directories")
    ap.add_argument("--out", default=None, help="write the table as CSV here too")
    a = ap.parse_args(argv)
    table = resolution_table(a.run)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    if a.out:
        table.to_csv(a.out, index=False)


if __name__ == "__main__":
    main()
