"""A study's small summary, committed under docs/data/study/<variant>/<scale>/, that the user pages'
tables are made from (analysis/doc_tables.py), so that no two pages disagree.

    python -m analysis.publish_study results/quick [--records docs/data/study]
    python -m analysis.publish_study results/paper_regime/quick

writes, from a finished study's directory, ``table2.csv`` and ``table3.csv`` (as the study wrote
them), ``cycles.csv`` (every case and seed: the settlement at each cycle's peak and at its end,
n at the peak, in mm), ``summaries.csv`` (every case and seed: what its run summary reports, the
largest bulge and its depth among it), ``bulges.csv`` (every column case and seed: the bulge profile
after the last cycle, :func:`bulges_table`), ``elastic_twin.csv`` (the twin's settlements), ``ground.csv`` (each deposit's area fraction and
coordination), ``trends.csv`` (the paper's trends checked, analysis.trends), ``calibration_sand.json`` (the sand's calibration in brief), ``step_search.json`` (the search of the model
time per cycle, where the study ran one) and
``provenance.json`` (the variant, scale, seeds, model time per cycle, the command, the commit,
date and machine). A study that is not finished (a table or a run missing) is refused
by name, so that no half-study is recorded.
"""
import argparse
import datetime
import json
import os
import shutil
import sys

import pandas as pd

from analysis.dem_io import IncompleteRun, read_history
from analysis.provenance import provenance
from analysis.regime_screen import calibration_summary

CYCLE_COLUMNS = ["settlement_peak_mm", "settlement_residual_mm", "stress_ratio"]
# what each case's run summary (analysis/<case>/seed<k>/summary.json) gives the summary
SUMMARY_COLUMNS = ["case", "seed", "r_mm", "l_mm", "w_dem_mm", "w_first_peak_mm", "accumulated_mm", "w_residual_mm",
                   "n_limit", "encasement_load_share", "re_mm", "max_bulge_mm", "max_bulge_depth_mm",
                   "w_dem_2T_mm", "accumulated_2T_mm", "w_1500_band_lo_mm", "w_1500_band_hi_mm",
                   "loading_inertial_number", "cycle_model_time_s", "steps_per_cycle", "steps_per_cycle_source", "wall_s"]


BULGE_COLUMNS = ["depth_mm", "left_mm", "right_mm", "widening_mm", "n", "cycle"]


def bulges_table(study_dir, cfg):
    """Every column case's and seed's bulge profile after the last cycle (analysis/<case>/seed<k>/bulge.csv):
    case, seed and its columns (mm, from the column's top; widening: both sides' outward motion)."""
    frames = []
    for case, c in sorted(cfg["cases"].items()):
        if c["column_radius_mm"] is None:
            continue
        for seed in cfg["seeds"]:
            path = os.path.join(study_dir, "analysis", case, "seed%d" % seed, "bulge.csv")
            if not os.path.exists(path):
                raise SystemExit("publish_study: %s is missing: finish the study first" % path)
            b = pd.read_csv(path)
            frames.append(b[BULGE_COLUMNS].assign(case=case, seed=seed))
    cols = ["case", "seed"] + BULGE_COLUMNS
    return pd.concat(frames, ignore_index=True)[cols] if frames else pd.DataFrame(columns=cols)


def study_identity(study_dir):
    """(variant, scale, effective DEM config) of a study's results directory."""
    path = os.path.join(study_dir, "config", "dem.json")
    if not os.path.exists(path):
        raise SystemExit("publish_study: %s has no config/dem.json: not a study's results directory" % study_dir)
    with open(path) as fh:
        cfg = json.load(fh)
    return cfg.get("model_variant", "dense_elastic"), cfg["scale"], cfg


def cycles_table(study_dir, cfg):
    """One row per case, seed and cycle of the study's runs (a DataFrame)."""
    frames = []
    for case in sorted(cfg["cases"]):
        for seed in cfg["seeds"]:
            run = os.path.join(study_dir, "dem", case, "seed%d" % seed)
            try:
                h = read_history(run)
            except (IncompleteRun, OSError) as err:
                raise SystemExit("publish_study: the run of case %s, seed %d is not finished (%s): finish the"
                                 " study first" % (case, seed, err)) from err
            frames.append(pd.DataFrame({"case": case, "seed": seed, "cycle": h["cycle"],
                                        **{c: h[c] for c in CYCLE_COLUMNS if c in h}}))
    return pd.concat(frames, ignore_index=True)


def summaries_table(study_dir, cfg):
    """One row per case and seed of the study's run summaries (a DataFrame of SUMMARY_COLUMNS)."""
    rows = []
    for case in sorted(cfg["cases"]):
        for seed in cfg["seeds"]:
            path = os.path.join(study_dir, "analysis", case, "seed%d" % seed, "summary.json")
            if not os.path.exists(path):
                raise SystemExit("publish_study: %s is missing: finish the study first" % path)
            with open(path) as fh:
                summ = json.load(fh)
            rows.append({k: summ.get(k) for k in SUMMARY_COLUMNS})
    return pd.DataFrame(rows, columns=SUMMARY_COLUMNS)


def seeds_run_beyond_the_config(study_dir, cfg):
    """Seeds not in the study's config for which every case has a finished run (run.json). The
    config under results/<variant>/<scale>/config/ is rewritten by any workflow started there, with
    the config files it was given: where it no longer names seeds the study ran, a record made from
    it would silently leave them out."""
    import glob
    found = {int(os.path.basename(d)[4:]) for d in glob.glob(os.path.join(study_dir, "dem", "*", "seed*"))
             if os.path.basename(d)[4:].isdigit()}
    return sorted(s for s in found - set(cfg["seeds"])
                  if all(os.path.exists(os.path.join(study_dir, "dem", c, "seed%d" % s, "run.json")) for c in cfg["cases"]))


