"""The README's status: its sentences with numbers, each made from a committed record under docs/data/
(analysis/doc_tables.py fills the block ``readme_status``), so that the README's numbers are the
records' and no page disagrees with another.

Sources: the screen's reference level (docs/data/regime_screen/<scale>/reference/), the default
study (docs/data/study/dense_elastic/<scale>/), the variant in the paper's regime
(docs/data/study/paper_regime/<scale>/) and the screen's sand tested in that ground's state
(docs/data/regime_screen_materials/<scale>/in_place_frictional.json).
"""
import glob
import json
import os

import pandas as pd

from analysis import deposit_course as dc
from analysis.formatting import significant
from theory.paper_data import TABLE3

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(REPO, "docs", "data")


def span(values, digits=3):
    """'a–b' of the smallest and largest (the value alone where they agree)."""
    lo, hi = significant(min(values), digits), significant(max(values), digits)
    return lo if lo == hi else "%s–%s" % (lo, hi)


def screen_level_over_twin(level, scale):
    """The control's peak over its elastic twin's in one slow loading, over the level's deposits:
    (mean, number of deposits)."""
    vals = []
    for path in sorted(glob.glob(os.path.join(DATA, "regime_screen", scale, level, "A_seed*_single.json"))):
        with open(path) as fh:
            r = json.load(fh)
        vals.append(r["w_peak_mm"] / r["w_twin_mm"])
    if not vals:
        raise KeyError("no record of the screen's level %s at %s" % (level, scale))
    return sum(vals) / len(vals), len(vals)


def study_folder(variant, scale):
    folder = os.path.join(DATA, "study", variant, scale)
    if not os.path.exists(os.path.join(folder, "provenance.json")):
        raise KeyError("no record of the study %s at %s (make publish)" % (variant, scale))
    return folder


def default_sentences(scale):
    """The default model's sentences: its regime, its columns' reduction and n, the theory."""
    folder = study_folder("dense_elastic", scale)
    t2 = pd.read_csv(os.path.join(folder, "table2.csv")).set_index("case")
    t3 = pd.read_csv(os.path.join(folder, "table3.csv")).set_index("case")
    twin = pd.read_csv(os.path.join(folder, "elastic_twin.csv")).set_index("case")
    columns = t3[t3["r_mm"].notna()]
    over, seeds = screen_level_over_twin("reference", scale)
    paper_over_twin = [TABLE3[c][3] / twin.loc[c, "w_mm"] for c in TABLE3 if c in twin.index]
    return [
        "The default model (`dense_elastic`) answers elastically: in one slow loading its control settles "
        "%s times the elastic twin of the same box (%s deposit%s; [regime](docs/regime.md))."
        % (significant(over), seeds, "s" if seeds > 1 else ""),
        "Its encased columns reinforce the ground: after %d cycles every column case settles %s %% less than the "
        "control, where the paper finds about 25–40 %% ([results](docs/results.md))."
        % (dc.read_study(folder)[3]["cycles"], span(columns["reduction_vs_A_pct"].tolist())),
        "Their stress concentration ratio n is %s, where the paper's Table 2 gives 3.91–9.2."
        % span(t2.loc[columns.index, "n_dem"].tolist()),
        "The paper's settlements are %s times the elastic twin's, so its ground was far softer than its samples "
        "or far past yield ([regime](docs/regime.md))." % span([round(v) for v in paper_over_twin]),
        "The paper's theory (Eq 1, with m from the control) is within %s %% of the default model's DEM in every "
        "case ([theory](docs/results.md#theory))." % significant(columns["err_pct"].abs().max(), 3),
    ]


def variant_sentences(scale):
    """The variant in the paper's regime: its control over the twin, its columns' reduction, the sand
    in its ground's state."""
    folder = study_folder("paper_regime", scale)
    cycles, summaries, twin, prov = dc.read_study(folder)
    control = dc.control_of(summaries)
    last = cycles["cycle"].max()
    a = cycles[(cycles["case"] == control) & (cycles["cycle"] == last)]["settlement_peak_mm"]
    ac = dc.against_control(cycles, control)
    ac = ac[(ac["cycle"] == last) & (ac["case"] != control)]
    means = ac.groupby("case")["less_than_control_pct"].mean()
    deposits = len(prov["seeds"])
    with open(os.path.join(DATA, "regime_screen_materials", scale, "in_place_frictional.json")) as fh:
        in_place = json.load(fh)
    with open(os.path.join(folder, "calibration_sand.json")) as fh:
        calibrated = json.load(fh)
    def chosen_e(record):
        return record["iterations"][record["chosen_iteration"] - 1]["macro"]["youngs_modulus_MPa"]

    return [
        "Of the paper's unstated choices screened, only a looser ground yields that far: poured with its friction "
        "(the variant `paper_regime`), the control settles %s times its twin after %d cycles, in the mean over "
        "%d deposits." % (significant(a.mean() / twin.loc[control, "w_mm"]), last, deposits),
        "In that ground the column cases settle %s %% less than the control in the mean over %d deposits "
        "([regime](docs/paper_regime.md#three-deposits-10-cycles))." % (span(means.tolist()), deposits),
        "Tested on samples made the way that ground is, the calibrated sand has E_s %s MPa in place, against the "
        "%s MPa of its calibration's samples." % (significant(chosen_e(in_place), 2), significant(chosen_e(calibrated))),
    ]


def readme_status(scale="quick"):
    """The block's Markdown: one bullet per sentence."""
    return "\n".join("- " + s for s in default_sentences(scale) + variant_sentences(scale)) + "\n"
