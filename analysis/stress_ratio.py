"""Stress concentration ratio n = sigma_column / sigma_soil at the column head, per cycle (Table 2)."""
import numpy as np

from gesc.stress_ratio import increment_stress_ratio

PLATEAU_FRACTION = 0.2


def _plateau(series, fraction):
    """The finite values of the last ``fraction`` of the cycles (at least one), and that count."""
    values = series.to_numpy(dtype=float)
    k = max(1, int(round(fraction * len(values))))
    tail = values[-k:]
    return tail[np.isfinite(tail)], k


def limit_stress_ratio(history, fraction=PLATEAU_FRACTION):
    """The limit value the paper describes (n rises quickly, then tends to a limit).

    Taken as the mean of n over the last ``fraction`` of the cycles (at least one cycle), with
    the standard deviation over those cycles as its scatter. Returns (n, sd, cycles used).
    """
    tail, k = _plateau(history["stress_ratio"], fraction)
    if tail.size == 0:
        return float("nan"), float("nan"), k
    return float(np.mean(tail)), float(np.std(tail, ddof=1)) if tail.size > 1 else 0.0, k


def encasement_load_share(history, fraction=PLATEAU_FRACTION):
    """Fraction of the columns' vertical load carried by contacts of the encasement discs.

    The same cycles as ``limit_stress_ratio``: the mean of ``encasement_load_share`` over the last
    ``fraction`` of the cycles. A geotextile carries hoop tension, not vertical compression; in
    the 2D model the bonded chain is also a strut, and this is how much it carries that way.
    """
    tail, _ = _plateau(history["encasement_load_share"], fraction)
    return float(np.mean(tail)) if tail.size else float("nan")


def branch_stress_ratios(fine, history=None):
    """n of each recorded cycle's loading and unloading near the peak, from its fine record.

    ``fine``: fine.csv (the cycles of ``dem.fine_record_cycles``, the head stresses at each of its
    marks). Per cycle, the head stresses' increments over the upper half of the load: from the
    first mark at or above half the peak force to the peak (``n_loading``) and from the peak to
    the first mark at or below half the peak force after it (``n_unloading``), each
    (delta sigma_c) / (delta sigma_s). With the run's ``history`` (history.csv, its stresses at
    the end of each cycle, under zero load) also the lower halves: from the end of the cycle before
    to the loading's half-load mark (``n_loading_lower``; NaN for the first cycle, whose start is
    the build's) and from the unloading's half-load mark to the cycle's end
    (``n_unloading_lower``). The two halves of one cycle see the same ground at the same loads, so
    their difference is what the loading does and the unloading does not give back
    (docs/validation/cycles.md). Returns a DataFrame: cycle, the n, and the force range of each (N).
    Cycles without head stresses (staged cycles, a study without columns) give NaN.
    """
    import pandas as pd
    ends = {}
    if history is not None:
        ends = {int(r.cycle): (r.pile_stress_unloaded_kPa, r.soil_stress_unloaded_kPa) for r in history.itertuples()}
    nan2 = (float("nan"), float("nan"))
    rows = []
    for cycle, c in fine.groupby("cycle", sort=True):
        c = c.sort_values("step_in_cycle")
        f = c["plate_force_N"].to_numpy(dtype=float)
        sc, ss = c["pile_stress_kPa"].to_numpy(dtype=float), c["soil_stress_kPa"].to_numpy(dtype=float)
        k_peak = int(np.argmax(f))
        half = 0.5 * f[k_peak]
        up = [k for k in range(k_peak + 1) if f[k] >= half]
        down = [k for k in range(k_peak, len(f)) if f[k] <= half]
        k_lo = up[0] if up else k_peak
        k_hi = down[0] if down else k_peak
        row = {"cycle": int(cycle),
               "n_loading": float(increment_stress_ratio(sc[k_peak], ss[k_peak], sc[k_lo], ss[k_lo])),
               "n_unloading": float(increment_stress_ratio(sc[k_peak], ss[k_peak], sc[k_hi], ss[k_hi])),
               "loading_from_N": f[k_lo], "unloading_to_N": f[k_hi], "peak_N": f[k_peak]}
        if history is not None:
            start, end = ends.get(int(cycle) - 1, nan2), ends.get(int(cycle), nan2)
            row["n_loading_lower"] = float(increment_stress_ratio(sc[k_lo], ss[k_lo], *start))
            row["n_unloading_lower"] = float(increment_stress_ratio(sc[k_hi], ss[k_hi], *end))
        rows.append(row)
    return pd.DataFrame(rows)


