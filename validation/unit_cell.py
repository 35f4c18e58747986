"""The unit cell's single loadings against Balaam & Booker's elastic cell in the plane.

Inputs: the single loadings (``single_loading.py``'s ``single_loading.json``) of the control A
and of a column case in the unit cell (``gesc.unit_cell``), the cell's config, and the material
calibration (E, nu measured by the biaxial tests) or the config's nominal values. The DEM gives
the column case's stress ratio n at the peak (the band below the heads, as in the study) and its
settlement over the control's; :func:`theory.design_methods.balaam_booker_plane_cell` gives both
for a column strip of width 2r in a cell of width s, a = 2r/s, at one vertical strain. The
control's cell is an oedometer of the ground (smooth walls, a plate over the whole cell): its
settlement gives the ground's constrained modulus in place, M_s = q H_eq / w, H_eq the depth below
the plate. Balaam & Booker's cell has no cushion, no layer below the column and no self-weight;
the cell's elastic twin (:mod:`continuum.elastic_twin` on the cell's config, each set of moduli)
is the elastic answer for the cell's own geometry (the cushion between plate and heads, the sand
below the toe), and the DEM's n of the load alone (the head stresses' increments from rest to
the peak, ``stress_ratio_increment_peak``) is the reading both references give.
"""
import argparse
import copy
import math

import pandas as pd

from continuum import elastic_twin as et
from continuum import materials as cm
from analysis.dem_io import read_single_loading, read_single_loading_tenths
from gesc.calibration import with_measured_macro
from gesc.config import load_config
from gesc.stress_ratio import increment_stress_ratio
from gesc.units import MM, MPA
from theory.design_methods import balaam_booker_plane_cell


def in_place_constrained_modulus_MPa(cfg, settlement_mm, surface_mm):
    """M (MPa) of a cell as an oedometer: q H / w, q the plate pressure, H the plate's depth of
    ground (the inverse of continuum.elastic_twin.oedometric_settlement)."""
    q = cfg["load"]["peak_load_N"] / (cfg["plate"]["width_mm"] * cfg["model"]["out_of_plane_thickness_mm"])  # N/mm2
    return q * surface_mm / settlement_mm


def youngs_from_constrained(M, nu):
    """E = M (1 + nu)(1 - 2 nu) / (1 - nu), units of M: the inverse of
    continuum.elastic_twin.oedometric_modulus."""
    return M * (1 + nu) * (1 - 2 * nu) / (1 - nu)


def cell_twin(cfg, case, sand, aggregate, element_size_mm=et.DEFAULT_ELEMENT_SIZE_MM):
    """(settlement ratio, n) of the cell's elastic twin: the cell's config (its cushion, column
    length and footprints) with the plane-strain continuum's (E MPa, nu) ``sand`` and ``aggregate``;
    n read as the DEM reads it (the band below the heads, the footprint r + 2 r_g)."""
    twin = copy.deepcopy(cfg)
    for key, (E, nu) in (("sand", sand), ("aggregate", aggregate)):
        twin["materials"][key]["youngs_modulus_MPa"], twin["materials"][key]["poisson_ratio"] = E, nu
    h = element_size_mm * MM
    control = et.case_result(twin, "A", h, moduli="plane_strain")
    column = et.case_result(twin, case, h, moduli="plane_strain")
    return column["w_mm"] / control["w_mm"], column["n"]


def load_stress_ratio_by_tenth(rows):
    """n of the load alone at every tenth of the ramp up, from a single loading's rows
    (``single_loading.csv`` as a DataFrame: its ``start`` row at rest, then the ``loading`` rows),
    from rest: a DataFrame of load_fraction, n_load and plate_contacts. An elastic cell's n does
    not depend on the load; a granular one's shows where its column softens."""
    if rows.iloc[0]["phase"] != "start":
        raise ValueError("the single loading has no row at rest before the ramp (written before"
                         " 2026-12-22): rerun it")
    start, up = rows.iloc[0], rows[rows["phase"] == "loading"]
    n = increment_stress_ratio(up["pile_stress_kPa"], up["soil_stress_kPa"],
                               start["pile_stress_kPa"], start["soil_stress_kPa"])
    return pd.DataFrame({"load_fraction": up["load_fraction"].to_numpy(), "n_load": n,
                         "plate_contacts": up["plate_contacts"].to_numpy()})


