"""The per-case table of a finished study, as Markdown (the README's quick-scale table).

    python -m validation.study_table results/quick

Reads table3.csv and, for the first seed of each case, dem/<case>/seed<k>/run.json and
analysis/<case>/seed<k>/summary.json; prints one row per case with what the
DEM study reports (final settlement, stress ratio, broken bonds, steps per cycle, wall time)
and the loading's inertial number, the settlement against the control's, and with the rate band the
run at twice the model time per cycle (its settlement, both accumulations, the 1500-cycle band). A study still running has no table3.csv yet: then the rows
are the cases whose summary.json exists, from it alone (the theory and the paper's DEM left blank).
"""
import glob
import json
import os
import sys

import pandas as pd

from analysis.dem_io import read_run, steps_per_cycle_source
from analysis.formatting import significant


def _fmt(v, digits=3):
    return significant(v, digits, missing="")


def summarised_cases(results):
    """The cases of ``results`` with a summary.json (of any seed), sorted."""
    return sorted({os.path.basename(os.path.dirname(os.path.dirname(p)))
                   for p in glob.glob(os.path.join(results, "analysis", "*", "seed*", "summary.json"))})


def study_table(results):
    table3 = os.path.join(results, "table3.csv")
    t3 = pd.read_csv(table3).set_index("case") if os.path.exists(table3) else None
    rows, sources = [], {}
    for case in (t3.index if t3 is not None else summarised_cases(results)):
        # the first seed with a summary (made from a finished run only; a run still going has none)
        summaries = sorted(glob.glob(os.path.join(results, "analysis", case, "seed*", "summary.json")))
        if not summaries:
            continue
        run = read_run(os.path.join(results, "dem", case, os.path.basename(os.path.dirname(summaries[0]))))
        with open(summaries[0]) as fh:
            summ = json.load(fh)
        r = t3.loc[case] if t3 is not None else {"r_mm": summ.get("r_mm"), "l_mm": summ.get("l_mm"),
                                                 "w_dem_mm": summ["w_dem_mm"], "re_mm": summ.get("re_mm")}
        r = {k: r.get(k) for k in ("r_mm", "l_mm", "w_dem_mm", "re_mm", "w_theory_mm", "w_dem_paper_mm",
                                   "reduction_vs_A_pct")}
        sources.setdefault(steps_per_cycle_source(run), []).append(case)
        against = r.get("reduction_vs_A_pct")
        band = (summ.get("w_1500_band_lo_mm"), summ.get("w_1500_band_hi_mm"))
        rows.append([case, _fmt(r["r_mm"]), _fmt(r["l_mm"]), _fmt(r["w_dem_mm"], 4),
                     "" if against is None or against != against or case == "A" else "%+.1f %%" % -against,
                     _fmt(summ.get("w_dem_2T_mm"), 4),
                     "; ".join(_fmt(summ.get(k), 4) for k in ("accumulated_mm", "accumulated_2T_mm") if k in summ),
                     "%s–%s" % (_fmt(band[0]), _fmt(band[1])) if None not in band else _fmt(summ.get("w_1500_mm"), 3),
                     _fmt(summ.get("n_limit")), _fmt(r["re_mm"]), str(run["broken_bonds"]), str(run["steps_per_cycle"]),
                     str(run["zero_load_drift_ok"]), _fmt(run["zero_load_drift_mm"]), "%.0f" % run["build_wall_s"],
                     "%.0f" % run["loading_wall_s"], "%.1e" % summ["loading_inertial_number"]
                     if summ.get("loading_inertial_number") else "", _fmt(r["w_theory_mm"], 4),
                     _fmt(r["w_dem_paper_mm"])])
    head = ["case", "r mm", "l mm", "w DEM mm (last peak)", "against A", "w at 2T mm",
            "accumulated after the first peak mm (T; 2T)", "w 1500 mm (band)", "n DEM", "r_e mm", "broken bonds",
            "steps/cycle", "zero-load drift ok", "drift mm/window", "build s", "loading s", "I loading",
            "w theory mm", "w paper DEM mm"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    lines += ["", "steps per cycle from: " + "; ".join(
        "%s (%s)" % (source, ", ".join(cases)) for source, cases in sorted(sources.items()))]
    if t3 is None:
        lines += ["", "%s not written yet (the study is still running): the cases summarised so far;"
                  " w theory and w paper DEM come with it" % table3]
    return "\n".join(lines) + "\n"


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        sys.stderr.write("usage: python -m validation.study_table results/<scale>\n")
        return 2
    if not os.path.exists(os.path.join(argv[0], "table3.csv")) and not summarised_cases(argv[0]):
        sys.stderr.write("%s: no table3.csv and no case summary (analysis/<case>/seed<k>/summary.json);"
                         " run the study first (make study)\n" % argv[0])
        return 2
    sys.stdout.write(study_table(argv[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
