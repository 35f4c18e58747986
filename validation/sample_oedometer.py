"""The calibration samples in an oedometer against their biaxial calibration: a table.

    python -m validation.sample_oedometer OEDOMETER.json [...] [--out TABLE.csv]

Each JSON is written by ``yade_scripts/oedometer.py``. Per test: the material, the preparation
and start stresses, the consolidated state (area fraction, coordination, rattlers), the measured
constrained modulus on loading (secant) and on unloading, and the constrained modulus the
continuum gives from the calibration's biaxial E and nu (their plane-strain equivalents:
:func:`continuum.elastic_twin.oedometric_modulus`), with the ratio of measured to calibrated.
Where a sand and an aggregate test share the preparation, start stress and increment, the table
ends with the ratio of the aggregate's modulus to the sand's, measured and calibrated; two tests
of one material there (another gradation, another config) are refused.
"""
import argparse
import csv
import json
import sys

from continuum.materials import oedometric_modulus

COLUMNS = ["material", "prepare_kPa", "start_kPa", "increment_kPa", "area_fraction", "coordination",
           "rattler_fraction", "M_loading_MPa", "M_unloading_MPa", "M_calibrated_MPa", "loading_over_calibrated",
           "unloading_over_calibrated", "K_loading"]


def calibrated_constrained_modulus_MPa(test):
    """M = E(1 - nu)/((1 + nu)(1 - 2 nu)) (MPa) of the calibration's plane-strain E (MPa) and nu."""
    ps = test["calibration"]["plane_strain_equivalent"]
    return oedometric_modulus(ps["youngs_modulus_MPa"] * 1e6, ps["poisson_ratio"]) / 1e6


def row(test):
    m_cal = calibrated_constrained_modulus_MPa(test)
    c = test["consolidated"]
    return {"material": test["material"], "prepare_kPa": test["prepare_kPa"], "start_kPa": test["start_kPa"],
            "increment_kPa": test["increment_kPa"], "area_fraction": c["area_fraction"],
            "coordination": c["coordination"], "rattler_fraction": c["rattler_fraction"],
            "M_loading_MPa": test["constrained_modulus_loading_MPa"],
            "M_unloading_MPa": test["constrained_modulus_unloading_MPa"], "M_calibrated_MPa": m_cal,
            "loading_over_calibrated": test["constrained_modulus_loading_MPa"] / m_cal,
            "unloading_over_calibrated": test["constrained_modulus_unloading_MPa"] / m_cal,
            "K_loading": test["lateral_stress_ratio_loading"]}


def stiffness_ratios(rows):
    """[(prepare_kPa, start_kPa, loading ratio, unloading ratio, calibrated ratio)]: aggregate over sand
    for every pair of tests of the two materials with the same preparation and start stress."""
    by_key = {}
    for r in rows:
        key = (r["prepare_kPa"], r["start_kPa"], r["increment_kPa"])
        if r["material"] in by_key.setdefault(key, {}):
            raise ValueError("two %s tests prepared at %g kPa, started at %g kPa, loaded by %g kPa: pair them"
                             " one at a time" % ((r["material"],) + key))
        by_key[key][r["material"]] = r
    out = []
    for (prep, start, _), pair in sorted(by_key.items()):
        if "sand" in pair and "aggregate" in pair:
            a, s = pair["aggregate"], pair["sand"]
            out.append((prep, start, a["M_loading_MPa"] / s["M_loading_MPa"],
                        a["M_unloading_MPa"] / s["M_unloading_MPa"], a["M_calibrated_MPa"] / s["M_calibrated_MPa"]))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("tests", nargs="+", help="oedometer.py output JSONs")
    p.add_argument("--out", default=None, help="CSV of the table")
    a = p.parse_args(argv)
    rows = []
    for path in a.tests:
        with open(path) as fh:
            rows.append(row(json.load(fh)))
    print("| material | prepared, start, increment kPa | area fraction, coordination, rattlers | M loading, "
          "unloading MPa | M from E, nu MPa | measured over calibrated | K |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.2g, %.2g, %.2g | %.3f, %.2f, %.0f %% | %.2f, %.2f | %.2f | %.2f, %.2f | %.3f |" % (
            r["material"], r["prepare_kPa"], r["start_kPa"], r["increment_kPa"], r["area_fraction"],
            r["coordination"], 100 * r["rattler_fraction"], r["M_loading_MPa"], r["M_unloading_MPa"],
            r["M_calibrated_MPa"], r["loading_over_calibrated"], r["unloading_over_calibrated"], r["K_loading"]))
    try:
        ratios = stiffness_ratios(rows)
    except ValueError as e:
        p.error(str(e))
    for prep, start, lo, un, cal in ratios:
        print("aggregate over sand (prepared %.2g, from %.2g kPa): loading %.2f, unloading %.2f, calibrated %.2f"
              % (prep, start, lo, un, cal))
    if a.out:
        with open(a.out, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=COLUMNS)
            w.writeheader()
            for r in rows:
                w.writerow(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
