"""Where the elastic twin's stresses exceed the ground's strength: the yield zone under the plate.

A check of physics before numerics: how far can the DEM ground under the plate be expected to
answer as the elastic twin (continuum/elastic_twin.py) does? Where the twin's own stress field,
added to the geostatic one, is beyond the Mohr-Coulomb strength of the cohesionless ground, the
DEM cannot answer elastically: the ground yields there, whatever the numerics. (The findings:
docs/validation/elastic_twin.md, "Where elasticity ends".)

The model (SI inside; mm, N, kPa, deg only in the arguments and the output table):

- the twin of a case (continuum/elastic_twin.py: plane strain, no self-weight, rigid rough plate)
  solved once, its element-mean stress per newton of plate force on the thickness t, scaled
  linearly to the force F (linear elasticity);
- the geostatic state of a ground of unit weight gamma = phi_A rho_g g (phi_A the area fraction
  the DEM ground measured, 0.81-0.83; rho_g the sand's grain density; g gravity; both from
  config.yaml), sigma_v0 = gamma z at depth z below the top, sigma_h0 = K0 sigma_v0; K0 either
  1 - sin(phi) of each material (Jaky, "jaky") or a number for both (the DEM deposits measured
  K = 0.72-1.04 on the frictionless-first ground, 1.5-2.0 on the frictional one); one gamma for
  sand and aggregate (their grain densities differ by 2 %);
- total stress = geostatic + elastic increment, compression positive, in the x-y plane
  (sigma_zz, the out-of-plane stress of plane strain, left out: a 2D Mohr-Coulomb check);
- the mobilised friction angle phi_mob = asin((sigma_1 - sigma_3)/(sigma_1 + sigma_3)) of the
  in-plane principal stresses, 90 deg where sigma_3 < 0 (a cohesionless ground carries no
  tension), against the Mohr-Coulomb friction angle without cohesion: phi_s of the sand, phi_a of
  the aggregate (the quick biaxial calibration, docs/validation/calibration.md "Material calibration": the
  sand's target 30 deg, 36.6 deg before the sand had one; the aggregate 35.4 deg);
- the yield zone: the elements with phi_mob > phi, read as an area, per material, in the whole
  box and as a fraction of two reference regions: the "zone" below the plate down to depth D
  (the plate width) and between the plate's edges widened by D/2 on each side (|x - x_c| <= D,
  z <= D), and "under the plate" (|x - x_c| <= D/2, z <= D); an element belongs to a region by
  its centroid;
- the first yield: the smallest plate force at which some element of a material yields (the
  Mohr-Coulomb function of each element is convex in the force, so an element that yields stays
  yielded as the force grows: :func:`yield_onset`). At the rigid plate's edges the elastic
  stress is singular (1/sqrt(r)) and at the free top the confinement vanishes, so the elements
  there yield at any force and the first-yield force falls with the element size (as h^1.5 at
  the edges); the yield zone's area converges. Hence also the onset: the force at which 1 %
  (ONSET_AREA_FRACTION) of a material's area in the zone is beyond the strength (:func:`onset_force`).

    python -m continuum.yield_zone --case A D --out results/quick/yield_zone.csv [--h-mm 2.5]
"""
import argparse
import csv
import os
import sys
import time
from dataclasses import dataclass

import numpy as np

from continuum import elastic_twin as et
from continuum import materials as cm
from continuum import twin as tw
from continuum.strength import (geostatic_stress, in_plane_principal_stresses, jaky_k0, mobilised_friction_angle,
                                 mohr_coulomb_excess, total_stress, unit_weight)
from gesc.config import load_config
from gesc.units import MM, KPA, m_to_mm

