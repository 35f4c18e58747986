"""The screen of the paper's unstated choices: one row per run, and the table of every level.

    python -m analysis.regime_screen single-row --config CFG --level L --case A --seed 1 --run DIR \
        --packing P --materials M --twin TWIN.csv --fingerprint F --out ROW.json
    python -m analysis.regime_screen cycles-row --config CFG --level L --case A --seed 1 --run DIR/cycles \
        --fingerprint F --out ROW.json
    python -m analysis.regime_screen table --screen configs/regime_screen.yaml --rows ROW.json ... \
        --out-csv T.csv --out-md T.md
    python -m analysis.regime_screen publish [--results results/screen] [--records docs/data/regime_screen]
    python -m analysis.regime_screen micro-args --calibration sand.json --friction-deg 26.565

A run's row (rules/screen.smk makes them) holds what the table compares: the plate's settlement
at the peak of one slow loading and the part recovered on unloading, n at the peak, the plate's
contacts, the build's zero-load drift, the ground's area fraction and coordination, the column's
bulge at the peak; for the control, the same loading at half the ramp time (the rate band); for a
cycled run, the settlement and n at each cycle's peak. ``publish`` copies the rows into the
committed records (with the commit, date and machine) that the docs' table is made from.
"""
import argparse
import glob
import json
import os
import sys

import numpy as np
import pandas as pd

from analysis import bulge
from analysis.case_summary import BULGE_BIN_MM
from analysis.dem_io import read_encasement, read_history, read_run, read_single_loading
from analysis.provenance import provenance
from gesc.config import load_config
from gesc.screen import control_level, load_screen


def _read_json(path):
    with open(path) as fh:
        return json.load(fh)


def _write_json(path, data):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".tmp", "w") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
        fh.write("\n")
    os.replace(path + ".tmp", path)


def _macro(materials, name):
    """The E (MPa), nu and phi (deg) the biaxial tests measured for a material of a calibration directory."""
    m = _read_json(os.path.join(materials, name + ".json"))["macro"]
    return m.get("youngs_modulus_MPa"), m.get("poisson_ratio"), m.get("friction_angle_deg")


def sample_state(materials):
    """The sand's calibration in a calibration directory: its samples' preparation, their area
    fraction and coordination consolidated at the lowest confining stress (the chosen iteration's),
    and the contact normal stiffness kn (N/m)."""
    m = _read_json(os.path.join(materials, "sand.json"))
    its = m.get("iterations") or []
    chosen = m.get("chosen_iteration") or len(its)
    state = {}
    if its:
        tests = its[min(max(chosen, 1), len(its)) - 1].get("tests", {})
        if tests:
            state = tests[min(tests, key=float)].get("consolidated", {})
    return {"sample_preparation": m.get("sample", {}).get("preparation", "frictionless"),
            "sample_area_fraction": state.get("area_fraction"), "sample_coordination": state.get("coordination"),
            "sand_kn_N_per_m": m.get("micro", {}).get("kn_N_per_m")}


def peak_bulge(case, cfg, before_dir, after_dir, phi_a_deg):
    """(largest widening in mm, its depth below the head in mm, r_e - r in mm, l0 in mm) of a column
    case between two state dumps of one build (the built scene, the peak of the loading)."""
    from analysis.ground_state import read_state
    before, after = read_state(before_dir), read_state(after_dir)
    top = cfg["model"]["height_mm"] - cfg["model"]["cushion_thickness_mm"]
    profile = bulge.bulge_profile(bulge.encasement_from_states(before, after), top, BULGE_BIN_MM)
    widening, depth = bulge.maximum_bulge(profile)
    c = cfg["cases"][case]
    l0, re = bulge.fitted_equivalent_radius(profile, c["column_radius_mm"], phi_a_deg, c["column_length_mm"])
    return widening, depth, re - c["column_radius_mm"], l0


