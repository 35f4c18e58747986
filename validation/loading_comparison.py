"""Runs of one case under different loading settings, side by side: does the answer converge?

    python -m validation.loading_comparison RUN_DIR ... [--labels L ...] [--from-cycle 1] [--cycles N] [--csv FILE]

For each finished run: the peak settlement per cycle, the settlement accumulated from the peak
of ``--from-cycle`` to the last peak, the residual settlement, the steps per cycle, and each
against the run before it in the list (order the runs from the coarsest setting to the finest).
Runs of one cycle compare the first loading only (no accumulation).
A staged run's steps per cycle are its levels' (stages.csv), a continuous run's its count.
This is how the README's "The staged cycle" numbers are made.
"""
import argparse
import os
import sys

import pandas as pd

from analysis.dem_io import IncompleteRun, read_history, read_run, read_stages
from gesc.convergence import accumulated_settlement, relative_change


def change_pct(value, reference):
    """:func:`gesc.convergence.relative_change` in per cent (None where it is undefined, or where
    either value is missing)."""
    if value is None or reference is None:
        return None
    change = relative_change(value, reference)
    return None if change is None else 100.0 * change


def cycle_costs(run_dir, run):
    """Per cycle: (steps, levels not at rest). Staged runs: stages.csv's totals; continuous: the
    run's count and no levels (None)."""
    stages = read_stages(run_dir, run)
    if stages is not None:
        by_cycle = stages.groupby("cycle")
        return ([int(v) for v in by_cycle["level_steps"].sum()],
                [int((g["at_rest"] == 0).sum()) for _, g in by_cycle])
    return [int(run["steps_per_cycle"])] * int(run["cycles"]), None


def compare(run_dirs, labels, from_cycle, cycles=None):
    """One row per run: peaks, accumulation, changes against the row before.

    Every run must have the same number of cycles, or at least ``cycles`` (its first ``cycles``
    are compared).
    """
    rows = []
    for run_dir, label in zip(run_dirs, labels, strict=True):
        run, hist = read_run(run_dir), read_history(run_dir)
        if cycles is not None:
            if len(hist) < cycles:
                raise ValueError("%s has %d cycles: fewer than --cycles %d" % (run_dir, len(hist), cycles))
            hist = hist.iloc[:cycles]
        peaks = [float(v) for v in hist["settlement_peak_mm"]]
        steps, not_at_rest = cycle_costs(run_dir, run)
        steps = steps[:len(peaks)]
        row = {"label": label, "run": run_dir, "protocol": run.get("loading_protocol", "continuous"),
               "cycles": len(peaks), "first_peak_mm": peaks[0], "last_peak_mm": peaks[-1],
               # one cycle: the first loading only, nothing accumulated yet
               "accumulated_mm": accumulated_settlement(peaks, from_cycle) if len(peaks) > 1 else None,
               "last_residual_mm": float(hist["settlement_residual_mm"].iloc[-1]),
               "first_cycle_steps": steps[0], "mean_steps_per_cycle": sum(steps) / len(steps),
               "levels_not_at_rest": None if not_at_rest is None else sum(not_at_rest[:len(peaks)]),
               "peaks_mm": peaks}
        if rows:
            before = rows[-1]
            if before["cycles"] != row["cycles"]:
                raise ValueError("%s has %d cycles, %s %d: compare runs of the same length (or use"
                                 " --cycles)" % (run_dir, row["cycles"], before["run"], before["cycles"]))
            for key in ("first_peak_mm", "last_peak_mm", "accumulated_mm"):
                row[key.replace("_mm", "_change_pct")] = change_pct(row[key], before[key])
        rows.append(row)
    return rows


def first_loading(run_dirs, labels, tolerance_N=0.5):
    """The settlement at rest (mm) at the force levels of cycle 1's rise that all staged runs share.

    Returns (the shared forces in N, ascending; {label: [settlement at each]}); continuous runs
    (no levels) are left out. Forces match within ``tolerance_N``.
    """
    rises = {}
    for run_dir, label in zip(run_dirs, labels, strict=True):
        st = read_stages(run_dir, read_run(run_dir))
        if st is None:
            continue
        st = st[st["cycle"] == 1]
        peak_row = int(st["plate_force_N"].values.argmax())
        rises[label] = list(zip(st["plate_force_N"].iloc[:peak_row + 1], st["settlement_mm"].iloc[:peak_row + 1], strict=True))
    if not rises:
        return [], {}
    first = next(iter(rises.values()))
    shared = [f for f, _ in first
              if all(any(abs(f - g) <= tolerance_N for g, _ in rise) for rise in rises.values())]
    return shared, {label: [next(w for g, w in rise if abs(f - g) <= tolerance_N) for f in shared]
                    for label, rise in rises.items()}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.loading_comparison", description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="finished run directories of one case, coarsest setting first")
    ap.add_argument("--labels", nargs="+", default=None, help="a name for each run (default: the directory)")
    ap.add_argument("--from-cycle", type=int, default=1, help="accumulation from this cycle's peak (default 1)")
    ap.add_argument("--cycles", type=int, default=None, help="compare the first this many cycles of each run")
    ap.add_argument("--csv", default=None, help="write the table here too")
    ap.add_argument("--first-loading", action="store_true",
                    help="also the settlement at rest at the force levels of cycle 1 that all staged runs share")
    a = ap.parse_args(argv)
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        sys.stderr.write("--labels: %d names for %d runs\n" % (len(labels), len(a.runs)))
        return 2
    try:
        rows = compare(a.runs, labels, a.from_cycle, a.cycles)
        forces, curves = first_loading(a.runs, labels) if a.first_loading else ([], {})
    except (IncompleteRun, ValueError) as err:
        sys.stderr.write("loading comparison: %s\n" % err)
        return 2
    pct = lambda v: "" if v is None else " (%+.1f %%)" % v   # noqa: E731
    for r in rows:
        accumulated = ("accumulated from cycle %d %.3f mm%s" % (a.from_cycle, r["accumulated_mm"],
                                                               pct(r.get("accumulated_change_pct")))
                       if r["accumulated_mm"] is not None else "one cycle, nothing accumulated")
        print("%s [%s]: peaks %s mm; %s; first peak %.3f%s, last %.3f%s;"
              " residual %.3f mm; steps per cycle %d first, %.0f mean%s" % (
                  r["label"], r["protocol"], " ".join("%.3f" % p for p in r["peaks_mm"]), accumulated,
                  r["first_peak_mm"],
                  pct(r.get("first_peak_change_pct")), r["last_peak_mm"], pct(r.get("last_peak_change_pct")),
                  r["last_residual_mm"], r["first_cycle_steps"], r["mean_steps_per_cycle"],
                  "" if r["levels_not_at_rest"] is None else ", %d levels not at rest" % r["levels_not_at_rest"]))
    if a.first_loading:
        print("first loading, settlement at rest (mm) at the shared force levels %s N:" % (
            ", ".join("%.0f" % f for f in forces) or "(none)"))
        for label, ws in curves.items():
            print("  %s: %s" % (label, " ".join("%.3f" % w for w in ws)))
    if a.csv:
        pd.DataFrame([{k: v for k, v in r.items() if k != "peaks_mm"} for r in rows]).to_csv(a.csv, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
