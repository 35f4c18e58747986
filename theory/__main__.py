"""Command line: ``python -m theory paper`` recomputes the theory column of the paper's Table 3.

Inputs are the paper's own published numbers (r, r_e, l of Table 3; n of Table 2) and the
material constants of config.yaml (§2.2). m of Eq 1 is never given in the paper, so it is
fitted, one value per column of the table (reading and route), by least squares against the
paper's theory column; the comparison therefore tests the shape across cases, not the level.
Both readings of theory/readings.py are always reported: ``consistent`` by both routes,
``as_printed`` by the closed forms it is a reading of; beside them the constant predictor
(every case predicted by the mean of the paper's five values), which needs no theory at all.
"""
import argparse
import csv
import dataclasses
import json
import math
import os
import sys

from .case import case_from_config, settlement_terms
from .paper_data import TABLE2, TABLE3
from .readings import AS_PRINTED, CONSISTENT, get_reading
from .settlement import cyclic_ratio_fit, total_settlement

# column of the table: (reading, route)
PREDICTORS = {"numeric": (CONSISTENT, "numeric"), "closed": (CONSISTENT, "closed"),
              "as_printed": (AS_PRINTED, "closed")}
ROUTES = ("numeric", "closed")
PAPER_COLUMNS = ["case", "r_mm", "re_mm", "l_mm", "n", "w_paper_mm", "w_numeric_mm", "w_closed_mm",
                 "err_numeric_pct", "err_closed_pct", "w_as_printed_mm", "err_as_printed_pct", "w_constant_mm",
                 "err_constant_pct"]


def _load_config(path):
    from gesc.config import load_config
    return load_config(path)


def _rms(values):
    return math.sqrt(sum(v ** 2 for v in values) / len(values))


def paper_terms(cfg, segments, reading, routes=ROUTES):
    """settlement_terms of every case of Table 3 in ``reading``, from the paper's inputs."""
    terms = {}
    for name, (r, re, l, _w_dem, _w_paper, _err) in TABLE3.items():
        case = dataclasses.replace(case_from_config(cfg, r, re, l, TABLE2[name]), reading=get_reading(reading))
        terms[name] = settlement_terms(case, segments, routes)
    return terms


def fitted_predictions(terms, route, target):
    """(m, {case: w in m}) with m of Eq 1 fitted by least squares to ``target`` (m) over the cases."""
    names = list(target)
    m = cyclic_ratio_fit([terms[n]["w1_%s_m" % route] for n in names],
                         [terms[n]["w2_m"] + terms[n]["w3_m"] for n in names], [target[n] for n in names])
    return m, {n: total_settlement(m, terms[n]["w1_%s_m" % route], terms[n]["w2_m"], terms[n]["w3_m"]) for n in names}


def paper_table3(cfg, segments):
    """Rows of Table 3 recomputed, and a summary with m, rms and max error per predictor."""
    target = {n: TABLE3[n][4] * 1e-3 for n in TABLE3}
    terms = {CONSISTENT.name: paper_terms(cfg, segments, CONSISTENT),
             AS_PRINTED.name: paper_terms(cfg, segments, AS_PRINTED, routes=("closed",))}
    m, predicted = {}, {}
    for key, (reading, route) in PREDICTORS.items():
        m[key], predicted[key] = fitted_predictions(terms[reading.name], route, target)
    # the constant predictor: every case the mean of the paper's five values
    mean_w = sum(target.values()) / len(target)
    predicted["constant"] = {n: mean_w for n in target}
    rows = []
    for name in TABLE3:
        r, re, l, _w_dem, w_paper, _err = TABLE3[name]
        row = {"case": name, "r_mm": r, "re_mm": re, "l_mm": l, "n": TABLE2[name], "w_paper_mm": w_paper}
        for key in predicted:
            w = predicted[key][name] * 1e3
            row["w_%s_mm" % key] = w
            row["err_%s_pct" % key] = 100.0 * (w - w_paper) / w_paper
        rows.append(row)
    keys = list(predicted)
    summary = {
        "m": m,
        "m_method": "least-squares fit per predictor (reading and route) against the paper's theory column "
                    "(Table 3, w); one m for all five cases",
        "predictors": {k: {"reading": PREDICTORS[k][0].name, "route": PREDICTORS[k][1]} for k in PREDICTORS},
        "constant_predictor_mm": mean_w * 1e3,
        "rms_err_pct": {k: _rms([r["err_%s_pct" % k] for r in rows]) for k in keys},
        "max_abs_err_pct": {k: max(abs(r["err_%s_pct" % k]) for r in rows) for k in keys},
        "readings": {rd.name: rd.switches() for rd in (CONSISTENT, AS_PRINTED)},
        "reading_configured": get_reading(cfg["theory"].get("reading", "consistent")).name,
        "segments": segments,
        "load_model": cfg["theory"]["load_model"],
        "terms": terms[CONSISTENT.name],
        "terms_as_printed": terms[AS_PRINTED.name],
    }
    return rows, summary


def comparison_lines(rows, summary):
    """The table printed by ``python -m theory paper``: per case, then m, rms and max per predictor."""
    heads = [("numeric", "consistent numeric"), ("closed", "consistent closed"), ("as_printed", "as_printed closed"),
             ("constant", "constant")]
    lines = [("case  w_paper_mm  " + "  ".join("%-19s" % h for _, h in heads)).rstrip()]
    for row in rows:
        lines.append(("%-4s  %10.2f  " % (row["case"], row["w_paper_mm"]) + "  ".join(
            "%-19s" % ("%6.2f (%+5.1f%%)" % (row["w_%s_mm" % k], row["err_%s_pct" % k])) for k, _ in heads)).rstrip())
    lines.append("")
    lines.append("%-11s %-8s %12s %7s %7s" % ("reading", "route", "m (fitted)", "rms %", "max %"))
    configured = summary["reading_configured"]
    for key, (reading, route) in PREDICTORS.items():
        lines.append("%-11s %-8s %12.2f %7.1f %7.1f%s" % (
            reading.name, route, summary["m"][key], summary["rms_err_pct"][key], summary["max_abs_err_pct"][key],
            "   <- theory.reading" if reading.name == configured else ""))
    lines.append("%-11s %-8s %12s %7.1f %7.1f   every case %.2f mm, the mean of the paper's five values" % (
        "constant", "-", "-", summary["rms_err_pct"]["constant"], summary["max_abs_err_pct"]["constant"],
        summary["constant_predictor_mm"]))
    return lines


def write_csv(path, rows, columns):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns)
        w.writeheader()
        for row in rows:
            w.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in row.items() if k in columns})
    os.replace(tmp, path)


def write_json(path, data):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(data, fh, indent=2, sort_keys=True)
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m theory", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("paper", help="recompute Table 3's theory column from the paper's published inputs")
    p.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    p.add_argument("--out", default="results/theory", help="output folder (default: results/theory)")
    p.add_argument("--segments", type=int, default=None, help="segments of the numerical solution")
    args = ap.parse_args(argv)
    cfg = _load_config(args.config)
    segments = args.segments or cfg["theory"]["numeric_segments"]
    rows, summary = paper_table3(cfg, segments)
    write_csv(os.path.join(args.out, "paper_table3.csv"), rows, PAPER_COLUMNS)
    write_json(os.path.join(args.out, "paper_table3.json"), summary)
    print("\n".join(comparison_lines(rows, summary)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
