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

from analysis.formatting import significant
from analysis.ensemble import ensemble
from analysis.settlement import reduction_vs_control
from gesc.calibration import with_measured_macro
from gesc.config import load_config
from gesc.units import MM
from theory import (case_from_config, cyclic_ratio_fit, cyclic_ratio_from_control, cyclic_ratio_giving_back,
                    settlement_terms, total_settlement)
from theory.paper_data import TABLE2, TABLE3

TABLE2_COLUMNS = ["case", "r_mm", "l_mm", "n_dem", "n_dem_sd", "n_paper", "encasement_load_share", "n_dem_over_control"]
TABLE3_COLUMNS = ["case", "r_mm", "re_mm", "l_mm", "w_dem_mm", "w_theory_mm", "err_pct", "w_dem_paper_mm",
                  "w_theory_paper_mm", "reduction_vs_A_pct", "w_dem_sd_mm", "re_sd_mm", "n_dem", "w_theory_closed_mm",
                  "err_closed_pct", "w_theory_as_printed_mm", "err_as_printed_pct", "w_elastic_theory_mm",
                  "w_priebe_mm", "priebe_n0", "w_balaam_booker_mm", "balaam_booker_ratio", "m", "m_closed",
                  "m_as_printed", "w_dem_1500_mm", "w_dem_1500_lo_mm", "w_dem_1500_hi_mm", "w_dem_1500_log_mm",
                  "cycle_model_time_s", "accumulated_mm", "accumulated_2T_mm", "w_dem_2T_mm", "w_dem_1500_2T_mm",
                  "w_dem_1500_band_lo_mm", "w_dem_1500_band_hi_mm", "rate_band"]


def _is_number(v):
    try:
        return math.isfinite(float(v))
    except (TypeError, ValueError):
        return False


def control_case(cfg):
    ctrl = [n for n, c in cfg["cases"].items() if c["column_radius_mm"] is None]
    return ctrl[0] if ctrl else None


def table2(cfg, ens):
    """Table 2: each case's n (the mean of its last cycles' readings), the paper's, the encasement's
    share, and n over the control's own reading in the widest column's footprints
    (``n_dem_over_control``): at the reduced scales the plain ground's force network alone gives
    those footprints an n away from 1, and the ratio takes it out (exactly for the widest column,
    approximately for the narrower ones, read over their own footprints)."""
    ctrl_name = control_case(cfg)
    ctrl = ens[ens["case"] == ctrl_name] if ctrl_name else None
    n_ctrl = float(ctrl["n_limit"].iloc[0]) if ctrl is not None and len(ctrl) else float("nan")
    rows = []
    for _, r in ens.iterrows():
        rows.append({"case": r["case"], "r_mm": r["r_mm"], "l_mm": r["l_mm"], "n_dem": r["n_limit"],
                     "n_dem_sd": r["n_limit_sd"], "n_paper": TABLE2.get(r["case"], float("nan")),
                     "encasement_load_share": r.get("encasement_load_share", float("nan")),
                     "n_dem_over_control": r["n_limit"] / n_ctrl if n_ctrl and math.isfinite(n_ctrl) and n_ctrl > 0
                     else float("nan")})
    return pd.DataFrame(rows, columns=TABLE2_COLUMNS)


def with_reading(cfg, reading):
    """cfg with ``theory.reading`` set (theory/readings.py)."""
    return dict(cfg, theory=dict(cfg["theory"], reading=reading))


def column_terms(cfg, ens, ctrl_name, routes=("numeric", "closed")):
    """{case: settlement_terms} of every column case with a measured r_e, n from its DEM run."""
    terms = {}
    for _, r in ens.iterrows():
        if r["case"] == ctrl_name or not np.isfinite(r.get("re_mm", float("nan"))):
            continue
        n = r["n_limit"] if np.isfinite(r["n_limit"]) and r["n_limit"] > 0 else 1.0
        terms[r["case"]] = settlement_terms(case_from_config(cfg, r["r_mm"], r["re_mm"], r["l_mm"], n),
                                            cfg["theory"]["numeric_segments"], routes)
    return terms


def control_terms(cfg, routes=("numeric", "closed")):
    """The theory's elastic terms of the unreinforced ground: the widest, then longest, column of the
    study made of the soil (E, nu of the sand), n = 1, no bulge (r_e = r). Its w1 + w2 + w3 is the
    control's elastic settlement in the theory (at the quick scale close to the elastic twin's)."""
    cols = [(c["column_radius_mm"], c["column_length_mm"]) for c in cfg["cases"].values()
            if c["column_radius_mm"] is not None]
    r, l = max(cols)
    soil = dict(cfg["materials"]["aggregate"], youngs_modulus_MPa=cfg["materials"]["sand"]["youngs_modulus_MPa"],
                poisson_ratio=cfg["materials"]["sand"]["poisson_ratio"])
    c = dict(cfg, materials=dict(cfg["materials"], aggregate=soil))
    return settlement_terms(case_from_config(c, r, r, l, 1.0), cfg["theory"]["numeric_segments"], routes)