def tangent_stress_ratio_by_tenth(rows):
    """The tangent n of a single loading tenth by tenth: the head stresses' increments from each row
    to the next (``single_loading.csv`` as a DataFrame: its ``start`` row at rest, the ``loading``
    rows at every tenth of the load, the ``unloading`` rows down from the peak), on the way up
    from rest and on the way down from the peak. A DataFrame of phase, load_fraction (at the end
    of the tenth) and n_tangent; validation.unit_cell's by-tenth n are the secants from rest and
    from the peak of the same rows."""
    import pandas as pd
    if rows.iloc[0]["phase"] != "start":
        raise ValueError("the single loading has no row at rest before the ramp (written before"
                         " 2026-12-22): rerun it")
    up = rows[rows["phase"].isin(("start", "loading"))]
    down = pd.concat([rows[rows["phase"] == "loading"].tail(1), rows[rows["phase"] == "unloading"]])
    out = []
    for phase, path in (("loading", up), ("unloading", down)):
        c, s_ = path["pile_stress_kPa"].to_numpy(dtype=float), path["soil_stress_kPa"].to_numpy(dtype=float)
        # up, each row over the one before; down, the one before over each row (the soil's stress falls)
        n = increment_stress_ratio(c[1:], s_[1:], c[:-1], s_[:-1]) if phase == "loading" else \
            increment_stress_ratio(c[:-1], s_[:-1], c[1:], s_[1:])
        out.append(pd.DataFrame({"phase": phase, "load_fraction": path["load_fraction"].to_numpy()[1:],
                                 "n_tangent": np.atleast_1d(n)}))
    return pd.concat(out, ignore_index=True)


def unloading_stress_ratio(history):
    """n of each cycle's unloading, (sigma_c,peak - sigma_c,unloaded) / (sigma_s,peak - sigma_s,unloaded):
    the head stresses' decrements from the load peak to the end of the cycle (zero load), per cycle
    (a numpy array). What a cycle gives back is its elastic part, which the plate's seating does not
    enter (docs/validation/cycles.md, n over the cycles)."""
    return increment_stress_ratio(history["pile_stress_kPa"], history["soil_stress_kPa"],
                                  history["pile_stress_unloaded_kPa"], history["soil_stress_unloaded_kPa"])


def main(argv=None):
    """python -m analysis.stress_ratio RUN [RUN ...] [--out CSV]: the n of each recorded cycle's
    loading and unloading near the peak, and over the lower half of the load
    (:func:`branch_stress_ratios`), from each run's fine.csv and history.csv; for a single
    loading's directory (single_loading.csv) its tangent n tenth by tenth
    (:func:`tangent_stress_ratio_by_tenth`)."""
    import argparse
    import os

    import pandas as pd
    p = argparse.ArgumentParser(prog="python -m analysis.stress_ratio", description="The n of each recorded cycle's loading and unloading near the peak, and over the lower"
                                " half of the load (with the run's history.csv); a single loading's tangent n"
                                " tenth by tenth.")
    p.add_argument("runs", nargs="+", help="run directories with a fine.csv (yade_scripts/load_case.py) or a"
                   " single_loading.csv (yade_scripts/single_loading.py)")
    p.add_argument("--out", help="write the table as CSV here too")
    args = p.parse_args(argv)
    tables = []
    for run in args.runs:
        single = os.path.join(run, "single_loading.csv")
        if os.path.exists(single):
            t = tangent_stress_ratio_by_tenth(pd.read_csv(single))
            t.insert(0, "run", run)
            tables.append(t)
            continue
        path = os.path.join(run, "fine.csv")
        if not os.path.exists(path):
            p.error("%s: no fine.csv (the cycles of dem.fine_record_cycles are recorded there) and no"
                    " single_loading.csv" % run)
        fine = pd.read_csv(path)
        if "pile_stress_kPa" not in fine:
            p.error("%s: its fine.csv has no head stresses (made before they were recorded): run it again" % run)
        hist = os.path.join(run, "history.csv")
        t = branch_stress_ratios(fine, pd.read_csv(hist) if os.path.exists(hist) else None)
        t.insert(0, "run", run)
        tables.append(t)
    table = pd.concat(tables, ignore_index=True)
    print(table.to_markdown(index=False, floatfmt=".3f"))
    if args.out:
        table.to_csv(args.out, index=False)


if __name__ == "__main__":
    main()
