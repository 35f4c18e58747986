"""A published study over its deposits: each case's course over the cycles, the mean and range over
the packing seeds, and the checks a reader of the paper makes, beside the paper's values.

    python -m analysis.deposit_course docs/data/study/paper_regime/quick

Reads a study's summary as analysis/publish_study.py writes it (cycles.csv, summaries.csv,
elastic_twin.csv, ground.csv, provenance.json) and prints four Markdown tables: the regime's
checks, the cases (settlement after the last cycle and over the elastic twin, how much less than
the control at the first and the last cycle, n and n over the control's reading, the largest
bulge and its depth), the settlement each cycle adds, and the samples against the ground. Every
number is a mean over the deposits with its range; a quantity against the control is taken in
each deposit first (the case's settlement against its own deposit's control), then averaged.
"""
import json
import os
import sys

import pandas as pd

from analysis.formatting import significant
from theory.paper_data import TABLE2, TABLE3

# the paper's words for the reduction against the sand alone (Conclusions): "about 25%-40%"; the
# regime check takes it with 5 points either side, as "about" allows
PAPER_REDUCTION_PCT = (25.0, 40.0)
REDUCTION_MARGIN_PCT = 5.0


def read_study(folder):
    """(cycles, summaries, twin, provenance) of a published study's folder."""
    cycles = pd.read_csv(os.path.join(folder, "cycles.csv"))
    summaries = pd.read_csv(os.path.join(folder, "summaries.csv"))
    twin = pd.read_csv(os.path.join(folder, "elastic_twin.csv")).set_index("case")
    with open(os.path.join(folder, "provenance.json")) as fh:
        prov = json.load(fh)
    return cycles, summaries, twin, prov


def control_of(summaries):
    """The control case: the one without a column (no radius)."""
    return summaries.loc[summaries["r_mm"].isna(), "case"].iloc[0]


def against_control(cycles, control):
    """Per case, seed and cycle: how much less the case settles at the peak than the control of
    the same deposit and cycle, % (positive: less), n over the control's reading in the same
    footprints, and the settlement the cycle adds (the first cycle: its first peak)."""
    ctrl = cycles.loc[cycles["case"] == control, ["seed", "cycle", "settlement_peak_mm", "stress_ratio"]]
    out = cycles.merge(ctrl, on=["seed", "cycle"], how="left", suffixes=("", "_control"))
    out["less_than_control_pct"] = 100.0 * (1.0 - out["settlement_peak_mm"] / out["settlement_peak_mm_control"])
    out["n_over_control"] = out["stress_ratio"] / out["stress_ratio_control"]
    out["added_mm"] = out.groupby(["case", "seed"])["settlement_peak_mm"].diff()
    first = out["cycle"] == out["cycle"].min()
    out.loc[first, "added_mm"] = out.loc[first, "settlement_peak_mm"]
    return out


def spread(values, digits=3):
    """'mean (min–max)' of a set of numbers over the deposits (the value alone for one, or where all agree)."""
    v = pd.Series(values, dtype=float).dropna()
    if v.empty:
        return "–"
    lo, hi = significant(v.min(), digits), significant(v.max(), digits)
    if lo == hi:
        return significant(v.mean(), digits)
    return "%s (%s–%s)" % (significant(v.mean(), digits), lo, hi)


def case_table(folder):
    """The cases of a published study over its deposits, beside the paper's values (Markdown)."""
    cycles, summaries, twin, prov = read_study(folder)
    control = control_of(summaries)
    course = against_control(cycles, control)
    first, last = course["cycle"].min(), course["cycle"].max()
    lines = ["| case | w at cycle %d, mm | over the twin | less than %s: cycle %d, %% | cycle %d, %% |"
             " paper: w after 1500, mm | n: cycle %d → %d | n over %s's reading, cycle %d | paper: n |"
             " largest bulge, mm | its depth, mm | r_e − r, mm | paper: r_e − r, mm |"
             % (last, control, first, last, first, last, control, last),
             "|" + "---|" * 13]
    for case in sorted(cycles["case"].unique()):
        c = course[course["case"] == case]
        def at(k, c=c):
            return c[c["cycle"] == k]
        s = summaries[summaries["case"] == case]
        w_last = at(last)["settlement_peak_mm"]
        paper = TABLE3.get(case)
        column = case != control
        lines.append("| %s |" % " | ".join([
            case, spread(w_last, 4), spread(w_last / twin.loc[case, "w_mm"]),
            spread(at(first)["less_than_control_pct"]) if column else "–",
            spread(at(last)["less_than_control_pct"]) if column else "–",
            significant(paper[3]) if paper else "–",
            "%s → %s" % (spread(at(first)["stress_ratio"]), spread(at(last)["stress_ratio"])),
            spread(at(last)["n_over_control"]) if column else "–",
            significant(TABLE2.get(case)) if case in TABLE2 else "–",
            spread(s["max_bulge_mm"]) if column else "–",
            spread(s["max_bulge_depth_mm"]) if column else "–",
            spread(s["re_mm"] - s["r_mm"]) if column else "–",
            significant(paper[1] - paper[0]) if paper else "–"]))
    return "\n".join(lines) + "\n"