DEFAULT_AREA_FRACTION = 0.83          # the DEM ground's area fraction (docs/validation/ground_state.md)
DEFAULT_SAND_FRICTION_DEG = (30.0, 36.6)
DEFAULT_AGGREGATE_FRICTION_DEG = 35.4
DEFAULT_K0 = ("jaky", "1.0")
DEFAULT_LOAD_FRACTIONS = (0.1, 0.3, 0.5, 1.0)
ONSET_AREA_FRACTION = 0.01            # the onset read where this share of a material's zone area yields
MATERIALS = ("sand", "aggregate")
CSV_COLUMNS = ("case", "phi_s_deg", "phi_a_deg", "k0", "k0_sand", "k0_aggregate", "unit_weight_N_m3",
               "load_fraction", "force_N", "material", "phi_deg", "yield_area_mm2", "yield_area_zone_mm2",
               "fraction_of_zone", "fraction_of_material_in_zone", "fraction_under_plate",
               "max_yield_depth_mm", "onset_load_fraction", "first_yield_load_fraction", "first_yield_x_mm",
               "first_yield_depth_mm", "w_peak_mm", "elements")


# ----------------------------------------------------------------------------- the twin's stresses


@dataclass(frozen=True)
class StressField:
    """The twin's elastic stress of one case per newton of plate force, per element, SI.

    x, depth: the element centroids (m; depth below the top, z = H - y); area (m^2); aggregate:
    the column elements' mask; sxx, syy, sxy: the element-mean stresses (Pa per N of plate force
    on the thickness t, tension positive); settlement_per_newton: the plate's w (m per N).
    """
    case: str
    x: np.ndarray
    depth: np.ndarray
    area: np.ndarray
    aggregate: np.ndarray
    sxx: np.ndarray
    syy: np.ndarray
    sxy: np.ndarray
    plate_centre: float
    plate_width: float
    settlement_per_newton: float
    seconds: float

    @property
    def elements(self):
        return self.x.size


def stress_field(model, element_size, case=""):
    """Solve the twin ``model`` (elastic_twin.TwinModel) at element size h (m): its :class:`StressField`.

    The solve is at unit settlement; the plate force per newton is w = 1 / (t k) (elastic_twin
    ``plate_settlement``), and every stress scales with it.
    """
    t0 = time.perf_counter()
    field = tw.solve_unit_field(model, element_size)
    basis = field.basis
    ub = basis.interpolate(field.u)
    area = tw.element_area.elemental(basis)
    per_newton = cm.plate_settlement(1.0, model.thickness, field.force_per_unit_settlement)
    mean = [f.elemental(basis, u=ub, lam=field.lam, mu=field.mu) / area * per_newton
            for f in (tw.stress_xx, tw.stress_yy, tw.stress_xy)]
    x, y = tw.element_centroids(field.mesh)
    return StressField(case, x, model.height - y, area, field.column, mean[0], mean[1], mean[2],
                       model.plate_centre, model.plate_width, per_newton, time.perf_counter() - t0)


def case_stress_field(cfg, case_name, element_size):
    """The :class:`StressField` of case ``case_name`` of an effective config (gesc.config.load_config)."""
    return stress_field(tw.twin_model(cfg, case_name), element_size, case_name)


def material_k0(k0, friction_angle_deg):
    """K0 (-) of a material of friction angle phi (deg): ``k0`` "jaky" for 1 - sin(phi), else the number ``k0``."""
    return jaky_k0(friction_angle_deg) if str(k0) == "jaky" else float(k0)


def element_k0(field, k0, sand_friction_deg, aggregate_friction_deg):
    """K0 per element (-): :func:`material_k0` of each element's material (sand or aggregate)."""
    return np.where(field.aggregate, material_k0(k0, aggregate_friction_deg), material_k0(k0, sand_friction_deg))


@dataclass(frozen=True)
class GroundState:
    """Total stress per element under a plate force, compression positive (Pa), and phi_mob (deg)."""
    sigma_xx: np.ndarray
    sigma_yy: np.ndarray
    sigma_xy: np.ndarray
    sigma_1: np.ndarray
    sigma_3: np.ndarray
    phi_mob_deg: np.ndarray


def ground_state(field, force, gamma, k0):
    """The :class:`GroundState` of ``field`` under the plate force F (N on the thickness t).

    gamma: unit weight (N/m^3); k0: K0 per element or a scalar (:func:`element_k0`). Geostatic
    (:func:`geostatic_stress`) plus F times the twin's stress per newton (:func:`total_stress`).
    """
    sigma_h0, sigma_v0 = geostatic_stress(field.depth, gamma, k0)
    sxx, syy, sxy = total_stress(sigma_h0, sigma_v0, force * field.sxx, force * field.syy, force * field.sxy)
    s1, s3 = in_plane_principal_stresses(sxx, syy, sxy)
    return GroundState(sxx, syy, sxy, s1, s3, mobilised_friction_angle(s1, s3))