def single_row(cfg, level, case, seed, run, packing, materials, twin, fingerprint):
    """The row of one case's single loading (``run``/single, and for the control ``run``/single_fast)."""
    s = read_single_loading(os.path.join(run, "single"))
    stats = _read_json(packing + ".json")
    twin = pd.read_csv(twin).set_index("case")
    control = next(n for n, c in cfg["cases"].items() if c["column_radius_mm"] is None)
    E_s, nu_s, phi_s = _macro(materials, "sand")
    row = {
        "kind": "single", "level": level, "case": case, "seed": int(seed), "fingerprint": fingerprint,
        "w_peak_mm": s["settlement_peak_mm"], "w_max_mm": s["settlement_max_mm"],
        "w_recovered_mm": s["settlement_recovered_mm"],
        "recovered_fraction": s["settlement_recovered_mm"] / s["settlement_max_mm"],
        "n_peak": s["stress_ratio_peak"], "membrane_share_peak": s.get("encasement_load_share_peak"),
        "plate_contacts_peak": s.get("plate_contacts_peak"), "max_inertial_number": s["max_inertial_number"],
        "zero_load_drift_mm": s.get("zero_load_drift_mm"), "dt_s": s["dt_s"], "ramp_s": s["ramp_time_s"],
        "w_twin_mm": float(twin.loc[case, "w_mm"]), "w_twin_control_mm": float(twin.loc[control, "w_mm"]),
        "deposit": stats.get("deposit", "frictionless_first"), "area_fraction": stats["area_fraction"],
        "coordination": stats["mean_coordination"], "radius_multiplier": stats.get("radius_multiplier", 1.0),
        "sand_E_MPa": E_s, "sand_nu": nu_s, "sand_phi_deg": phi_s,
        "sand_contact_friction_deg": stats["contact_law"]["friction_deg"] if "contact_law" in stats else None,
        "gravity_m_per_s2": cfg["model"]["gravity_m_per_s2"], "column_build": s.get("column_build"),
        **sample_state(materials),
    }
    fast = os.path.join(run, "single_fast")
    if os.path.exists(os.path.join(fast, "single_loading.json")):
        f = read_single_loading(fast)
        row.update(w_peak_fast_mm=f["settlement_peak_mm"], ramp_fast_s=f["ramp_time_s"])
    if cfg["cases"][case]["column_radius_mm"] is not None:
        phi_a = _macro(materials, "aggregate")[2]
        w, d, dre, l0 = peak_bulge(case, cfg, os.path.join(run, "built_state"), os.path.join(run, "single", "at_peak"),
                                   phi_a)
        row.update(bulge_max_mm=w, bulge_depth_mm=d, re_minus_r_mm=dre, l0_mm=l0)
    return row


def cycles_row(cfg, level, case, seed, run, fingerprint):
    """The row of one case's cycles: settlement and n at each cycle's peak, the bulge after the last."""
    info, hist = read_run(run), read_history(run)
    w = [float(x) for x in hist["settlement_peak_mm"]]
    row = {"kind": "cycles", "level": level, "case": case, "seed": int(seed), "fingerprint": fingerprint,
           "cycles": len(w), "cycle_model_time_s": info.get("cycle_model_time_s"),
           "w_peak_mm": w, "increments_mm": list(np.diff(w)),
           "n": [float(x) for x in hist["stress_ratio"]],
           "membrane_share": [float(x) for x in hist["encasement_load_share"]]}
    if cfg["cases"][case]["column_radius_mm"] is not None:
        top = cfg["model"]["height_mm"] - cfg["model"]["cushion_thickness_mm"]
        profile = bulge.bulge_profile(read_encasement(run), top, BULGE_BIN_MM)
        row["bulge_max_mm"], row["bulge_depth_mm"] = bulge.maximum_bulge(profile)
    return row


def _spread(values, fmt="%.3g"):
    """'mean (min-max)' of the finite values; one value alone; '-' for none."""
    v = [x for x in values if x is not None and np.isfinite(x)]
    if not v:
        return "-"
    if len(v) == 1:
        return fmt % v[0]
    return (fmt + " (" + fmt + "–" + fmt + ")") % (np.mean(v), min(v), max(v))


