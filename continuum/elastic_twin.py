"""The elastic twin of the DEM model: a plane-strain linear-elastic finite-element model of the same box.

What the DEM would give if sand and aggregate were linear-elastic continua with the macro moduli
of config.yaml (`materials.sand`, `materials.aggregate`; a biaxial test's in-plane values, as
the calibration measures them, entering the plane-strain continuum as their plane-strain
equivalents: :func:`continuum_moduli`): the plate settlement w under the peak
load and the stress concentration ratio n at the column heads, per case. A reference for the
DEM's first-peak numbers and for the theory's elastic assumptions (no plasticity, no encasement,
no self-weight: the theory's assumption 2).

The model (SI inside; mm, N, MPa only in config.yaml and the output table):

- the box W x H (`model.width_mm`, `model.height_mm`), x from the left wall, y up from the base;
- sand everywhere (E_s, nu_s), except the columns: strips of width 2r (plane strain) of
  aggregate (E_a, nu_a), from the cushion's base y = H - l1 down by l, centred at
  `columns.count_under_plate` positions `columns.spacing_mm` apart, the row centred under the plate;
  no encasement (a geotextile carries hoop tension, which plane strain cannot represent);
- smooth side walls (u_x = 0, u_y free), a rough fixed base (u = 0), a rigid rough plate of
  width D centred on the top (u_x = 0, u_y = -w uniform under it), the rest of the top free;
- Q1 quadrilaterals on a tensor-product mesh whose lines fall on every material boundary, the
  plate's edges, the stress band and the footprints of n (non-uniform spacing, at most h);
- linear: one solve at unit w, the plate's reaction integrated (the nodal reactions of the
  plate's degrees of freedom) and the solution scaled to `load.peak_load_N` on the out-of-plane
  thickness t = `model.out_of_plane_thickness_mm`;
- n, matched to the DEM's measure (yade_scripts/loading.py `stress_geometry`,
  yade_scripts/recorders.py `head_stresses`, read by analysis/stress_ratio.py): the mean sigma_yy
  over the band of `dem.stress_band_mm` below the column heads y = H - l1 (an area average, as
  the DEM's Love-Weber average is a volume average), over the footprints |x - x_c| <= r + 2 r_g
  (r_g = `packing.encasement_radius_mm` of the scale), against the rest of the plate width; case
  A in the widest column's footprints (:func:`stress_footprints`). ``--footprint column`` reads
  over the bare columns |x - x_c| <= r instead: the theory's a = 2r/s, and a higher n, since the
  DEM's footprint takes in 2 r_g of sand on each side of the FE column.

    python -m continuum.elastic_twin --scale quick --out results/quick/elastic_twin.csv [--h-mm 2.5]
"""
import argparse
import csv
import os
import sys

from continuum.materials import MODULI, plate_settlement, stress_concentration_ratio
from continuum.twin import FOOTPRINTS, check_surface_layers, solve_unit_settlement, strip_stress_ratios, twin_model
from gesc.calibration import with_measured_macro
from gesc.config import load_config
from gesc.units import MM, m_to_mm, mm_to_m

DEFAULT_ELEMENT_SIZE_MM = 2.5
CSV_COLUMNS = ("case", "column_radius_mm", "column_length_mm", "w_mm", "n", "w_over_control", "surface_layers")


# ----------------------------------------------------------------------------- cases and study
def case_result(cfg, case_name, element_size, footprint="dem", moduli="biaxial", surface_layers=()):
    """One case at element size h (m): {case, column_radius_mm, column_length_mm, w_mm, n, seconds, elements}.

    footprint: where n is read (:func:`stress_footprints`); w does not depend on it but for the
    mesh lines the footprint adds. surface_layers: ((depth_mm, factor), ...) (:func:`twin_model`).
    """
    model = twin_model(cfg, case_name, footprint, moduli, surface_layers)
    sol = solve_unit_settlement(model, element_size)
    w = plate_settlement(cfg["load"]["peak_load_N"], model.thickness, sol.force_per_unit_settlement)
    n = (stress_concentration_ratio(sol.sigma_column, sol.sigma_soil) if model.footprint_centres
         else float("nan"))
    case = cfg["cases"][case_name]
    return {"case": case_name, "column_radius_mm": case["column_radius_mm"],
            "column_length_mm": case["column_length_mm"], "w_mm": m_to_mm(w), "n": n,
            "surface_layers": " ".join("%g:%g" % (m_to_mm(d), f) for d, f in model.surface_layers),
            "seconds": sol.seconds, "elements": sol.elements}