def yield_onset(field, gamma, k0, friction_deg, force_max, iterations=60):
    """The plate force (N) at which each element first goes beyond Mohr-Coulomb; inf if not by ``force_max``.

    friction_deg: phi per element or a scalar (deg). The total stress is affine in the force F,
    so sigma_1 - sigma_3 (a norm of an affine function) is convex in F and sigma_1 + sigma_3
    affine: the yield function f (:func:`mohr_coulomb_excess`) is convex in F. Where f < 0 at F = 0
    (the geostatic state within the strength), f changes sign at most once upward: an element that
    yields stays yielded, and its onset is found by bisection. Elements beyond the strength at
    F = 0 get 0.
    """
    def excess(force):
        s = ground_state(field, force, gamma, k0)
        return mohr_coulomb_excess(s.sigma_1, s.sigma_3, friction_deg)

    lo = np.zeros(field.elements)
    hi = np.full(field.elements, float(force_max))
    at_rest = excess(0.0) > 0
    reached = excess(force_max) > 0
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        s = ground_state(field, mid, gamma, k0)
        beyond = mohr_coulomb_excess(s.sigma_1, s.sigma_3, friction_deg) > 0
        hi, lo = np.where(beyond, mid, hi), np.where(beyond, lo, mid)
    return np.where(at_rest, 0.0, np.where(reached, hi, np.inf))


def onset_force(onset, area, mask, share=ONSET_AREA_FRACTION):
    """The plate force (N) at which the yielded area of the elements ``mask`` first reaches ``share`` of theirs.

    onset: each element's yield force (N, :func:`yield_onset`; inf if never); area (m^2). The
    yielded set grows with the force (convexity, :func:`yield_onset`), so its area at F is the area
    of the elements with onset <= F. inf if the share is not reached within the searched forces.
    """
    if not 0.0 < share <= 1.0:
        raise ValueError("share = %r: must lie in (0, 1]" % share)
    order = np.argsort(onset[mask])
    cumulative = np.cumsum(area[mask][order])
    k = int(np.searchsorted(cumulative, share * cumulative[-1] * (1.0 - 1e-12)))
    return float(onset[mask][order][k])


# ----------------------------------------------------------------------------- summary
def regions(field):
    """Boolean masks {"zone", "under_plate"} of the elements (by centroid) in the two reference regions.

    zone: |x - x_c| <= D and z <= D (below the plate down to D, its edges widened by D/2);
    under_plate: |x - x_c| <= D/2 and z <= D.
    """
    d = field.plate_width
    offset = np.abs(field.x - field.plate_centre)
    shallow = field.depth <= d
    return {"zone": shallow & (offset <= d), "under_plate": shallow & (offset <= 0.5 * d)}


