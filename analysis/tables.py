"""Table 2 (stress ratio) and Table 3 (settlement, DEM against theory) with the design methods.

    python -m analysis.tables --config CFG --summaries S1.json S2.json ... --out-dir results/quick
"""
import argparse
import json
import math
import os
import sys

import numpy as np
import pandas as pd

from analysis.ensemble import ensemble
from analysis.settlement import reduction_vs_control
from gesc.calibration import with_measured_macro
from gesc.config import load_config
from gesc.units import MM
from theory import case_from_config, cyclic_ratio_fit, cyclic_ratio_from_control, settlement_terms, total_settlement
from theory.paper_data import TABLE2, TABLE3

TABLE2_COLUMNS = ["case", "r_mm", "l_mm", "n_dem", "n_dem_sd", "n_paper", "encasement_load_share"]
TABLE3_COLUMNS = ["case", "r_mm", "re_mm", "l_mm", "w_dem_mm", "w_theory_mm", "err_pct", "w_dem_paper_mm",
                  "w_theory_paper_mm", "reduction_vs_A_pct", "w_dem_sd_mm", "re_sd_mm", "n_dem", "w_theory_closed_mm",
                  "err_closed_pct", "w_priebe_mm", "priebe_n0", "w_balaam_booker_mm", "balaam_booker_ratio", "m",
                  "w_dem_1500_mm", "w_dem_1500_lo_mm", "w_dem_1500_hi_mm", "w_dem_1500_log_mm"]


def control_case(cfg):
    ctrl = [n for n, c in cfg["cases"].items() if c["column_radius_mm"] is None]
    return ctrl[0] if ctrl else None


def table2(cfg, ens):
    rows = []
    for _, r in ens.iterrows():
        rows.append({"case": r["case"], "r_mm": r["r_mm"], "l_mm": r["l_mm"], "n_dem": r["n_limit"],
                     "n_dem_sd": r["n_limit_sd"], "n_paper": TABLE2.get(r["case"], float("nan")),
                     "encasement_load_share": r.get("encasement_load_share", float("nan"))})
    return pd.DataFrame(rows, columns=TABLE2_COLUMNS)


def cyclic_ratio(cfg, ens, terms, route="numeric"):
    """m of Eq 1 as configured: a number, from the control case, or fitted (theory.cyclic_ratio_m)."""
    mode = cfg["theory"]["cyclic_ratio_m"]
    if not isinstance(mode, str):
        return float(mode), "config"
    if mode == "from_control":
        ctrl = ens[ens["case"] == control_case(cfg)].iloc[0]
        return cyclic_ratio_from_control(ctrl["w_dem_mm"], ctrl["w_first_peak_mm"]), "from_control"
    cols = [c for c in terms]
    w1 = [terms[c]["w1_%s_m" % route] for c in cols]
    rest = [terms[c]["w2_m"] + terms[c]["w3_m"] for c in cols]
    target = [float(ens[ens["case"] == c]["w_dem_mm"].iloc[0]) * MM for c in cols]
    return cyclic_ratio_fit(w1, rest, target), "fit"


