"""The pages' figures (docs/img/), small and committed, each made by one command:

    python -m analysis.doc_figures model STATE_DIR --out docs/img/model.png
    python -m analysis.doc_figures course docs/data/study/<variant>/<scale> --out docs/img/course_<variant>_<scale>.png
    python -m analysis.doc_figures bulge docs/data/study/<variant>/<scale> --out docs/img/bulge_<variant>_<scale>.png
    python -m analysis.doc_figures ground-map docs/data/regime_screen/<scale> --out docs/img/ground_map_<scale>.png

``model``: a built case as the DEM holds it (a build_state.py dump: every disc, the box, the
plate, the membrane along the columns); ``course``: a published study's settlement and n at each
cycle's peak, per case, the mean over the deposits with their range, beside the paper's values
after 1500 cycles; ``bulge``: a published study's bulge profile of case D after the last cycle,
each deposit and their mean, beside the paper's r_e - r; ``ground-map``: the screen's grounds, the
control's settlement over its elastic twin against the ground's area fraction, each level and
deposit. ``make docs-figures`` makes them all.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from theory.paper_data import TABLE2, TABLE3  # noqa: E402

SAND, CUSHION, AGGREGATE, MEMBRANE, PLATE = "#d9b77e", "#ecd9b0", "#7f7f7f", "#1f5fbf", "#404040"
CASE_COLOURS = {"A": "black", "B": "#9ecae1", "C": "#4292c6", "D": "#08306b", "E": "#fdae6b", "F": "#e6550d"}


def save_small(fig, out, dpi=100):
    """``fig`` as a PNG of at most 256 colours (a committed figure stays small)."""
    from PIL import Image
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    Image.open(out).convert("RGB").quantize(256).save(out, optimize=True)
    return out


def model_picture(state_dir, out):
    """The built case of ``state_dir`` (state.json, state_discs.csv): discs coloured by material
    (the cushion's sand lighter), the membrane along each column's sides and bottom, the plate."""
    with open(os.path.join(state_dir, "state.json")) as fh:
        st = json.load(fh)
    discs = pd.read_csv(os.path.join(state_dir, "state_discs.csv"))
    top = st["height_mm"] - st["cushion_thickness_mm"]
    fig, ax = plt.subplots(figsize=(8.0, 4.9))
    colours = [AGGREGATE if m == "aggregate" else (CUSHION if y > top else SAND)
               for m, y in zip(discs["material"], discs["y_mm"], strict=True)]
    ax.add_collection(PatchCollection([Circle((x, y), r) for x, y, r in zip(discs["x_mm"], discs["y_mm"], discs["r_mm"], strict=True)],
                                      facecolor=colours, edgecolor="none"))
    r, length = st.get("column_radius_mm"), st.get("column_length_mm")
    if r:
        for x in st["column_x_mm"]:
            ax.plot([x - r, x - r, x + r, x + r], [top, top - length, top - length, top], color=MEMBRANE, lw=1.4)
    w, surface = st["plate_width_mm"], st["surface_mm"]
    ax.add_patch(Rectangle((st["plate_x_mm"] - w / 2, surface), w, 12, color=PLATE))
    ax.annotate("", xy=(st["plate_x_mm"], surface + 12), xytext=(st["plate_x_mm"], surface + 52),
                arrowprops=dict(arrowstyle="-|>", color="crimson", lw=2))
    from gesc.config import load_config
    peak_kN = load_config(scale=st["scale"])["load"]["peak_load_N"] / 1000.0
    ax.text(st["plate_x_mm"] + 8, surface + 36, "cyclic load 0–%g kN per metre" % peak_kN, color="crimson", fontsize=9)
    ax.plot([0, 0, st["width_mm"], st["width_mm"]], [surface + 60, 0, 0, surface + 60], color="black", lw=1.5)
    ax.axhline(top, color="grey", lw=0.6, ls=":")
    ax.text(st["width_mm"] + 6, top, "cushion\n(%g mm)" % st["cushion_thickness_mm"], va="bottom", fontsize=8)
    if r:
        ax.text(st["width_mm"] + 6, top - length / 2,
                "encased\ncolumns\nr %g mm\nl %g mm" % (r, length), fontsize=8, color=MEMBRANE, va="center")
    n_sand, n_agg = (discs["material"] == "sand").sum(), (discs["material"] == "aggregate").sum()
    ax.set_title("Case %s as built (%s scale, seed %d): %d sand and %d aggregate discs, membrane in blue"
                 % (st["case"], st["scale"], st["seed"], n_sand, n_agg), fontsize=10)
    ax.set_xlim(-10, st["width_mm"] + 75)
    ax.set_ylim(-10, surface + 70)
    ax.set_aspect("equal")
    ax.set_xlabel("x, mm")
    ax.set_ylabel("height, mm")
    fig.tight_layout()
    return save_small(fig, out)


def course_figure(folder, out):
    """A published study's settlement and n at each cycle's peak, per case: the mean over the
    deposits (line) and their range (band); the paper's values after 1500 cycles at the right."""
    cycles = pd.read_csv(os.path.join(folder, "cycles.csv"))
    with open(os.path.join(folder, "provenance.json")) as fh:
        prov = json.load(fh)
    fig, (ax_w, ax_n) = plt.subplots(1, 2, figsize=(10.0, 4.2))
    for case, c in cycles.groupby("case"):
        colour = CASE_COLOURS.get(case, None)
        for ax, col in ((ax_w, "settlement_peak_mm"), (ax_n, "stress_ratio")):
            g = c.groupby("cycle")[col]
            mean = g.mean()
            ax.plot(mean.index, mean.values, "-o", ms=3, color=colour, label=case)
            if c["seed"].nunique() > 1:
                ax.fill_between(mean.index, g.min().values, g.max().values, color=colour, alpha=0.15, lw=0)
    last = cycles["cycle"].max()
    for case, row in TABLE3.items():
        ax_w.plot([last + 1.2], [row[3]], marker="s", color=CASE_COLOURS[case], ls="none")
    for case, n in TABLE2.items():
        ax_n.plot([last + 1.2], [n], marker="s", color=CASE_COLOURS[case], ls="none")
    for ax, label in ((ax_w, "settlement at the peak, mm"), (ax_n, "n at the peak (A: its reading in D's footprints)")):
        ax.set_xlabel("cycle (squares at the right: the paper after 1500 cycles)")
        ax.set_ylabel(label)
        ax.set_xlim(0.5, last + 1.7)
        ax.grid(alpha=0.3)
    ax_w.set_yscale("log")
    from matplotlib.ticker import FormatStrFormatter
    ax_w.yaxis.set_major_formatter(FormatStrFormatter("%g"))
    lo, hi = ax_w.get_ylim()
    if hi / lo < 50:            # the minor ticks labelled only where the axis spans under 1.7 decades
        ax_w.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
    else:
        from matplotlib.ticker import NullFormatter
        ax_w.yaxis.set_minor_formatter(NullFormatter())
    ax_w.legend(ncol=3, fontsize=8)
    deposits = ("mean of %d deposits (band: their range)" % len(prov["seeds"]) if len(prov["seeds"]) > 1
                else "one deposit")
    fig.suptitle("%s, %s scale: %s; commit %s, %s" % (prov["variant"], prov["scale"], deposits, prov["commit"],
                                                      prov["date"]), fontsize=10)
    fig.tight_layout()
    return save_small(fig, out)


def bulge_figure(folder, out, case="D"):
    """A published study's bulge profile of ``case`` after the last cycle (bulges.csv): the radial
    bulge (half the widening: both sides' outward motion over two) against the depth below the
    column's top, each deposit and their mean; the paper's r_e - r of the case (Table 3) beside it."""
    bulges = pd.read_csv(os.path.join(folder, "bulges.csv"))
    with open(os.path.join(folder, "provenance.json")) as fh:
        prov = json.load(fh)
    b = bulges[bulges["case"] == case]
    if b.empty:
        raise SystemExit("doc_figures bulge: %s holds no profile of case %s" % (folder, case))
    fig, ax = plt.subplots(figsize=(5.6, 4.8))
    for k, (_seed, s) in enumerate(b.groupby("seed")):
        ax.plot(s["widening_mm"] / 2, s["depth_mm"], "-", lw=0.9, color="0.6", label="each deposit" if k == 0 else None)
    mean = b.groupby("depth_mm")["widening_mm"].mean() / 2
    ax.plot(mean.values, mean.index, "-o", ms=3, color=CASE_COLOURS.get(case, "k"), lw=1.6, label="mean")
    r, re = TABLE3[case][0], TABLE3[case][1]
    ax.axvline(re - r, color="C3", ls="--", lw=1.2, label="paper: r_e - r = %.2f mm" % (re - r))
    ax.axvline(0.0, color="k", lw=0.6)
    ax.invert_yaxis()
    ax.set_xlabel("radial bulge after cycle %d, mm" % int(b["cycle"].max()))
    ax.set_ylabel("depth below the column's top, mm")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    n = b["seed"].nunique()
    ax.set_title("case %s, %s, %s scale, %s\ncommit %s, %s" % (
        case, prov["variant"], prov["scale"], "%d deposits" % n if n > 1 else "one deposit", prov["commit"],
        prov["date"]), fontsize=9)
    fig.tight_layout()
    return save_small(fig, out)


def ground_map(folder, out):
    """The screen's grounds (docs/data/regime_screen/<scale>/<level>/A_seed<k>_single.json): the
    control's settlement at the peak of one slow loading over its elastic twin's, against the
    ground's area fraction; one marker per level and deposit, the dense ground's and the paper's
    (its settlements over the same twin, 100-150) for reference."""
    import glob
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "*", "A_seed*_single.json"))):
        with open(path) as fh:
            r = json.load(fh)
        rows.append({"level": r["level"], "seed": r["seed"], "area_fraction": r["area_fraction"],
                     "over_twin": r["w_peak_mm"] / r["w_twin_mm"]})
    if not rows:
        raise SystemExit("doc_figures ground-map: no control's record under %s" % folder)
    df = pd.DataFrame(rows)
    fig, ax = plt.subplots(figsize=(8.4, 4.6))
    markers = "osD^v<>ph*"
    for k, (level, g) in enumerate(df.groupby("level", sort=True)):
        ax.plot(g["area_fraction"], g["over_twin"], ls="none", marker=markers[k % len(markers)], ms=6,
                color="C%d" % (k % 10), label="%s (%d)" % (level, len(g)))
    ax.axhspan(100, 150, color="C3", alpha=0.12, lw=0)
    ax.text(df["area_fraction"].min(), 122, "the paper's settlements over the same twin, after 1500 cycles",
            fontsize=8, color="C3", va="center")
    ax.set_yscale("log")
    ax.set_xlabel("the ground's area fraction")
    ax.set_ylabel("A's settlement at the peak over its elastic twin's")
    ax.grid(alpha=0.3, which="both")
    ax.set_ylim(top=300)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), title="level (deposits)", title_fontsize=7)
    ax.set_title("one slow loading of the control per level and deposit (the screen)", fontsize=9)
    fig.tight_layout()
    return save_small(fig, out)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.doc_figures", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="figure", required=True)
    p = sub.add_parser("model", help="a built case as the DEM holds it")
    p.add_argument("state_dir", help="a build_state.py dump (state.json, state_discs.csv)")
    p.add_argument("--out", required=True)
    p = sub.add_parser("course", help="a published study's settlement and n over the cycles")
    p.add_argument("folder", help="docs/data/study/<variant>/<scale>")
    p.add_argument("--out", required=True)
    p = sub.add_parser("bulge", help="a published study's bulge profile of a column case")
    p.add_argument("folder", help="docs/data/study/<variant>/<scale>")
    p.add_argument("--case", default="D")
    p.add_argument("--out", required=True)
    p = sub.add_parser("ground-map", help="the screen's grounds: the control over its twin against the area fraction")
    p.add_argument("folder", help="docs/data/regime_screen/<scale>")
    p.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    needs = {"model": lambda: [a.state_dir, os.path.join(a.state_dir, "state.json")],
             "course": lambda: [os.path.join(a.folder, "cycles.csv")],
             "bulge": lambda: [os.path.join(a.folder, "bulges.csv")],
             "ground-map": lambda: [a.folder]}[a.figure]()
    for path in needs:
        if not os.path.exists(path):
            ap.error("%s does not exist" % path)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    made = {"model": lambda: model_picture(a.state_dir, a.out), "course": lambda: course_figure(a.folder, a.out),
            "bulge": lambda: bulge_figure(a.folder, a.out, a.case),
            "ground-map": lambda: ground_map(a.folder, a.out)}[a.figure]()
    print("wrote", made)
    return 0


if __name__ == "__main__":
    sys.exit(main())
