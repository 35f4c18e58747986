"""The paper's qualitative findings (§5), checked against a study's per-case numbers.

The paper reports, for its cases A-F: the pure-sand control settles most; the settlement falls
as the column radius r grows (B > C > D, l = 250 mm) and as its length l grows (E >= F >= D,
r = 12.5 mm); the stress concentration ratio n rises with r and with l; the bulge sits in the
upper part of the column. The groups are found from the geometry in ``cases.csv`` (cases of the
longest column ordered by r, cases of the widest column ordered by l), so a new case joins the
check it belongs to. Means over seeds are compared; their sd is printed beside them.

    python -m analysis.trends results/quick/cases.csv --csv results/quick/trends.csv --md results/quick/trends.md
"""
import argparse
import sys

import pandas as pd


def _values(df, key):
    sd = key + "_sd"
    return ", ".join("%s %.3g%s" % (r["case"], r[key], " ± %.2g" % r[sd] if sd in r and r[sd] == r[sd] and r[sd] > 0
                                    else "") for _, r in df.iterrows())


def _monotonic(values, decreasing, strict):
    pairs = list(zip(values[:-1], values[1:], strict=True))
    if decreasing:
        return all(a > b if strict else a >= b for a, b in pairs)
    return all(a < b if strict else a <= b for a, b in pairs)


def paper_trends(cases):
    """[{trend, holds, evidence}] for the paper's findings; ``cases`` is the study's cases.csv."""
    no_column = cases["r_mm"].isna()
    control, columns = cases[no_column], cases[~no_column]
    out = []
    if len(control) and len(columns):
        w_a = float(control["w_dem_mm"].max())
        holds = bool(w_a > columns["w_dem_mm"].max())
        out.append({"trend": "the control (no column) settles most", "holds": holds,
                    "evidence": "w: " + _values(pd.concat([control, columns]), "w_dem_mm") + " mm"})
    by_r = columns[columns["l_mm"] == columns["l_mm"].max()].sort_values("r_mm")
    by_l = columns[columns["r_mm"] == columns["r_mm"].max()].sort_values("l_mm")
    for group, var, fixed, strict in ((by_r, "r", "l = %g mm" % columns["l_mm"].max(), True),
                                      (by_l, "l", "r = %g mm" % columns["r_mm"].max(), False)):
        if len(group) < 2:
            continue
        w = list(group["w_dem_mm"])
        out.append({"trend": "settlement falls as %s grows (%s)" % (var, fixed),
                    "holds": _monotonic(w, decreasing=True, strict=strict),
                    "evidence": "w in order of %s: %s mm" % (var, _values(group, "w_dem_mm"))})
        n = list(group["n_limit"])
        out.append({"trend": "stress ratio n rises as %s grows (%s)" % (var, fixed),
                    "holds": bool(all(v == v for v in n)) and _monotonic(n, decreasing=False, strict=strict),
                    "evidence": "n in order of %s: %s" % (var, _values(group, "n_limit"))})
    if len(columns) and "max_bulge_depth_mm" in columns:
        upper = columns["max_bulge_depth_mm"] < 0.5 * columns["l_mm"]
        out.append({"trend": "the largest bulge sits in the upper half of the column", "holds": bool(upper.all()),
                    "evidence": "depth of the largest bulge / l: " + ", ".join(
                        "%s %.0f/%.0f mm" % (r["case"], r["max_bulge_depth_mm"], r["l_mm"])
                        for _, r in columns.iterrows())})
    return out


def markdown(trends):
    lines = ["| the paper finds | holds here | numbers |", "|---|---|---|"]
    lines += ["| %s | %s | %s |" % (t["trend"], "yes" if t["holds"] else "**no**", t["evidence"]) for t in trends]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.trends")
    ap.add_argument("cases", help="cases.csv of a study")
    ap.add_argument("--csv", default=None, help="trend,holds,evidence")
    ap.add_argument("--md", default=None, help="the same as a Markdown table")
    a = ap.parse_args(argv)
    trends = paper_trends(pd.read_csv(a.cases))
    text = markdown(trends)
    sys.stdout.write(text)
    if a.csv:
        pd.DataFrame(trends, columns=["trend", "holds", "evidence"]).to_csv(a.csv, index=False)
    if a.md:
        with open(a.md, "w") as fh:
            fh.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
