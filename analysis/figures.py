"""Figures 6-8 and the stress-ratio history (PNG, labelled axes with units).

    python -m analysis.figures --config CFG --table3 T3.csv --runs CASE=DIR ... --bulges CASE=CSV ... --out-dir D
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.dem_io import read_history  # noqa: E402
from gesc.dem_files import RATE_BAND_DIR  # noqa: E402
from gesc.config import load_config  # noqa: E402
from theory.paper_data import PAPER_CYCLES, TABLE2, TABLE3  # noqa: E402

GROUPS = (("(a) radius, l = 250 mm", ["A", "B", "C", "D"]), ("(b) length, r = 12.5 mm", ["A", "E", "F", "D"]))


def _pairs(items):
    return dict(item.split("=", 1) for item in items)


def fig6_bulge(bulges, cfg, path):
    fig, ax = plt.subplots(figsize=(6, 5))
    for case, csv in sorted(bulges.items()):
        df = pd.read_csv(csv)
        if df.empty:
            continue
        r = cfg["cases"][case]["column_radius_mm"]
        l = cfg["cases"][case]["column_length_mm"]
        ax.plot(df["widening_mm"] / 2, df["depth_mm"], marker="o", ms=3, label="%s (r = %g, l = %g mm)" % (case, r, l))
    ax.invert_yaxis()
    ax.set_xlabel("mean lateral displacement of the encasement, (left + right)/2 (mm)")
    ax.set_ylabel("depth below the column head (mm)")
    ax.set_title("Fig 6: bulge profile after the last cycle (DEM)")
    ax.axvline(0, color="0.7", lw=0.8)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def extrapolation_curve(n_last, w_last, w_target, paper_cycles=PAPER_CYCLES, points=40):
    """(N, w) of the power law through our last cycle (n_last, w_last) and the extrapolated w_target at
    ``paper_cycles``: w = w_last (N / n_last)^b, b = ln(w_target / w_last) / ln(paper_cycles / n_last).
    The fitted law of the case summary passes through its 1500-cycle value; drawn from our last cycle,
    it joins the run. Empty when there is nothing to draw (no value, or the run reaches 1500)."""
    if not (w_last > 0 and w_target > 0 and paper_cycles > n_last >= 1):
        return np.array([]), np.array([])
    b = np.log(w_target / w_last) / np.log(paper_cycles / n_last)
    n = np.geomspace(n_last, paper_cycles, points)
    return n, w_last * (n / n_last) ** b


def fig7_settlement(histories, path, t3=None, paper_cycles=PAPER_CYCLES, slower=None):
    """Settlement at the load peak against the cycle, log axis to the paper's 1500.

    Top row, against the paper: our runs, the power-law extrapolation from our last cycle to 1500
    with its 1-sd band (Table 3's w_dem_1500_mm, _lo_, _hi_), and the paper's DEM value at 1500
    cycles. Bottom row, on our runs' own scale (a hundredth of the paper's): the same runs and
    extrapolations, with the rate band where ``slower`` ({case: history at twice the model time
    per cycle}) is given: those runs dotted, and the 1500-cycle band over both rates (Table 3's
    w_dem_1500_band_lo_mm, _hi_) as a bar at 1500 cycles.
    """
    slower = slower or {}
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5), sharex=True)
    rows = {r["case"]: r for _, r in t3.iterrows()} if t3 is not None else {}
    for col, (title, cases) in enumerate(GROUPS):
        top, own = axes[0][col], axes[1][col]
        for case in cases:
            if case not in histories:
                continue
            h = histories[case]
            line, = top.plot(h["cycle"], h["settlement_peak_mm"], label="%s DEM" % case)
            colour = line.get_color()
            own.plot(h["cycle"], h["settlement_peak_mm"], color=colour, label="%s DEM" % case)
            n_last, w_last = float(h["cycle"].iloc[-1]), float(h["settlement_peak_mm"].iloc[-1])
            r = rows.get(case)
            if r is not None:
                n, w = extrapolation_curve(n_last, w_last, r.get("w_dem_1500_mm", float("nan")), paper_cycles)
                if len(n):
                    _, lo = extrapolation_curve(n_last, w_last, r.get("w_dem_1500_lo_mm", float("nan")), paper_cycles)
                    _, hi = extrapolation_curve(n_last, w_last, r.get("w_dem_1500_hi_mm", float("nan")), paper_cycles)
                    for ax in (top, own):
                        ax.plot(n, w, ls="--", color=colour, lw=1)
                        if len(lo) and len(hi):
                            ax.fill_between(n, lo, hi, color=colour, alpha=0.15, lw=0)
                band = (r.get("w_dem_1500_band_lo_mm"), r.get("w_dem_1500_band_hi_mm"))
                if all(b is not None and np.isfinite(b) for b in band):
                    own.plot([paper_cycles] * 2, band, color=colour, lw=4, alpha=0.6, solid_capstyle="butt")
            if case in slower:
                hs = slower[case]
                own.plot(hs["cycle"], hs["settlement_peak_mm"], ls=":", color=colour,
                         label="%s DEM at twice the time per cycle" % case)
            if case in TABLE3:
                top.plot([paper_cycles], [TABLE3[case][3]], marker="*", ms=10, color=colour,
                         linestyle="none", label="%s paper DEM at %d cycles" % (case, paper_cycles))
        for ax in (top, own):
            ax.set_xscale("log")
            ax.set_xlim(1, paper_cycles * 1.2)
            ax.legend(fontsize=7)
        top.set_title(title)
        own.set_title("%s: this study's scale" % title, fontsize=9)
        own.set_xlabel("load cycle N (-)")
    axes[0][0].set_ylabel("plate settlement at the load peak (mm)")
    axes[1][0].set_ylabel("plate settlement at the load peak (mm)")
    fig.suptitle("Fig 7: settlement against cycles (lines: DEM; dashed and shaded: power-law extrapolation and its "
                 "1-sd band; stars: the paper at %d cycles;\nbelow, dotted: the rate band's runs at twice the time, "
                 "bars: the 1500-cycle band over both rates)" % paper_cycles, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig8_geometry(t3, path):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    specs = ((axes[0], ["B", "C", "D"], "r_mm", "column radius r (mm), l = 250 mm"),
             (axes[1], ["E", "F", "D"], "l_mm", "column length l (mm), r = 12.5 mm"))
    for ax, cases, key, xlabel in specs:
        sub = t3[t3["case"].isin(cases)].sort_values(key)
        if sub.empty:
            continue
        ax.errorbar(sub[key], sub["w_dem_mm"], yerr=sub["w_dem_sd_mm"].fillna(0), marker="o", label="DEM (this work)")
        ax.plot(sub[key], sub["w_theory_mm"], marker="s", label="theory, numeric (this work)")
        ax.plot(sub[key], sub["w_theory_closed_mm"], marker="^", ls=":", label="theory, closed form (this work)")
        ax.plot(sub[key], sub["w_dem_paper_mm"], marker="o", ls="--", color="0.4", label="paper DEM")
        ax.plot(sub[key], sub["w_theory_paper_mm"], marker="s", ls="--", color="0.7", label="paper theory")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("settlement w (mm)")
        ax.legend(fontsize=7)
    fig.suptitle("Fig 8: final settlement against column geometry", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig_stress_ratio(histories, path):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for case, h in sorted(histories.items()):
        line, = ax.plot(h["cycle"], h["stress_ratio"], label="%s DEM" % case)
        if case in TABLE2:
            ax.axhline(TABLE2[case], color=line.get_color(), ls="--", lw=0.8)
    ax.set_xlabel("load cycle N (-)")
    ax.set_ylabel("stress concentration ratio n = sigma_c / sigma_s (-)")
    ax.set_title("Stress ratio at the column head at the load peak (dashed: paper, Table 2)", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.figures")
    ap.add_argument("--config", required=True)
    ap.add_argument("--table3", required=True)
    ap.add_argument("--runs", nargs="+", required=True, help="CASE=RUN_DIR (first seed)")
    ap.add_argument("--bulges", nargs="*", default=[], help="CASE=BULGE_CSV")
    ap.add_argument("--out-dir", required=True)
    a = ap.parse_args(argv)
    cfg = load_config(a.config)
    os.makedirs(a.out_dir, exist_ok=True)
    histories = {case: read_history(d) for case, d in _pairs(a.runs).items()}
    fig6_bulge(_pairs(a.bulges), cfg, os.path.join(a.out_dir, "fig6_bulge.png"))
    t3 = pd.read_csv(a.table3)
    # the rate band's runs (dem.rate_band), beside each run in twice_the_time/
    slower = {case: read_history(os.path.join(d, RATE_BAND_DIR)) for case, d in _pairs(a.runs).items()
              if os.path.exists(os.path.join(d, RATE_BAND_DIR, "history.csv"))}
    fig7_settlement(histories, os.path.join(a.out_dir, "fig7_settlement.png"), t3, slower=slower)
    fig8_geometry(t3, os.path.join(a.out_dir, "fig8_settlement_vs_geometry.png"))
    fig_stress_ratio(histories, os.path.join(a.out_dir, "stress_ratio.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