def increment_table(folder):
    """The settlement each cycle adds at its peak (the first: the first peak), mean over the
    deposits, per case (Markdown): the paper's "rapidly, then gently" is a falling row."""
    cycles, summaries, _, _ = read_study(folder)
    course = against_control(cycles, control_of(summaries))
    mean = course.groupby(["case", "cycle"])["added_mm"].mean().unstack("cycle")
    ks = list(mean.columns)
    lines = ["| case | " + " | ".join("cycle %d" % k for k in ks) + " |", "|" + "---|" * (len(ks) + 1)]
    for case, row in mean.iterrows():
        lines.append("| %s | %s |" % (case, " | ".join(significant(row[k], 3) for k in ks)))
    return "\n".join(lines) + "\n"


def checks(folder, over_twin_min=10.0, band_pct=None):
    """The regime checks of a study (list of (what, figure, holds)): the control at least
    ``over_twin_min`` times its twin after the last cycle (mean over the deposits); the settlement
    added per cycle falling (the first peak above the mean added over cycles 2 to the middle, that
    above the mean over the rest); every column case less than the control by ``band_pct`` (the
    paper's "about 25-40 %" with REDUCTION_MARGIN_PCT either side) in the mean over the deposits;
    D's reduction growing from the first cycle to the last in every deposit; D, E, F ordered by
    the length as the paper's Table 3 (the longer, the less) and B, C, D by the radius (the
    wider, the less), on the mean settlements. A case the study lacks gives a row "not checked"."""
    if band_pct is None:
        band_pct = (PAPER_REDUCTION_PCT[0] - REDUCTION_MARGIN_PCT, PAPER_REDUCTION_PCT[1] + REDUCTION_MARGIN_PCT)
    cycles, summaries, twin, _ = read_study(folder)
    control = control_of(summaries)
    course = against_control(cycles, control)
    first, last = course["cycle"].min(), course["cycle"].max()
    at_last = course[course["cycle"] == last].groupby("case")
    w = at_last["settlement_peak_mm"].mean()
    out = []
    ratio = w[control] / twin.loc[control, "w_mm"]
    out.append(("%s after cycle %d over its elastic twin (at least %g)" % (control, last, over_twin_min),
                significant(ratio), bool(ratio >= over_twin_min)))
    c = course[course["case"] == control]
    added = c.groupby("cycle")["added_mm"].mean()
    mid = (first + 1 + last) // 2
    early, late = added.loc[first + 1:mid].mean(), added.loc[mid + 1:last].mean()
    first_peak = c[c["cycle"] == first]["settlement_peak_mm"].mean()
    out.append(("%s's settlement added per cycle: first peak; cycles %d-%d; %d-%d (mm, falling)"
                % (control, first + 1, mid, mid + 1, last),
                "%s; %s; %s" % (significant(first_peak), significant(early), significant(late)),
                bool(first_peak > early > late)))
    less = at_last["less_than_control_pct"].mean().drop(control)
    lo, hi = band_pct
    for case, v in less.items():
        out.append(("%s less than %s after cycle %d, mean over the deposits (%g–%g %%: the paper's about %g–%g %%)"
                    % (case, control, last, lo, hi, PAPER_REDUCTION_PCT[0], PAPER_REDUCTION_PCT[1]),
                    "%s %%" % significant(v), bool(lo <= v <= hi)))
    d = course[course["case"] == "D"].pivot_table(index="seed", columns="cycle", values="less_than_control_pct")
    if len(d):
        grows = d[last] > d[first]
        out.append(("D's reduction against %s grows from cycle %d to %d, in every deposit" % (control, first, last),
                    "; ".join("%s → %s %%" % (significant(d.loc[k, first]), significant(d.loc[k, last])) for k in d.index)
                    + " (%d of %d)" % (grows.sum(), len(d)), bool(grows.all())))
    else:
        out.append(("D's reduction against %s grows from cycle %d to %d, in every deposit" % (control, first, last),
                    "not checked: no case D", None))
    for names, label in ((["E", "F", "D"], "E > F > D (the longer, the less: l 150, 200, 250 mm)"),
                         (["B", "C", "D"], "B > C > D (the wider, the less: r 7.5, 10, 12.5 mm)")):
        if all(n in w for n in names):
            vals = [w[n] for n in names]
            out.append(("settlement after cycle %d: %s" % (last, label), ", ".join(significant(v, 4) for v in vals),
                        bool(vals[0] > vals[1] > vals[2])))
        else:
            out.append(("settlement after cycle %d: %s" % (last, label),
                        "the study lacks %s" % ", ".join(n for n in names if n not in w), None))
    return out


