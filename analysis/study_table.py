"""The per-case table of a finished study, as Markdown (the README's quick-scale table).

    python -m analysis.study_table results/quick

Reads table3.csv and, for the first seed of each case, dem/<case>/seed<k>/run.json and
analysis/<case>/seed<k>/summary.json; prints one row per case with what the
DEM issue asks for (final settlement, stress ratio, broken bonds, steps per cycle, wall time)
and the loading's inertial number.
"""
import glob
import json
import os
import sys

import pandas as pd


def _fmt(v, digits=2):
    if v is None or (isinstance(v, float) and v != v):
        return ""
    if isinstance(v, float):
        return "%.*f" % (digits, v)
    return str(v)


def study_table(results):
    t3 = pd.read_csv(os.path.join(results, "table3.csv")).set_index("case")
    rows, sources = [], {}
    for case in t3.index:
        runs = sorted(glob.glob(os.path.join(results, "dem", case, "seed*", "run.json")))
        if not runs:
            continue
        with open(runs[0]) as fh:
            run = json.load(fh)
        seed_dir = os.path.basename(os.path.dirname(runs[0]))
        with open(os.path.join(results, "analysis", case, seed_dir, "summary.json")) as fh:
            summ = json.load(fh)
        r = t3.loc[case]
        sources.setdefault(run.get("steps_per_cycle_source", "not recorded (run.json before session 18)"),
                           []).append(case)
        rows.append([case, _fmt(r["r_mm"], 1), _fmt(r["l_mm"], 0), _fmt(r["w_dem_mm"]), _fmt(summ.get("n_limit")),
                     _fmt(r["re_mm"]), str(run["broken_bonds"]), str(run["steps_per_cycle"]),
                     str(run["zero_load_drift_ok"]), _fmt(run["zero_load_drift_mm"], 4), "%.0f" % run["build_wall_s"],
                     "%.0f" % run["loading_wall_s"], "%.1e" % summ["loading_inertial_number"]
                     if summ.get("loading_inertial_number") else "", _fmt(r["w_theory_mm"]),
                     _fmt(r["w_dem_paper_mm"])])
    head = ["case", "r mm", "l mm", "w DEM mm (last peak)", "n DEM", "r_e mm", "broken bonds", "steps/cycle",
            "zero-load drift ok", "drift mm/window", "build s", "loading s", "I loading", "w theory mm",
            "w paper DEM mm"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    lines += ["", "steps per cycle from: " + "; ".join(
        "%s (%s)" % (source, ", ".join(cases)) for source, cases in sorted(sources.items()))]
    return "\n".join(lines) + "\n"


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        sys.stderr.write("usage: python -m analysis.study_table results/<scale>\n")
        return 2
    sys.stdout.write(study_table(argv[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