def unload_stress_ratio_by_tenth(rows):
    """n of the unloading at every tenth of the ramp down, from a single loading's rows (a
    DataFrame): the head stresses' decrements from the peak (the last ``loading`` row), with the
    load fraction still on the plate. What the cell gives back is its elastic part, which the
    plate's seating does not enter. A DataFrame of load_fraction, n_unload and plate_contacts."""
    up, down = rows[rows["phase"] == "loading"], rows[rows["phase"] == "unloading"]
    if up.empty or down.empty:
        raise ValueError("the single loading has no loading and unloading rows")
    peak = up.iloc[-1]
    n = increment_stress_ratio(peak["pile_stress_kPa"], peak["soil_stress_kPa"],
                               down["pile_stress_kPa"], down["soil_stress_kPa"])
    return pd.DataFrame({"load_fraction": down["load_fraction"].to_numpy(), "n_unload": n,
                         "plate_contacts": down["plate_contacts"].to_numpy()})


def comparison(cfg, control, column, case, materials=None, in_place=None,
               element_size_mm=et.DEFAULT_ELEMENT_SIZE_MM):
    """Rows of the comparison (one per source of the moduli) as a DataFrame.

    ``control``, ``column``: the two single_loading.json dicts; ``case``: the column case's name;
    ``materials``: the calibration directory (E, nu of the biaxial tests), or None (nominal only);
    ``in_place``: {name: (M_s, M_a)} in MPa, the oedometric moduli of the cell filled with the sand
    and with the aggregate (:func:`in_place_constrained_modulus_MPa`), one row each, with the last
    source's Poisson's ratios: the secant moduli of the loading (from the peak) and the elastic ones
    of the unloading (from the recovered part).

    The config's and the calibration's E and nu are a biaxial test's in-plane (2D) values; they
    enter Balaam & Booker's plane-strain cell as the elastic twin's continuum does
    (continuum.elastic_twin.continuum_moduli: their plane-strain equivalents, columns ``*_ps``).
    Each row also has the cell's elastic twin with the same moduli (``twin_*``,
    :func:`cell_twin`), and the DEM's n of the load alone (``dem_n_load``; ``control_n_load`` the
    control's reading in the same footprints) against both references.
    """
    c = cfg["cases"][case]
    a = 2 * c["column_radius_mm"] / cfg["model"]["width_mm"]
    sources = [("nominal", cfg)]
    if materials:
        sources.append(("calibrated", with_measured_macro(cfg, materials)))
    # each source as the continuum's (E MPa, nu) of the sand and the aggregate
    def continuum(material):
        E, nu = cm.continuum_moduli(material)
        return E / MPA, nu
    continua = [(name, [continuum(m["materials"][k]) for k in ("sand", "aggregate")]) for name, m in sources]
    nus = [nu for _, nu in continua[-1][1]]
    for name, moduli in (in_place or {}).items():
        continua.append((name, [(youngs_from_constrained(M, nu), nu) for M, nu in zip(moduli, nus, strict=True)]))
    n_load = column.get("stress_ratio_increment_peak", float("nan"))
    rows = []
    for name, ((Es, nus), (Ea, nua)) in continua:
        ratio, n = balaam_booker_plane_cell(Ea, nua, Es, nus, a)
        twin_ratio, twin_n = cell_twin(cfg, case, (Es, nus), (Ea, nua), element_size_mm)
        rows.append({
            "moduli": name, "E_s_ps_MPa": Es, "nu_s_ps": nus, "E_a_ps_MPa": Ea, "nu_a_ps": nua, "a": a,
            "M_s_MPa": cm.oedometric_modulus(Es, nus), "M_a_MPa": cm.oedometric_modulus(Ea, nua),
            "bb_settlement_ratio": ratio, "bb_n": n,
            "dem_settlement_ratio": column["settlement_peak_mm"] / control["settlement_peak_mm"],
            "dem_n": column["stress_ratio_peak"], "n_error_pct": 100.0 * (column["stress_ratio_peak"] / n - 1.0),
            "twin_settlement_ratio": twin_ratio, "twin_n": twin_n,
            "dem_n_load": n_load, "control_n_load": control.get("stress_ratio_increment_peak", float("nan")),
            "n_load_vs_bb_pct": 100.0 * (n_load / n - 1.0), "n_load_vs_twin_pct": 100.0 * (n_load / twin_n - 1.0),
        })
    return pd.DataFrame(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.unit_cell", description=__doc__.split("\n")[0])
    ap.add_argument("--config", required=True, help="the unit cell's config (python -m gesc.unit_cell)")
    ap.add_argument("--control", required=True, help="single_loading.json of case A in the cell")
    ap.add_argument("--column", required=True, help="single_loading.json of the column case in the cell")
    ap.add_argument("--case", default="D", help="the column case (default D)")
    ap.add_argument("--materials", default=None, help="the material calibration's directory (E, nu measured)")
    ap.add_argument("--surface-mm", type=float, default=None,
                    help="the plate's underside above the base in the control's cell, mm (its state dump's"
                         " surface_mm): then the ground's constrained modulus in place is printed")
    ap.add_argument("--aggregate-cell", default=None,
                    help="single_loading.json of the cell filled with the aggregate (case A, the aggregate's"
                         " micro-parameters for the sand's): with --surface-mm, the moduli in place")
    ap.add_argument("--out", default=None, help="write the table as CSV here too")
    a = ap.parse_args(argv)
    cfg = load_config(a.config)
    control, column = read_single_loading(a.control), read_single_loading(a.column)
    # the cells as oedometers: the secant modulus of the loading (the peak) and the elastic one of
    # the unloading (the recovered part), of the control's cell and of the aggregate-filled one
    in_place, moduli = None, {}
    if a.surface_mm:
        cells = {"sand": control}
        if a.aggregate_cell:
            cells["aggregate"] = filled = read_single_loading(a.aggregate_cell)
        for name, cell in cells.items():
            moduli[name] = {key: in_place_constrained_modulus_MPa(cfg, cell["settlement_%s_mm" % key], a.surface_mm)
                            for key in ("peak", "recovered")}
        if "aggregate" in moduli:
            in_place = {label: (moduli["sand"][key], moduli["aggregate"][key])
                        for label, key in (("in place, loading (peak)", "peak"),
                                           ("in place, unloading (recovered)", "recovered"))}
    table = comparison(cfg, control, column, a.case, a.materials, in_place)
    print(table.to_markdown(index=False, floatfmt=".3f"))
    print("DEM: A %.4f mm, %s %.4f mm at the peak; n %.2f; recovered %.4f and %.4f mm"
          % (control["settlement_peak_mm"], a.case, column["settlement_peak_mm"], column["stress_ratio_peak"],
             control["settlement_recovered_mm"], column["settlement_recovered_mm"]))
    print("n of the load alone (head stresses from rest to the peak): %s %.2f; the control's reading in its"
          " footprints %.2f%s" % (a.case, column.get("stress_ratio_increment_peak", float("nan")),
                                  control.get("stress_ratio_increment_peak", float("nan")),
                                  "; the aggregate-filled cell's %.2f" % filled.get("stress_ratio_increment_peak", float("nan"))
                                  if a.aggregate_cell and a.surface_mm else ""))
    tenths, downs = {}, {}
    for name, path in (("column", a.column), ("control", a.control)):
        rows = read_single_loading_tenths(path)
        if rows is not None:
            downs[name] = unload_stress_ratio_by_tenth(rows)
            try:
                tenths[name] = load_stress_ratio_by_tenth(rows)
            except ValueError as e:
                print("(no n of the load by tenth for the %s: %s)" % (name, e))
    for title, table_by_name in (("n of the load alone at every tenth of the ramp (plate contacts):", tenths),
                                 ("n of the unloading (from the peak) at every tenth of the load left on the plate"
                                  " (plate contacts):", downs)):
        if table_by_name:
            print(title)
            for name, t in table_by_name.items():
                print("  %-7s %s" % (name, "  ".join("%.1f: %.2f (%d)" % r for r in t.itertuples(index=False))))
    if moduli:
        print("the control's cell as an oedometer: M_s in place %.2f MPa from the peak, %.2f MPa from the"
              " recovered part" % (moduli["sand"]["peak"], moduli["sand"]["recovered"]))
    if in_place:
        Ms, Ma = moduli["sand"], moduli["aggregate"]
        print("the cell filled with the aggregate: M_a in place %.2f MPa from the peak, %.2f MPa from the"
              " recovered part (%.0f %% of its peak recovered); M_a / M_s = %.2f and %.2f"
              % (Ma["peak"], Ma["recovered"], 100.0 * filled["settlement_recovered_mm"] / filled["settlement_peak_mm"],
                 Ma["peak"] / Ms["peak"], Ma["recovered"] / Ms["recovered"]))
    if a.out:
        table.to_csv(a.out, index=False)
    if not math.isfinite(column["stress_ratio_peak"]):
        raise SystemExit("the column case's n at the peak is not finite")


if __name__ == "__main__":
    main()