def elastic_settlement(terms, route="numeric"):
    """w1 + w2 + w3 (m) of one case's settlement_terms by ``route``: Eq 1 at m = 1."""
    return total_settlement(1.0, terms["w1_%s_m" % route], terms["w2_m"], terms["w3_m"])


def cyclic_ratio(cfg, ens, terms, route="numeric", control=None):
    """m of Eq 1 as configured: a number, from the control case, or fitted (theory.cyclic_ratio_m).

    ``control``: :func:`control_terms` (from_control: the control's settlement after the last cycle
    over its elastic settlement in the theory, theory.settlement.cyclic_ratio_from_control)."""
    mode = cfg["theory"]["cyclic_ratio_m"]
    if not isinstance(mode, str):
        return float(mode), "config"
    if mode == "from_control":
        ctrl = ens[ens["case"] == control_case(cfg)].iloc[0]
        control = control if control is not None else control_terms(cfg, (route,))
        return cyclic_ratio_from_control(ctrl["w_dem_mm"] * MM, elastic_settlement(control, route)), "from_control"
    cols = [c for c in terms]
    w1 = [terms[c]["w1_%s_m" % route] for c in cols]
    rest = [terms[c]["w2_m"] + terms[c]["w3_m"] for c in cols]
    target = [float(ens[ens["case"] == c]["w_dem_mm"].iloc[0]) * MM for c in cols]
    return cyclic_ratio_fit(w1, rest, target), "fit"