def level_rows(screen, rows, control):
    """Per level and seed, the quantities the table compares (a DataFrame, one row per level and seed);
    ``control``: the name of the control case."""
    by = {(r["level"], r["case"], r["seed"], r["kind"]): r for r in rows}
    out = []
    for level, lv in screen["levels"].items():
        other = control_level(screen, level)
        column = next((c for c in lv["cases"] if c != control), None)
        for seed in screen["seeds"]:
            a, d = by.get((other, control, seed, "single")), by.get((level, column, seed, "single"))
            ac, dc = by.get((other, control, seed, "cycles")), by.get((level, column, seed, "cycles"))
            if a is None:
                continue
            rec = {"level": level, "seed": seed, "ground": lv["ground"],
                   "area_fraction": (d or a)["area_fraction"], "coordination": (d or a)["coordination"],
                   "sand_phi_deg": a["sand_phi_deg"], "sand_E_MPa": a.get("sand_E_MPa"),
                   "sample_area_fraction": a.get("sample_area_fraction"), "sample_coordination": a.get("sample_coordination"),
                   "A_over_twin": a["w_peak_mm"] / a["w_twin_mm"], "A_recovered": a["recovered_fraction"],
                   "A_fast_over_slow": a.get("w_peak_fast_mm", np.nan) / a["w_peak_mm"],
                   "contacts_A": a["plate_contacts_peak"], "drift_A_um": 1000 * (a["zero_load_drift_mm"] or np.nan)}
            if d is not None:
                rec.update({"D_against_A_pct": 100 * (d["w_peak_mm"] / a["w_peak_mm"] - 1), "n_D": d["n_peak"],
                            "n_D_over_A": d["n_peak"] / a["n_peak"], "contacts_D": d["plate_contacts_peak"],
                            "bulge_D_mm": d.get("bulge_max_mm"), "bulge_depth_D_mm": d.get("bulge_depth_mm"),
                            "re_minus_r_D_mm": d.get("re_minus_r_mm"),
                            "drift_D_um": 1000 * (d["zero_load_drift_mm"] or np.nan)})
            if ac is not None and (other == level or dc is not None):     # (a level's own cycles)
                rec.update({"A10_over_twin": ac["w_peak_mm"][-1] / a["w_twin_mm"],
                            "A_increment_first_mm": ac["increments_mm"][0], "A_increment_last_mm": ac["increments_mm"][-1]})
            if ac is not None and dc is not None:
                vs = [100 * (x / y - 1) for x, y in zip(dc["w_peak_mm"], ac["w_peak_mm"], strict=True)]
                rec.update({"D_against_A_first_pct": vs[0], "D_against_A_last_pct": vs[-1],
                            "n_D_first": dc["n"][0], "n_D_last": dc["n"][-1],
                            "n_D_over_A_last": dc["n"][-1] / ac["n"][-1],
                            "bulge_D_last_mm": dc.get("bulge_max_mm")})
            out.append(rec)
    return pd.DataFrame(out)


SINGLE_COLUMNS = [  # (column of level_rows, heading, format): the single slow loading
    ("area_fraction", "area fraction", "%.3f"), ("coordination", "coordination", "%.2f"),
    ("sample_area_fraction", "sample's area fraction", "%.3f"), ("sample_coordination", "sample's coordination", "%.2f"),
    ("sand_E_MPa", "E_s, MPa", "%.3g"), ("sand_phi_deg", "φ_s, °", "%.1f"),
    ("A_over_twin", "A over its twin", "%.3g"), ("A_recovered", "A recovered", "%.2f"),
    ("A_fast_over_slow", "A at half the ramp over A", "%.3g"),
    ("D_against_A_pct", "D against A, %", "%.3g"), ("n_D", "n_D", "%.3g"), ("n_D_over_A", "n_D over A's reading", "%.3g"),
    ("contacts_A", "plate contacts A", "%.0f"), ("contacts_D", "plate contacts D", "%.0f"),
    ("bulge_D_mm", "D's largest bulge, mm", "%.2g"), ("bulge_depth_D_mm", "at depth, mm", "%.0f"),
    ("re_minus_r_D_mm", "r_e − r, mm", "%.2g"),
    ("drift_A_um", "drift A, µm", "%.2g"), ("drift_D_um", "drift D, µm", "%.2g"),
]
CYCLE_COLUMNS = [  # the 10 cycles, of the levels whose control yields
    ("A10_over_twin", "A at cycle 10 over its twin", "%.3g"),
    ("A_increment_first_mm", "A: cycle 2 adds, mm", "%.3g"), ("A_increment_last_mm", "A: the last cycle adds, mm", "%.3g"),
    ("D_against_A_first_pct", "D against A, cycle 1, %", "%.3g"),
    ("D_against_A_last_pct", "D against A, last cycle, %", "%.3g"),
    ("n_D_first", "n_D, cycle 1", "%.3g"), ("n_D_last", "n_D, last cycle", "%.3g"),
    ("n_D_over_A_last", "n_D over A's, last cycle", "%.3g"),
    ("bulge_D_last_mm", "D's largest bulge, last cycle, mm", "%.2g"),
]
TABLE_COLUMNS = SINGLE_COLUMNS + CYCLE_COLUMNS