def checks_table(folder, **kw):
    lines = ["| check | figure | holds |", "|---|---|---|"]
    verdict = {True: "yes", False: "no", None: "not checked"}
    lines += ["| %s | %s | %s |" % (what, fig, verdict[ok]) for what, fig, ok in checks(folder, **kw)]
    return "\n".join(lines) + "\n"


def states_table(folder, in_place=None):
    """The sand's calibration samples, the calibrated sand tested on samples made as the ground is
    (``in_place``: a calibration summary, e.g. the screen's in_place_<deposit> record) and the
    study's deposits: area fraction and coordination (the samples' at 5 kPa), E_s, nu_s, phi_s."""
    lines = ["| | preparation | area fraction | coordination | E_s, MPa | ν_s | φ_s, ° |", "|---|---|---|---|---|---|---|"]

    def sample_row(label, summary):
        it = summary["iterations"][summary["chosen_iteration"] - 1]
        low = min(it["consolidated"], key=float)
        state, macro = it["consolidated"][low], it["macro"]
        lines.append("| %s | %s, at %s kPa | %s | %s | %s | %s | %s |" % (
            label, summary["sample"].get("preparation"), significant(low), significant(state["area_fraction"]),
            significant(state["coordination"]), significant(macro["youngs_modulus_MPa"]),
            significant(macro["poisson_ratio"]), significant(macro["friction_angle_deg"])))
    cal = os.path.join(folder, "calibration_sand.json")
    if os.path.exists(cal):
        with open(cal) as fh:
            summary = json.load(fh)
        sample_row("the calibration's samples (targets %s MPa, %s, %s°)" % tuple(
            significant(summary["targets"][k]) for k in ("youngs_modulus_MPa", "poisson_ratio", "friction_angle_deg")),
            summary)
    if in_place:
        sample_row("the calibrated sand on samples made as the ground", in_place)
    ground = pd.read_csv(os.path.join(folder, "ground.csv"))
    lines.append("| the ground (%d deposit%s, as deposited) | %s | %s | %s | – | – | – |" % (
        len(ground), "s" if len(ground) > 1 else "", ", ".join(sorted(set(ground["deposit"].astype(str)))), spread(ground["area_fraction"]),
        spread(ground["mean_coordination"])))
    return "\n".join(lines) + "\n"


def model_time_text(t):
    """A study's model time per cycle: one number, or the several its runs used."""
    return ", ".join(significant(x) for x in t) if isinstance(t, list) else significant(t)


def provenance_note(folder):
    prov = read_study(folder)[3]
    return ("`%s`, %s scale, seeds %s, %d cycles at %s s of model time per cycle; commit %s; %s; %s. Mean"
            " (min–max) over the deposits.\n" % (prov["command"], prov["scale"], ", ".join(map(str, prov["seeds"])),
                                                 prov["cycles"], model_time_text(prov.get("cycle_model_time_s")),
                                                 prov["commit"], prov["date"], prov["machine"]))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        sys.stderr.write("usage: python -m analysis.deposit_course docs/data/study/<variant>/<scale>\n")
        return 2
    folder = argv[0]
    sys.stdout.write(checks_table(folder) + "\n" + case_table(folder) + "\n" + increment_table(folder) + "\n"
                     + provenance_note(folder))
    return 0


if __name__ == "__main__":
    sys.exit(main())
