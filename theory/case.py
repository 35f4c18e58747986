"""One foundation case of the study: from plate force, geometry and n to every settlement term."""
import math
from dataclasses import dataclass

from .design_methods import balaam_booker_unit_cell, priebe_improvement_factor, priebe_stress_ratio
from .load_model import column_and_soil_load
from .problem import PileSoilUnit
from .readings import get_reading
from .settlement import (column_head_settlements, column_settlement_w1, cushion_compression_w2,
                         underlying_layer_w3)


@dataclass(frozen=True)
class FoundationCase:
    """A column case in SI units (m, N, Pa, rad); ``stress_ratio`` is n = sigma_c / sigma_s.

    ``reading``: 'consistent', 'as_printed' or a :class:`theory.readings.Reading`, the reading
    of the printed equations; it sets the plate shape of the load and the closed route's switches.
    """
    radius: float
    equivalent_radius: float
    length: float
    stress_ratio: float
    plate_force: float
    plate_width: float
    out_of_plane_thickness: float
    column_spacing: float
    columns_under_plate: int
    cushion_thickness: float
    model_height: float
    soil_modulus: float
    soil_poisson: float
    column_modulus: float
    column_poisson: float
    column_friction_angle: float
    beta_R: float = 0.65
    xi_R: float = 0.65
    correction_lambda: float = 0.75
    load_model: str = "plate_pressure"
    reading: object = "consistent"


def _loads(case):
    return column_and_soil_load(
        case.plate_force, case.stress_ratio, case.radius, case.column_spacing, case.columns_under_plate,
        case.plate_width, case.out_of_plane_thickness, case.load_model, get_reading(case.reading).plate_shape)


def pile_soil_unit(case):
    """The axisymmetric unit of §3 for ``case`` (load model of theory/load_model.py)."""
    head, soil_pressure, _, _ = _loads(case)
    return PileSoilUnit(radius=case.radius, equivalent_radius=case.equivalent_radius, length=case.length,
                        pile_top_force=head, soil_pressure=soil_pressure, plate_half_width=case.plate_width / 2,
                        soil_modulus=case.soil_modulus, soil_poisson=case.soil_poisson,
                        column_modulus=case.column_modulus, column_poisson=case.column_poisson,
                        column_friction_angle=case.column_friction_angle, beta_R=case.beta_R, xi_R=case.xi_R)


def settlement_terms(case, segments=200, routes=("numeric", "closed")):
    """Every term of Eq 1 except m, in SI, for the ``routes`` asked, with the design methods beside.

    Returns a flat dict: w1_numeric_m, w1_closed_m (Eq 49; in the closed route the head
    settlement of the case's reading, switch ``head_settlement``), w2_m (Eq 50), w3_m, the loads
    P (N), q_s and q (Pa), the replacement ratio a, Brauns' l0 (m), the Priebe n0 and stress
    ratio, and the Balaam-Booker settlement ratio and stress ratio.
    """
    _, _, q, a = _loads(case)
    unit = pile_soil_unit(case)
    heads = column_head_settlements(unit, segments, case.reading, routes)
    w2 = cushion_compression_w2(q, case.cushion_thickness, case.soil_modulus)
    w3 = underlying_layer_w3(q, case.plate_width / 2, case.cushion_thickness + case.length, case.model_height,
                             case.soil_modulus)
    bb_ratio, bb_n = balaam_booker_unit_cell(case.column_modulus, case.column_poisson, case.soil_modulus,
                                             case.soil_poisson, a)
    out = {
        "pile_top_force_N": unit.pile_top_force,
        "soil_pressure_Pa": unit.soil_pressure,
        "plate_pressure_Pa": q,
        "replacement_ratio": a,
        "bulging_length_m": unit.l0,
        "reading": get_reading(case.reading).name,
        "w2_m": w2,
        "w3_m": w3,
        "priebe_n0": priebe_improvement_factor(case.column_friction_angle, case.soil_poisson, a),
        "priebe_stress_ratio": priebe_stress_ratio(case.column_friction_angle, case.soil_poisson, a),
        "balaam_booker_settlement_ratio": bb_ratio,
        "balaam_booker_stress_ratio": bb_n,
    }
    if "numeric" in routes:
        out["w1_numeric_m"] = column_settlement_w1(heads["w12_numeric_m"], case.correction_lambda)
    if "closed" in routes:
        out["w1_closed_m"] = column_settlement_w1(heads["w_head_closed_m"], case.correction_lambda)
    out.update(heads)
    return out


def case_from_config(cfg, radius_mm, equivalent_radius_mm, length_mm, stress_ratio):
    """A :class:`FoundationCase` from a config dict in the config's units (mm, N, MPa, deg).

    ``cfg`` is the (effective) content of config.yaml; only plain dict access, no files.
    ``theory.reading`` (default 'consistent') selects the reading of the printed equations.
    """
    mm = 1e-3
    mat = cfg["materials"]
    th = cfg["theory"]
    return FoundationCase(
        radius=radius_mm * mm, equivalent_radius=equivalent_radius_mm * mm, length=length_mm * mm,
        stress_ratio=stress_ratio, plate_force=cfg["load"]["peak_load_N"], plate_width=cfg["plate"]["width_mm"] * mm,
        out_of_plane_thickness=cfg["model"]["out_of_plane_thickness_mm"] * mm,
        column_spacing=cfg["columns"]["spacing_mm"] * mm, columns_under_plate=cfg["columns"]["count_under_plate"],
        cushion_thickness=cfg["model"]["cushion_thickness_mm"] * mm, model_height=cfg["model"]["height_mm"] * mm,
        soil_modulus=mat["sand"]["youngs_modulus_MPa"] * 1e6, soil_poisson=mat["sand"]["poisson_ratio"],
        column_modulus=mat["aggregate"]["youngs_modulus_MPa"] * 1e6, column_poisson=mat["aggregate"]["poisson_ratio"],
        column_friction_angle=math.radians(mat["aggregate"]["friction_angle_deg"]),
        beta_R=th["beta_R"], xi_R=th["xi_R"], correction_lambda=th["lambda"], load_model=th["load_model"],
        reading=get_reading(th.get("reading", "consistent")).name)