def study(cfg, element_size, footprint="dem", moduli="biaxial", surface_layers=()):
    """Every case of ``cfg``, with w_over_control = w / w of the control (NaN without a control)."""
    rows = [case_result(cfg, name, element_size, footprint, moduli, surface_layers) for name in cfg["cases"]]
    controls = [r["w_mm"] for r in rows if r["column_radius_mm"] is None]
    for r in rows:
        r["w_over_control"] = r["w_mm"] / controls[0] if controls else float("nan")
    return rows


def write_table(rows, path):
    """The study as CSV (CSV_COLUMNS); an empty cell for a missing radius/length. Written whole (a
    temporary file renamed): a reader never finds half a table."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        out = csv.writer(fh)
        out.writerow(CSV_COLUMNS)
        for r in rows:
            out.writerow(["" if r[k] is None else ("%.6g" % r[k] if isinstance(r[k], float) else r[k])
                          for k in CSV_COLUMNS])
    os.replace(tmp, path)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m continuum.elastic_twin", description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    ap.add_argument("--scale", default=None, help="scale of the config (default: its `scale`)")
    ap.add_argument("--out", required=True, help="CSV: " + ", ".join(CSV_COLUMNS))
    ap.add_argument("--h-mm", type=float, default=DEFAULT_ELEMENT_SIZE_MM, help="target element size (mm)")
    ap.add_argument("--footprint", choices=FOOTPRINTS, default="dem",
                    help="where n's column stress is read: the DEM's r + 2 r_g (default) or the bare column r")
    ap.add_argument("--moduli", choices=MODULI, default="biaxial",
                    help="the config's E, nu: a biaxial test's in-plane values, converted to the plane-strain"
                         " continuum's (default), or the continuum's own")
    ap.add_argument("--surface-layer", type=float, nargs=2, action="append", default=[],
                    metavar=("DEPTH_MM", "FACTOR"),
                    help="a layer under the surface, down to DEPTH_MM, at FACTOR times the sand's modulus"
                         " (repeatable; the layers stack from the surface down)")
    ap.add_argument("--materials", default=None,
                    help="a calibration directory: E and nu as its biaxial tests measured them"
                         " (gesc.calibration.with_measured_macro), not the config's targets")
    ap.add_argument("--strip-profile", nargs=5, default=None, metavar=("CASE", "XC0", "XC1", "XS0", "XS1"),
                    help="print instead CASE's n layer by layer: sigma_yy over x in [XC0, XC1] mm against"
                         " [XS0, XS1] mm, in the layers between the depths of --layers")
    ap.add_argument("--layers", type=float, nargs="+", default=None, help="depths below the surface, mm")
    a = ap.parse_args(argv)
    cfg = load_config(a.config, scale=a.scale)
    if a.materials:
        cfg = with_measured_macro(cfg, a.materials)
    try:
        check_surface_layers([(mm_to_m(d), f) for d, f in a.surface_layer], mm_to_m(cfg["model"]["height_mm"]))
    except ValueError:
        ap.error("--surface-layer %s: each DEPTH_MM must lie in (0, %g) mm and be given once, each FACTOR > 0"
                 % (a.surface_layer, cfg["model"]["height_mm"]))
    if a.strip_profile:
        case, strips = a.strip_profile[0], [float(x) for x in a.strip_profile[1:]]
        if case not in cfg["cases"] or not a.layers or len(a.layers) < 2:
            ap.error("--strip-profile needs a case of the config (%s) and --layers with two depths or more"
                     % ", ".join(cfg["cases"]))
        model = twin_model(cfg, case, a.footprint, a.moduli, a.surface_layer)
        for top, bottom, n in strip_stress_ratios(model, a.layers, strips[:2], strips[2:], a.h_mm * MM):
            sys.stdout.write("%s %g-%g mm: n = %.3f\n" % (case, top, bottom, n))
        return
    rows = study(cfg, a.h_mm * MM, a.footprint, a.moduli, a.surface_layer)
    for r in rows:
        sys.stdout.write("%-4s w = %.4f mm  n = %.3f  w/w_A = %.3f  (%d elements, %.1f s)\n"
                         % (r["case"], r["w_mm"], r["n"], r["w_over_control"], r["elements"], r["seconds"]))
    write_table(rows, a.out)


if __name__ == "__main__":
    main()
