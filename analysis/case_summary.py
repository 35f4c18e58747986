"""One DEM run -> its engineering quantities: bulge profile, l0 and r_e, n, settlements.

    python -m analysis.case_summary --config CFG --case D --run results/quick/dem/D/seed1 \
        [--twice-the-time results/quick/dem/D/seed1/twice_the_time] --bulge OUT.csv --summary OUT.json

With ``--twice-the-time`` (the rate band: the same case at twice the model time per cycle) the
summary holds that run's settlement, accumulation and 1500-cycle extrapolation beside the run's
own, and the band of both.
"""
import argparse
import json
import math
import os
import sys

from analysis import bulge, settlement, stress_ratio
from analysis.dem_io import read_encasement, read_history, read_run, steps_per_cycle_source
from gesc.config import load_config
from gesc.units import MM
from theory.load_model import plate_pressure
from theory.paper_data import PAPER_CYCLES

BULGE_BIN_MM = 10.0


def extrapolation(hist):
    """The power-law and logarithmic extrapolations of a history to the paper's 1500 cycles (mm)."""
    try:
        w1, b, cov = settlement.power_law_fit(hist)
        w, lo, hi = settlement.extrapolate(w1, b, cov, PAPER_CYCLES)
        a, c = settlement.logarithmic_fit(hist)
    except ValueError:
        return {}
    return {"power_law_w1_mm": w1, "power_law_b": b, "w_1500_mm": w, "w_1500_lo_mm": lo, "w_1500_hi_mm": hi,
            "log_law_a_mm": a, "log_law_c_mm": c, "w_1500_log_mm": a + c * math.log(PAPER_CYCLES)}


def model_time_per_cycle(run):
    """The model time of one load cycle of a run (s), from its count and time step."""
    return run.get("cycle_model_time_s") or run["steps_per_cycle"] * run["dt_s"]


def rate_band(out, slow_dir):
    """The rate band: ``out`` (a run's summary) with the run at twice the model time per cycle beside it.

    Keys ending in ``_2T``: that run's settlement after the last cycle, what its cycles added after
    the first peak and its 1500-cycle power law (with the fit's 1-sigma range). The band of the
    1500-cycle settlement is the envelope of both runs' ranges: the rate and the fit together.
    """
    run, hist = read_run(slow_dir), read_history(slow_dir)
    if run["cycles"] != out["cycles"]:
        raise ValueError("the rate band's run (%s) has %d cycles, the study's %d: rerun it" % (
            slow_dir, run["cycles"], out["cycles"]))
    ext = extrapolation(hist)
    out.update({"cycle_model_time_2T_s": model_time_per_cycle(run), "w_dem_2T_mm": settlement.final_settlement(hist),
                "w_first_peak_2T_mm": settlement.first_peak_settlement(hist),
                "accumulated_2T_mm": settlement.accumulated_over_cycles(hist),
                "w_1500_2T_mm": ext.get("w_1500_mm", float("nan"))})
    if ext and "w_1500_lo_mm" in out:
        out["w_1500_band_lo_mm"] = min(out["w_1500_lo_mm"], ext["w_1500_lo_mm"])
        out["w_1500_band_hi_mm"] = max(out["w_1500_hi_mm"], ext["w_1500_hi_mm"])
    return out


def summarise(cfg, case_name, run_dir, slow_dir=None):
    case = cfg["cases"][case_name]
    run = read_run(run_dir)
    hist = read_history(run_dir)
    n, n_sd, n_cycles = stress_ratio.limit_stress_ratio(hist)
    out = {
        "case": case_name, "seed": run["seed"], "scale": cfg["scale"], "cycles": run["cycles"],
        "r_mm": case["column_radius_mm"], "l_mm": case["column_length_mm"],
        "w_dem_mm": settlement.final_settlement(hist),
        "w_residual_mm": float(hist["settlement_residual_mm"].iloc[-1]),
        "w_first_peak_mm": settlement.first_peak_settlement(hist),
        "accumulated_mm": settlement.accumulated_over_cycles(hist), "cycle_model_time_s": model_time_per_cycle(run),
        "n_limit": n, "n_limit_sd_over_cycles": n_sd, "n_limit_cycles": n_cycles,
        "encasement_load_share": stress_ratio.encasement_load_share(hist),
        "broken_bonds": run["broken_bonds"], "bonds": run["bonds"], "steps_per_cycle": run["steps_per_cycle"],
        "steps_per_cycle_source": steps_per_cycle_source(run),
        "wall_s": run["build_wall_s"] + run["loading_wall_s"], "zero_load_drift_mm": run["zero_load_drift_mm"],
    }
    # how quasi-static the cycles were: the inertial number of the last load hump
    if len(hist) >= 2:
        amp = (hist["settlement_peak_mm"].iloc[-1] - hist["settlement_residual_mm"].iloc[-2]) * MM
        p = cfg["packing"]
        d = (p["sand_radius_min_mm"] + p["sand_radius_max_mm"]) * MM
        D = cfg["plate"]["width_mm"] * MM
        q = plate_pressure(cfg["load"]["peak_load_N"], D, cfg["model"]["out_of_plane_thickness_mm"] * MM)
        out["loading_inertial_number"] = settlement.loading_inertial_number(
            amp, 0.5 * run["steps_per_cycle"] * run["dt_s"], D, d, cfg["materials"]["sand"]["density_kg_m3"], q)
    out.update(extrapolation(hist))
    if slow_dir:
        rate_band(out, slow_dir)
    profile = None
    if case["column_radius_mm"] is not None:
        top = cfg["model"]["height_mm"] - cfg["model"]["cushion_thickness_mm"]
        profile = bulge.bulge_profile(read_encasement(run_dir), top, BULGE_BIN_MM)
        l0, re = bulge.fitted_equivalent_radius(profile, case["column_radius_mm"],
                                                cfg["materials"]["aggregate"]["friction_angle_deg"],
                                                case["column_length_mm"])
        mb, mb_depth = bulge.maximum_bulge(profile)
        out.update({"l0_mm": l0, "re_mm": re, "max_bulge_mm": mb, "max_bulge_depth_mm": mb_depth})
    return out, profile


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.case_summary")
    ap.add_argument("--config", required=True)
    ap.add_argument("--case", required=True)
    ap.add_argument("--run", required=True)
    ap.add_argument("--twice-the-time", default=None, help="the same case's run at twice the model time per cycle")
    ap.add_argument("--bulge", required=True)
    ap.add_argument("--summary", required=True)
    a = ap.parse_args(argv)
    cfg = load_config(a.config)
    out, profile = summarise(cfg, a.case, a.run, a.twice_the_time)
    os.makedirs(os.path.dirname(a.summary), exist_ok=True)
    if profile is None:
        with open(a.bulge, "w") as fh:
            fh.write("depth_mm,left_mm,right_mm,widening_mm,n,cycle\n")   # a control case has no encasement
    else:
        profile.to_csv(a.bulge, index=False)
    with open(a.summary, "w") as fh:
        json.dump(out, fh, indent=1, sort_keys=True, default=lambda v: None if isinstance(v, float) and math.isnan(v) else v)
    return 0


if __name__ == "__main__":
    sys.exit(main())