def yield_summary(field, peak_force, sand_friction_deg, aggregate_friction_deg, k0, gamma,
                  load_fractions=DEFAULT_LOAD_FRACTIONS):
    """Rows (dicts, CSV_COLUMNS) of the yield zone of ``field``: one per load fraction and material present.

    peak_force: the plate's peak force (N on t); k0: "jaky" or a number (:func:`material_k0`);
    gamma: unit weight (N/m^3). Areas in mm^2, depths and x in mm; fraction_of_zone and
    fraction_under_plate: the material's yielded area in the region over the region's area;
    fraction_of_material_in_zone: over the material's area in the zone; onset_load_fraction: the
    load fraction at which 1 % of the material's area in the zone yields (:func:`onset_force`);
    first_yield_*: the smallest onset of any element (:func:`yield_onset`, searched up to 100
    times the peak; mesh-dependent: the plate's edges and the free top) and where.
    """
    k0_el = element_k0(field, k0, sand_friction_deg, aggregate_friction_deg)
    phi_el = np.where(field.aggregate, aggregate_friction_deg, sand_friction_deg)
    onset = yield_onset(field, gamma, k0_el, phi_el, 100.0 * peak_force)
    reg = regions(field)
    zone_area, plate_area = field.area[reg["zone"]].sum(), field.area[reg["under_plate"]].sum()
    rows = []
    for fraction in load_fractions:
        force = fraction * peak_force
        state = ground_state(field, force, gamma, k0_el)
        beyond = state.phi_mob_deg > phi_el
        for material in MATERIALS:
            mine = field.aggregate if material == "aggregate" else ~field.aggregate
            if not mine.any():
                continue
            hit = beyond & mine
            first = np.flatnonzero(mine)[np.argmin(onset[mine])]
            in_zone = hit & reg["zone"]
            rows.append({
                "case": field.case, "phi_s_deg": sand_friction_deg, "phi_a_deg": aggregate_friction_deg,
                "k0": str(k0), "k0_sand": material_k0(k0, sand_friction_deg),
                "k0_aggregate": material_k0(k0, aggregate_friction_deg),
                "unit_weight_N_m3": gamma, "load_fraction": fraction, "force_N": force, "material": material,
                "phi_deg": aggregate_friction_deg if material == "aggregate" else sand_friction_deg,
                "yield_area_mm2": field.area[hit].sum() / MM ** 2,
                "yield_area_zone_mm2": field.area[in_zone].sum() / MM ** 2,
                "fraction_of_zone": field.area[in_zone].sum() / zone_area,
                "fraction_of_material_in_zone": field.area[in_zone].sum() / field.area[mine & reg["zone"]].sum(),
                "fraction_under_plate": field.area[hit & reg["under_plate"]].sum() / plate_area,
                "max_yield_depth_mm": m_to_mm(field.depth[in_zone].max()) if in_zone.any() else 0.0,
                "onset_load_fraction": onset_force(onset, field.area, mine & reg["zone"]) / peak_force,
                "first_yield_load_fraction": onset[first] / peak_force,
                "first_yield_x_mm": m_to_mm(field.x[first]), "first_yield_depth_mm": m_to_mm(field.depth[first]),
                "w_peak_mm": m_to_mm(field.settlement_per_newton * peak_force), "elements": field.elements})
    return rows


def study(cfg, cases, element_size, sand_friction=DEFAULT_SAND_FRICTION_DEG,
          aggregate_friction=DEFAULT_AGGREGATE_FRICTION_DEG, k0s=DEFAULT_K0,
          load_fractions=DEFAULT_LOAD_FRACTIONS, area_fraction=DEFAULT_AREA_FRACTION):
    """Every row of :func:`yield_summary` for ``cases`` x phi_s x K0, with gamma from ``cfg``.

    gamma = area_fraction x the sand's grain density (`materials.sand.density_kg_m3`) x
    `model.gravity_m_per_s2`; the peak force `load.peak_load_N`. Returns (rows, {case: seconds}).
    """
    gamma = unit_weight(area_fraction, cfg["materials"]["sand"]["density_kg_m3"], cfg["model"]["gravity_m_per_s2"])
    rows, seconds = [], {}
    for case in cases:
        t0 = time.perf_counter()
        field = case_stress_field(cfg, case, element_size)
        for phi_s in sand_friction:
            for k0 in k0s:
                rows += yield_summary(field, cfg["load"]["peak_load_N"], phi_s, aggregate_friction, k0, gamma,
                                      load_fractions)
        seconds[case] = time.perf_counter() - t0
    return rows, seconds


def k0_label(row):
    """The K0 of a row as printed: 1-sin(phi) = value, or the number."""
    return ("1-sin(phi) = %.3f" % row["k0_sand"]) if row["k0"] == "jaky" else "%g" % float(row["k0"])