def _markdown(screen, df, columns, only_measured=False):
    """One row per level of ``screen``; ``only_measured``: leave out the levels (and seeds) with
    none of ``columns`` measured."""
    lines = ["| level | seeds | " + " | ".join(h for _, h, _ in columns) + " |",
             "|---|---|" + "---|" * len(columns)]
    present = [c for c, _, _ in columns if c in df]
    for level in screen["levels"]:
        sub = df[df["level"] == level] if len(df) else df
        if only_measured:
            sub = sub[sub[present].notna().any(axis=1)] if present and not sub.empty else sub.iloc[0:0]
            if sub.empty:
                continue
        if sub.empty:
            lines.append("| %s | 0 |" % level + " - |" * len(columns))
            continue
        cells = [_spread(sub[c].tolist(), f) if c in sub else "-" for c, _, f in columns]
        lines.append("| %s | %d | %s |" % (level, len(sub), " | ".join(cells)))
    return "\n".join(lines) + "\n"


def screen_table(screen, rows, control, columns=None):
    """(per-seed DataFrame, Markdown table: one row per level, each column 'mean (min–max)' over the
    seeds). ``columns``: a list like :data:`SINGLE_COLUMNS` (default: all); with
    :data:`CYCLE_COLUMNS` only the levels with cycles are listed."""
    df = level_rows(screen, rows, control)
    return df, _markdown(screen, df, columns or TABLE_COLUMNS, only_measured=columns is CYCLE_COLUMNS)


def publish(results, records):
    """Copy every row under ``results`` (<scale>/<level>/<case>/seed<k>/<kind>_row.json) into
    ``records`` (<scale>/<level>/<case>_seed<k>_<kind>.json), with the provenance the row was made
    with (or, for a row without one, today's); a record equal to its row is left as it is. Returns
    the paths written."""
    written, prov = [], provenance()
    for path in sorted(glob.glob(os.path.join(results, "*", "*", "*", "seed*", "*_row.json"))):
        scale, level, case, seed = path.split(os.sep)[-5:-1]
        row = _read_json(path)
        target = os.path.join(records, scale, level, "%s_%s_%s.json" % (case, seed, row["kind"]))
        if os.path.exists(target):
            old = _read_json(target)
            if old == dict(old, **row):       # the record holds the row (and, without its own, a provenance)
                continue
        row = dict(prov, **row)
        _write_json(target, row)
        written.append(target)
    return written


def calibration_summary(path):
    """A sand calibration (biaxial.py's JSON) in brief: the samples' preparation, the targets, and per
    iteration the micro-parameters, the macro values and the samples' state at each confinement."""
    m = _read_json(path)
    its = []
    for it in m.get("iterations", []):
        its.append({"micro": it.get("micro"),
                    "macro": {k: it.get("macro", {}).get(k) for k in ("youngs_modulus_MPa", "poisson_ratio",
                                                                     "friction_angle_deg")},
                    "consolidated": {k: v.get("consolidated") for k, v in it.get("tests", {}).items()},
                    "within_tolerance": it.get("within_tolerance")})
    return {"sample": m.get("sample"), "targets": m.get("targets"), "converged": m.get("converged"),
            "chosen_iteration": m.get("chosen_iteration"), "micro": m.get("micro"), "iterations": its}


