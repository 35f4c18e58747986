"""Figures 6-8 and the stress-ratio history (PNG, labelled axes with units).

    python -m analysis.figures --config CFG --table3 T3.csv --runs CASE=DIR ... --bulges CASE=CSV ... --out-dir D
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.dem_io import read_history  # noqa: E402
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


def fig7_settlement(histories, path, paper_cycles=PAPER_CYCLES):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, (title, cases) in zip(axes, GROUPS):
        for case in cases:
            if case not in histories:
                continue
            h = histories[case]
            line, = ax.plot(h["cycle"], h["settlement_peak_mm"], label="%s DEM" % case)
            if case in TABLE3:
                ax.plot([h["cycle"].iloc[-1]], [TABLE3[case][3]], marker="*", ms=10, color=line.get_color(),
                        linestyle="none", label="%s paper DEM at %d cycles" % (case, paper_cycles))
        ax.set_xlabel("load cycle N (-)")
        ax.set_title(title)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("plate settlement at the load peak (mm)")
    fig.suptitle("Fig 7: settlement against cycles (stars: the paper's value after %d cycles, drawn at our last cycle)"
                 % paper_cycles, fontsize=9)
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
    fig7_settlement(histories, os.path.join(a.out_dir, "fig7_settlement.png"))
    fig8_geometry(pd.read_csv(a.table3), os.path.join(a.out_dir, "fig8_settlement_vs_geometry.png"))
    fig_stress_ratio(histories, os.path.join(a.out_dir, "stress_ratio.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
