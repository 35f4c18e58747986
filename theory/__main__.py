"""Command line: ``python -m theory paper`` recomputes the theory column of the paper's Table 3.

Inputs are the paper's own published numbers (r, r_e, l of Table 3; n of Table 2) and the
material constants of config.yaml (§2.2). m of Eq 1 is never given in the paper, so it is
fitted, one value per route, by least squares against the paper's theory column; the
comparison therefore tests the shape across cases, not the level.
"""
import argparse
import csv
import json
import math
import os
import sys

from .case import case_from_config, settlement_terms
from .paper_data import TABLE2, TABLE3
from .settlement import cyclic_ratio_fit, total_settlement

ROUTES = ("numeric", "closed")
PAPER_COLUMNS = ["case", "r_mm", "re_mm", "l_mm", "n", "w_paper_mm", "w_numeric_mm", "w_closed_mm",
                 "err_numeric_pct", "err_closed_pct"]


def _load_config(path):
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if here not in sys.path:
        sys.path.insert(0, here)
    from gesc.config import load_config
    return load_config(path)


def paper_table3(cfg, segments):
    """Rows of Table 3 recomputed, and a summary with m per route and the errors."""
    terms = {}
    for name, (r, re, l, _w_dem, _w_paper, _err) in TABLE3.items():
        case = case_from_config(cfg, r, re, l, TABLE2[name])
        terms[name] = settlement_terms(case, segments)
    names = list(TABLE3)
    target = [TABLE3[n][4] * 1e-3 for n in names]
    rest = [terms[n]["w2_m"] + terms[n]["w3_m"] for n in names]
    m = {route: cyclic_ratio_fit([terms[n]["w1_%s_m" % route] for n in names], rest, target) for route in ROUTES}
    rows = []
    for name in names:
        r, re, l, _w_dem, w_paper, _err = TABLE3[name]
        t = terms[name]
        row = {"case": name, "r_mm": r, "re_mm": re, "l_mm": l, "n": TABLE2[name], "w_paper_mm": w_paper}
        for route in ROUTES:
            w = total_settlement(m[route], t["w1_%s_m" % route], t["w2_m"], t["w3_m"]) * 1e3
            row["w_%s_mm" % route] = w
            row["err_%s_pct" % route] = 100.0 * (w - w_paper) / w_paper
        rows.append(row)
    summary = {
        "m": m,
        "m_method": "least-squares fit per route against the paper's theory column (Table 3, w)",
        "rms_err_pct": {route: math.sqrt(sum(r["err_%s_pct" % route] ** 2 for r in rows) / len(rows)) for route in ROUTES},
        "max_abs_err_pct": {route: max(abs(r["err_%s_pct" % route]) for r in rows) for route in ROUTES},
        "segments": segments,
        "load_model": cfg["theory"]["load_model"],
        "terms": terms,
    }
    return rows, summary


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
    for row in rows:
        print("%s  w_paper %6.2f  numeric %6.2f (%+5.1f%%)  closed %6.2f (%+5.1f%%)" % (
            row["case"], row["w_paper_mm"], row["w_numeric_mm"], row["err_numeric_pct"],
            row["w_closed_mm"], row["err_closed_pct"]))
    print("m: numeric %.2f, closed %.2f (fitted)" % (summary["m"]["numeric"], summary["m"]["closed"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