def publish_materials(results, records, prov):
    """The sand calibrations of the screen (<scale>/materials/<name>/sand.json) and of the study it
    reads (``calibrated``: results/<scale>/materials/sand.json), in brief, as records under
    ``records``/<scale>/<name>.json. Returns the paths written."""
    written = []
    found = [(p.split(os.sep)[-4], p.split(os.sep)[-2], p)
             for p in glob.glob(os.path.join(results, "*", "materials", "*", "sand.json"))]
    found += [(scale, "calibrated", os.path.join(os.path.dirname(results), scale, "materials", "sand.json"))
              for scale in sorted({f[0] for f in found})]
    for scale, name, path in sorted(found):
        if not os.path.exists(path):
            continue
        summary = calibration_summary(path)
        made_with = os.path.join(os.path.dirname(path), "fingerprint.txt")
        if name != "calibrated" and os.path.exists(made_with):
            with open(made_with) as fh:
                summary["fingerprint"] = fh.read().strip()
        target = os.path.join(records, scale, name + ".json")
        made_by = prov
        if os.path.exists(target):
            old = _read_json(target)
            content = {k: v for k, v in old.items() if k not in prov and k != "fingerprint"}
            if content == {k: v for k, v in summary.items() if k != "fingerprint"}:
                if "fingerprint" in old or "fingerprint" not in summary:
                    continue                # the same calibration, recorded (a record keeps its fingerprint)
                # the same calibration, recorded before its fingerprint was: it keeps its provenance
                made_by = {k: old[k] for k in prov if k in old}
        _write_json(target, dict(summary, **made_by))
        written.append(target)
    return written


def micro_args(calibration, friction_deg=None):
    """biaxial.py's arguments for a sand of the calibration's kn and ks/kn at its own contact friction
    or ``friction_deg``."""
    m = _read_json(calibration)["micro"]
    return "--kn %r --ks-ratio %r --friction-deg %r" % (m["kn_N_per_m"], m["ks_ratio"],
                                                        m["friction_deg"] if friction_deg is None else friction_deg)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.regime_screen", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="job", required=True)
    for job in ("single-row", "cycles-row"):
        p = sub.add_parser(job)
        for key in ("--config", "--level", "--case", "--run", "--fingerprint", "--out"):
            p.add_argument(key, required=True)
        p.add_argument("--seed", type=int, required=True)
        if job == "single-row":
            for key in ("--packing", "--materials", "--twin"):
                p.add_argument(key, required=True)
    p = sub.add_parser("table")
    p.add_argument("--screen", required=True)
    p.add_argument("--rows", nargs="+", required=True)
    p.add_argument("--out-csv", required=True)
    p.add_argument("--out-md", required=True)
    p = sub.add_parser("publish")
    p.add_argument("--results", default="results/screen")
    p.add_argument("--records", default="docs/data/regime_screen")
    p.add_argument("--material-records", default="docs/data/regime_screen_materials")
    p = sub.add_parser("micro-args")
    p.add_argument("--calibration", required=True)
    p.add_argument("--friction-deg", type=float, default=None, help="default: the calibration's own")
    a = ap.parse_args(argv)
    if a.job in ("single-row", "cycles-row"):
        cfg = load_config(a.config)
        row = (single_row(cfg, a.level, a.case, a.seed, a.run, a.packing, a.materials, a.twin, a.fingerprint)
               if a.job == "single-row" else cycles_row(cfg, a.level, a.case, a.seed, a.run, a.fingerprint))
        row.update(provenance())           # the code, date and machine the run's row was made with
        _write_json(a.out, row)
        print(json.dumps(row, indent=1))
    elif a.job == "table":
        cfg = load_config()
        screen = load_screen(a.screen, cfg["cases"])
        control = next(n for n, c in cfg["cases"].items() if c["column_radius_mm"] is None)
        rows = [_read_json(p) for p in a.rows]
        df, single = screen_table(screen, rows, control, SINGLE_COLUMNS)
        md = "One slow loading\n\n" + single + "\n10 cycles\n\n" + screen_table(screen, rows, control, CYCLE_COLUMNS)[1]
        df.to_csv(a.out_csv, index=False)
        with open(a.out_md, "w") as fh:
            fh.write(md)
        print(md)
    elif a.job == "publish":
        for path in publish(a.results, a.records) + publish_materials(a.results, a.material_records, provenance()):
            print("recorded", path)
    else:
        print(micro_args(a.calibration, a.friction_deg))


if __name__ == "__main__":
    sys.exit(main())