def table3(cfg, ens):
    ctrl_name = control_case(cfg)
    ctrl = ens[ens["case"] == ctrl_name].iloc[0] if ctrl_name else None
    terms = {}
    for _, r in ens.iterrows():
        if r["case"] == ctrl_name or not np.isfinite(r.get("re_mm", float("nan"))):
            continue
        n = r["n_limit"] if np.isfinite(r["n_limit"]) and r["n_limit"] > 0 else 1.0
        terms[r["case"]] = settlement_terms(case_from_config(cfg, r["r_mm"], r["re_mm"], r["l_mm"], n),
                                            cfg["theory"]["numeric_segments"])
    m_num, how = cyclic_ratio(cfg, ens, terms, "numeric") if terms else (float("nan"), "none")
    m_closed, _ = cyclic_ratio(cfg, ens, terms, "closed") if terms and how == "fit" else (m_num, how)
    rows = []
    for _, r in ens.iterrows():
        case = r["case"]
        paper = TABLE3.get(case)
        row = {"case": case, "r_mm": r["r_mm"], "re_mm": r.get("re_mm"), "l_mm": r["l_mm"],
               "w_dem_mm": r["w_dem_mm"], "w_dem_sd_mm": r["w_dem_mm_sd"], "re_sd_mm": r.get("re_mm_sd"),
               "n_dem": r["n_limit"], "w_dem_paper_mm": paper[3] if paper else float("nan"),
               "w_theory_paper_mm": paper[4] if paper else float("nan"), "m": m_num,
               # power-law extrapolation of the DEM settlement to the paper's 1500 cycles (a fit)
               "w_dem_1500_mm": r.get("w_1500_mm"), "w_dem_1500_lo_mm": r.get("w_1500_lo_mm"),
               "w_dem_1500_hi_mm": r.get("w_1500_hi_mm"),
               # the logarithmic law a + c ln N beside it: the check at the long scale found either law
               # off by far more than the power law's band, depending on the case (README)
               "w_dem_1500_log_mm": r.get("w_1500_log_mm"),
               "reduction_vs_A_pct": reduction_vs_control(r["w_dem_mm"], ctrl["w_dem_mm"]) if ctrl is not None else float("nan")}
        if case in terms:
            t = terms[case]
            w = total_settlement(m_num, t["w1_numeric_m"], t["w2_m"], t["w3_m"]) / MM
            wc = total_settlement(m_closed, t["w1_closed_m"], t["w2_m"], t["w3_m"]) / MM
            row.update({"w_theory_mm": w, "err_pct": 100 * (w - r["w_dem_mm"]) / r["w_dem_mm"],
                        "w_theory_closed_mm": wc, "err_closed_pct": 100 * (wc - r["w_dem_mm"]) / r["w_dem_mm"],
                        "priebe_n0": t["priebe_n0"], "balaam_booker_ratio": t["balaam_booker_settlement_ratio"]})
            if ctrl is not None:
                row["w_priebe_mm"] = ctrl["w_dem_mm"] / t["priebe_n0"]
                row["w_balaam_booker_mm"] = ctrl["w_dem_mm"] * t["balaam_booker_settlement_ratio"]
        rows.append(row)
    meta = {"m": m_num, "m_closed": m_closed, "m_method": how, "load_model": cfg["theory"]["load_model"],
            "material_properties": cfg["theory"]["material_properties"],
            "materials": {k: {q: cfg["materials"][k].get(q) for q in ("youngs_modulus_MPa", "poisson_ratio",
                                                                      "friction_angle_deg")}
                          for k in ("sand", "aggregate")},
            "terms": terms}
    return pd.DataFrame(rows, columns=TABLE3_COLUMNS), meta


def to_markdown(df, digits=2):
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        cells = []
        for c in cols:
            v = r[c]
            if isinstance(v, (float, np.floating)):
                cells.append("" if not math.isfinite(v) else ("%.*f" % (digits, v)))
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.tables")
    ap.add_argument("--config", required=True)
    ap.add_argument("--summaries", nargs="+", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--materials", default=None,
                    help="material calibration directory (theory.material_properties: calibrated)")
    a = ap.parse_args(argv)
    cfg = load_config(a.config)
    if cfg["theory"]["material_properties"] == "calibrated":
        if not a.materials:
            raise SystemExit("theory.material_properties = calibrated needs --materials DIR")
        cfg = with_measured_macro(cfg, a.materials)
    summaries = []
    for p in a.summaries:
        with open(p) as fh:
            summaries.append(json.load(fh))
    ens = ensemble(summaries)
    os.makedirs(a.out_dir, exist_ok=True)
    ens.to_csv(os.path.join(a.out_dir, "cases.csv"), index=False)
    t2 = table2(cfg, ens)
    t3, meta = table3(cfg, ens)
    for name, df in (("table2", t2), ("table3", t3)):
        df.to_csv(os.path.join(a.out_dir, name + ".csv"), index=False)
        with open(os.path.join(a.out_dir, name + ".md"), "w") as fh:
            fh.write(to_markdown(df))
    with open(os.path.join(a.out_dir, "theory.json"), "w") as fh:
        json.dump(meta, fh, indent=1, sort_keys=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