def table3(cfg, ens):
    """Table 3: each case's DEM settlement against the theory of Eq 1 with the DEM's n and r_e.

    The configured reading (``theory.reading``) by both routes (numeric: w_theory_mm; closed:
    w_theory_closed_mm) and the ``as_printed`` reading by the closed forms it is a reading of
    (w_theory_as_printed_mm), each with its own m (theory.cyclic_ratio_m). Priebe and Balaam &
    Booker beside them, scaled from the control's DEM settlement.
    """
    ctrl_name = control_case(cfg)
    ctrl = ens[ens["case"] == ctrl_name].iloc[0] if ctrl_name else None
    printed = with_reading(cfg, "as_printed")
    terms = column_terms(cfg, ens, ctrl_name)
    terms_printed = column_terms(printed, ens, ctrl_name, ("closed",))
    from_control = cfg["theory"]["cyclic_ratio_m"] == "from_control"
    ctrl_terms = control_terms(cfg) if terms and from_control else None
    ctrl_printed = control_terms(printed, ("closed",)) if terms and from_control else None
    m_num, how = cyclic_ratio(cfg, ens, terms, "numeric", ctrl_terms) if terms else (float("nan"), "none")
    m_closed, _ = cyclic_ratio(cfg, ens, terms, "closed", ctrl_terms) if terms and how != "config" else (m_num, how)
    m_printed, _ = (cyclic_ratio(printed, ens, terms_printed, "closed", ctrl_printed) if terms and how != "config"
                    else (m_num, how))
    rows = []
    for _, r in ens.iterrows():
        case = r["case"]
        paper = TABLE3.get(case)
        row = {"case": case, "r_mm": r["r_mm"], "re_mm": r.get("re_mm"), "l_mm": r["l_mm"],
               "w_dem_mm": r["w_dem_mm"], "w_dem_sd_mm": r["w_dem_mm_sd"], "re_sd_mm": r.get("re_mm_sd"),
               "n_dem": r["n_limit"], "w_dem_paper_mm": paper[3] if paper else float("nan"),
               "w_theory_paper_mm": paper[4] if paper else float("nan"), "m": m_num, "m_closed": m_closed,
               "m_as_printed": m_printed,
               # power-law extrapolation of the DEM settlement to the paper's 1500 cycles (a fit)
               "w_dem_1500_mm": r.get("w_1500_mm"), "w_dem_1500_lo_mm": r.get("w_1500_lo_mm"),
               "w_dem_1500_hi_mm": r.get("w_1500_hi_mm"),
               # the logarithmic law a + c ln N beside it: the check at the long scale found either law
               # off by far more than the power law's band, depending on the case (README)
               "w_dem_1500_log_mm": r.get("w_1500_log_mm"),
               # the rate band: the same case at twice the model time per cycle (dem.rate_band)
               "cycle_model_time_s": r.get("cycle_model_time_s"), "accumulated_mm": r.get("accumulated_mm"),
               "accumulated_2T_mm": r.get("accumulated_2T_mm"), "w_dem_2T_mm": r.get("w_dem_2T_mm"),
               "w_dem_1500_2T_mm": r.get("w_1500_2T_mm"), "w_dem_1500_band_lo_mm": r.get("w_1500_band_lo_mm"),
               "w_dem_1500_band_hi_mm": r.get("w_1500_band_hi_mm"),
               "rate_band": "yes" if _is_number(r.get("w_dem_2T_mm")) else "no",
               "reduction_vs_A_pct": reduction_vs_control(r["w_dem_mm"], ctrl["w_dem_mm"]) if ctrl is not None else float("nan")}
        if case == ctrl_name and ctrl_terms is not None:
            row["w_elastic_theory_mm"] = elastic_settlement(ctrl_terms) / MM
        if case in terms:
            t, tp = terms[case], terms_printed[case]
            w = total_settlement(m_num, t["w1_numeric_m"], t["w2_m"], t["w3_m"]) / MM
            wc = total_settlement(m_closed, t["w1_closed_m"], t["w2_m"], t["w3_m"]) / MM
            wp = total_settlement(m_printed, tp["w1_closed_m"], tp["w2_m"], tp["w3_m"]) / MM
            row.update({"w_theory_mm": w, "err_pct": 100 * (w - r["w_dem_mm"]) / r["w_dem_mm"],
                        "w_theory_closed_mm": wc, "err_closed_pct": 100 * (wc - r["w_dem_mm"]) / r["w_dem_mm"],
                        "w_theory_as_printed_mm": wp, "err_as_printed_pct": 100 * (wp - r["w_dem_mm"]) / r["w_dem_mm"],
                        "w_elastic_theory_mm": elastic_settlement(t) / MM,
                        "priebe_n0": t["priebe_n0"], "balaam_booker_ratio": t["balaam_booker_settlement_ratio"]})
            if ctrl is not None:
                row["w_priebe_mm"] = ctrl["w_dem_mm"] / t["priebe_n0"]
                row["w_balaam_booker_mm"] = ctrl["w_dem_mm"] * t["balaam_booker_settlement_ratio"]
        rows.append(row)
    # beside it, the m with which Eq 1 would give back the control exactly, (w_A - w2 - w3) / w1
    m_eq1 = (cyclic_ratio_giving_back(ctrl["w_dem_mm"] * MM, ctrl_terms["w1_numeric_m"], ctrl_terms["w2_m"],
                                      ctrl_terms["w3_m"]) if ctrl_terms is not None else float("nan"))
    meta = {"m": m_num, "m_closed": m_closed, "m_as_printed": m_printed, "m_method": how,
            "m_giving_back_the_control": m_eq1,
            "load_model": cfg["theory"]["load_model"], "reading": cfg["theory"].get("reading", "consistent"),
            "material_properties": cfg["theory"]["material_properties"],
            "materials": {k: {q: cfg["materials"][k].get(q) for q in ("youngs_modulus_MPa", "poisson_ratio",
                                                                      "friction_angle_deg")}
                          for k in ("sand", "aggregate")},
            "control_elastic_terms": ctrl_terms, "control_elastic_terms_as_printed": ctrl_printed,
            "terms": terms, "terms_as_printed": terms_printed}
    return pd.DataFrame(rows, columns=TABLE3_COLUMNS), meta


# The few columns a reader compares, in the Markdown tables (the CSVs keep every column): the
# DEM's settlement and n, against the control, the theory (the paper's reading and as printed),
# the paper's values and the 1500-cycle band.
READER_COLUMNS = {
    "table2": ["case", "r_mm", "l_mm", "n_dem", "n_dem_over_control", "encasement_load_share", "n_paper"],
    "table3": ["case", "r_mm", "l_mm", "w_dem_mm", "reduction_vs_A_pct", "w_theory_mm", "w_theory_as_printed_mm",
               "w_dem_paper_mm", "w_theory_paper_mm", "rate_band", "w_dem_1500_band_lo_mm", "w_dem_1500_band_hi_mm"],
}


def to_markdown(df, columns=None, digits=4):
    """``df`` as a Markdown table of ``columns`` (those present; all when None), every number to
    ``digits`` significant digits, a missing one blank."""
    cols = [c for c in (columns or df.columns) if c in df.columns]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(significant(r[c], digits, missing="") for c in cols) + " |")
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
            fh.write(to_markdown(df, READER_COLUMNS[name]))
    with open(os.path.join(a.out_dir, "theory.json"), "w") as fh:
        json.dump(meta, fh, indent=1, sort_keys=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