def format_table(rows):
    """A Markdown table of the rows: the yield zone per case, phi_s, K0, load fraction and material."""
    head = ("| case | phi_s deg | K0 (sand) | F/F_peak | F N | material | yield area cm2 | % of zone | "
            "% under plate | % of material in zone | deepest mm | 1 % onset F/F_peak "
            "| first yield F/F_peak (x, z mm) |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    cells = "| %s | %g | %s | %g | %.0f | %s | %.1f | %.1f | %.1f | %.1f | %.0f | %.3g | %.2g (%.0f, %.1f) |"
    for r in rows:
        lines.append(cells % (
            r["case"], r["phi_s_deg"], k0_label(r), r["load_fraction"], r["force_N"],
            r["material"] + (" (phi %g)" % r["phi_deg"]), r["yield_area_mm2"] / 100.0,
            100.0 * r["fraction_of_zone"], 100.0 * r["fraction_under_plate"],
            100.0 * r["fraction_of_material_in_zone"], r["max_yield_depth_mm"], r["onset_load_fraction"],
            r["first_yield_load_fraction"], r["first_yield_x_mm"], r["first_yield_depth_mm"]))
    return "\n".join(lines) + "\n"


def write_table(rows, path):
    """The rows as CSV (CSV_COLUMNS)."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as fh:
        out = csv.writer(fh)
        out.writerow(CSV_COLUMNS)
        for r in rows:
            out.writerow(["%.6g" % r[k] if isinstance(r[k], float) else r[k] for k in CSV_COLUMNS])
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m continuum.yield_zone", description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    ap.add_argument("--scale", default=None, help="scale of the config (default: its `scale`; the twin is "
                    "continuum, the same at every scale)")
    ap.add_argument("--case", nargs="+", default=["A", "D"], help="cases (default: A D)")
    ap.add_argument("--out", required=True, help="CSV: " + ", ".join(CSV_COLUMNS))
    ap.add_argument("--h-mm", type=float, default=et.DEFAULT_ELEMENT_SIZE_MM, help="target element size (mm)")
    ap.add_argument("--phi-s", type=float, nargs="+", default=list(DEFAULT_SAND_FRICTION_DEG),
                    help="sand friction angles phi_s, deg (default: %s)"
                    % " ".join(map(str, DEFAULT_SAND_FRICTION_DEG)))
    ap.add_argument("--phi-a", type=float, default=DEFAULT_AGGREGATE_FRICTION_DEG,
                    help="aggregate friction angle phi_a, deg (default: %g)" % DEFAULT_AGGREGATE_FRICTION_DEG)
    ap.add_argument("--k0", nargs="+", default=list(DEFAULT_K0),
                    help="K0 values: 'jaky' (1 - sin(phi) of each material) or numbers (default: jaky 1.0)")
    ap.add_argument("--load-fractions", type=float, nargs="+", default=list(DEFAULT_LOAD_FRACTIONS),
                    help="fractions of load.peak_load_N (default: 0.1 0.3 0.5 1.0)")
    ap.add_argument("--area-fraction", type=float, default=DEFAULT_AREA_FRACTION,
                    help="the ground's area fraction in gamma = phi_A rho_g g (default: %g)" % DEFAULT_AREA_FRACTION)
    a = ap.parse_args(argv)
    for k in a.k0:
        try:
            k == "jaky" or float(k)
        except ValueError:
            ap.error("--k0 %r: 'jaky' or a number" % k)
    cfg = load_config(a.config, scale=a.scale)
    unknown = [c for c in a.case if c not in cfg["cases"]]
    if unknown:
        ap.error("unknown case(s) %s; the config's: %s" % (", ".join(unknown), ", ".join(cfg["cases"])))
    rows, seconds = study(cfg, a.case, a.h_mm * MM, a.phi_s, a.phi_a, a.k0, a.load_fractions, a.area_fraction)
    gamma, model = rows[0]["unit_weight_N_m3"], tw.twin_model(cfg, a.case[0])
    sys.stdout.write("gamma = %.0f N/m^3 (sigma_v0 = %.2f kPa at z = D); plate pressure at the peak %.2f kPa\n"
                     % (gamma, gamma * model.plate_width / KPA,
                        cfg["load"]["peak_load_N"] / (model.plate_width * model.thickness) / KPA))
    for case in a.case:
        r = next(r for r in rows if r["case"] == case)
        sys.stdout.write("%-4s twin w at the peak = %.4f mm  (%d elements, %.1f s)\n"
                         % (case, r["w_peak_mm"], r["elements"], seconds[case]))
    sys.stdout.write(format_table(rows))
    write_table(rows, a.out)


if __name__ == "__main__":
    main()