def publish(study_dir, records="docs/data/study", command=None):
    """Write the summary of ``study_dir``; returns the directory written."""
    variant, scale, cfg = study_identity(study_dir)
    extra = seeds_run_beyond_the_config(study_dir, cfg)
    if extra:
        raise SystemExit("publish_study: %s holds finished runs of seeds %s that its config (seeds %s) does not name:"
                         " the config was rewritten by a workflow started with other config files; run `make"
                         " publish` with the study's own (e.g. CONFIGFILES=configs/three_deposits.yaml)"
                         % (study_dir, extra, cfg["seeds"]))
    for name in ("table2.csv", "table3.csv"):
        if not os.path.exists(os.path.join(study_dir, name)):
            raise SystemExit("publish_study: %s is missing: finish the study first" % os.path.join(study_dir, name))
    cycles = cycles_table(study_dir, cfg)
    summaries = summaries_table(study_dir, cfg)
    bulges = bulges_table(study_dir, cfg)
    twin = os.path.join(study_dir, "elastic_twin.csv")
    if not os.path.exists(twin):
        raise SystemExit("publish_study: %s is missing: finish the study first" % twin)
    ground = []
    for seed in cfg["seeds"]:
        path = os.path.join(study_dir, "packing", "seed%d.txt.json" % seed)
        if not os.path.exists(path):
            raise SystemExit("publish_study: %s is missing: finish the study first" % path)
        with open(path) as fh:
            st = json.load(fh)
        ground.append({"seed": seed, **{k: st.get(k) for k in ("deposit", "particles", "area_fraction",
                                                              "mean_coordination", "radius_multiplier")}})
    out = os.path.join(records, variant, scale)
    if os.path.isdir(out):                  # the record is the study's whole: nothing of an earlier one stays
        shutil.rmtree(out)
    os.makedirs(out)
    for name in ("table2.csv", "table3.csv"):
        pd.read_csv(os.path.join(study_dir, name)).to_csv(os.path.join(out, name), index=False, float_format="%.6g")
    # the paper's trends as the workflow checked them (analysis.trends), where the study wrote them
    if os.path.exists(os.path.join(study_dir, "trends.csv")):
        shutil.copy(os.path.join(study_dir, "trends.csv"), os.path.join(out, "trends.csv"))
    cycles.to_csv(os.path.join(out, "cycles.csv"), index=False, float_format="%.6g")
    summaries.to_csv(os.path.join(out, "summaries.csv"), index=False, float_format="%.6g")
    bulges.to_csv(os.path.join(out, "bulges.csv"), index=False, float_format="%.6g")
    pd.read_csv(twin).to_csv(os.path.join(out, "elastic_twin.csv"), index=False, float_format="%.6g")
    # each deposit's state (the packing's record) and the sand's calibration in brief: the samples'
    # state against the ground's
    pd.DataFrame(ground).to_csv(os.path.join(out, "ground.csv"), index=False, float_format="%.6g")
    sand = os.path.join(study_dir, "materials", "sand.json")
    if os.path.exists(sand):
        with open(os.path.join(out, "calibration_sand.json"), "w") as fh:
            json.dump(calibration_summary(sand), fh, indent=1, sort_keys=True)
            fh.write("\n")
    # the search of the model time per cycle, where the study ran one (its table: validation.rate_search),
    # with the day it was made and whether the runs took their time from it
    search = os.path.join(study_dir, "steps_per_cycle.json")
    if os.path.exists(search):
        with open(search) as fh:
            found = json.load(fh)
        used = bool(summaries["steps_per_cycle_source"].astype(str).str.startswith("steps-per-cycle search").all())
        made = datetime.date.fromtimestamp(os.path.getmtime(search)).isoformat()
        with open(os.path.join(out, "step_search.json"), "w") as fh:
            json.dump({"search": found, "used_by_the_runs": used, "date": made}, fh, indent=1, sort_keys=True)
            fh.write("\n")
    # the model time per cycle the runs were loaded at (the search's or the config's)
    # (to three digits: a run's time per cycle is its whole steps times its own time step, within
    # 0.05 % of the time asked for)
    times = sorted({float("%.3g" % float(t)) for t in summaries["cycle_model_time_s"].dropna()})
    model_time = times[0] if len(times) == 1 else (times or None)
    meta = dict(provenance(), variant=variant, scale=scale, seeds=cfg["seeds"], cases=sorted(cfg["cases"]),
                cycles=int(cycles["cycle"].max()), cycle_model_time_s=model_time,
                command=command or "make study%s" % ("" if variant == "dense_elastic" else " VARIANT=%s" % variant))
    with open(os.path.join(out, "provenance.json"), "w") as fh:
        json.dump(meta, fh, indent=1, sort_keys=True)
        fh.write("\n")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.publish_study", description=__doc__.split("\n")[0])
    ap.add_argument("study_dir", help="a finished study's results directory (results/<scale> or results/<variant>/<scale>)")
    ap.add_argument("--records", default="docs/data/study", help="where the summaries are kept")
    ap.add_argument("--command", default=None, help="the command that made the study (default: make study [VARIANT=])")
    a = ap.parse_args(argv)
    print("recorded", publish(a.study_dir, a.records, a.command))
    return 0


if __name__ == "__main__":
    sys.exit(main())
