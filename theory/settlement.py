"""Total settlement of the GESC composite foundation (Eqs 1, 49, 50) and the cyclic ratio m."""

import numpy as np

from .closed_form import closed_form_profile, head_soil_settlement, head_stress_mismatch
from .numeric import solve_compatibility
from .profile import column_settlement, gauss_nodes
from .readings import CONSISTENT, get_reading


def column_settlement_w1(column_head_settlement, correction_lambda):
    """w1 = lambda w11 = lambda w12 (m), Eq 49; lambda = 0.75 in the paper."""
    return correction_lambda * column_head_settlement


def cushion_compression_w2(plate_pressure, cushion_thickness, soil_modulus):
    """w2 (m), Eq 50 read as q l1 / E_s.

    Print: w2 = P l2 / E_s with l2 'the thickness of the sand cushion'. P is a force there, so
    no length comes out; read as the plate pressure q. The cushion is l1 (the Appendix's l2 is
    the underlying layer). One-dimensional compression, no lateral spreading.
    """
    return plate_pressure * cushion_thickness / soil_modulus


def boussinesq_axis_stress(pressure, radius, depth):
    """Vertical stress (Pa) on the axis of a uniformly loaded disc at depth z (Boussinesq)."""
    z = np.asarray(depth, float)
    return pressure * (1.0 - (1.0 + (radius / np.maximum(z, 1e-300)) ** 2) ** -1.5)


def underlying_layer_w3(plate_pressure, plate_half_width, layer_top_depth, layer_bottom_depth, soil_modulus,
                        nodes=64):
    """w3 (m): compression of the soil between the column tip and the model base.

    The paper leaves w3 to the Chinese code (GB 50007 layer-wise summation). Here: the
    Boussinesq axis stress of the plate (disc of radius D/2, pressure q) integrated over the
    layer and divided by E_s, the code's summation in the limit of thin sublayers with E_s as
    the compression modulus. Depths from the ground surface (m). The layer under a column of
    length l is H - l1 - l thick (H = 330 mm != l1 + l + 80 mm: the printed 80 mm underlying
    layer does not fit under a 250 mm column, so the geometry of the model decides).
    """
    if layer_bottom_depth <= layer_top_depth:
        return 0.0
    z, w = gauss_nodes(layer_top_depth, layer_bottom_depth, nodes)
    return float(np.sum(boussinesq_axis_stress(plate_pressure, plate_half_width, z) * w)) / soil_modulus


def total_settlement(m, w1, w2, w3):
    """w = m w1 + w2 + w3 (m), Eq 1."""
    return m * w1 + w2 + w3


def cyclic_ratio_from_control(settlement_after_last_cycle, elastic_settlement):
    """m of Eq 1 from the control case A (-): its cyclic settlement over its static one.

    m = w_A / w_el, w_A the control's DEM settlement after the last cycle and w_el its elastic
    settlement in the theory, w1 + w2 + w3 of the unreinforced ground (the column of soil, n = 1,
    r_e = r), in one length unit. The paper calls m 'the ratio of cyclic displacement' and never
    gives a number. Eq 1 applies m to w1 only, so it does not give back w_A exactly (the m that
    would, (w_A - w2 - w3) / w1, is reported beside it by analysis.tables).
    """
    if elastic_settlement <= 0:
        raise ValueError("the control's elastic settlement must be > 0, got %r" % elastic_settlement)
    return settlement_after_last_cycle / elastic_settlement


def cyclic_ratio_giving_back(settlement, w1, w2, w3):
    """The m with which Eq 1 gives back ``settlement``: m = (w - w2 - w3) / w1 (-), any one length unit.

    Reported beside :func:`cyclic_ratio_from_control` for the control: Eq 1 applies m to w1 only.
    """
    if w1 <= 0:
        raise ValueError("w1 must be > 0, got %r" % w1)
    return (settlement - w2 - w3) / w1


def cyclic_ratio_fit(w1, w_rest, w_target):
    """Least-squares m of Eq 1 over several cases: minimise sum (m w1 + w2 + w3 - w_target)^2.

    w1, w_rest (= w2 + w3) and w_target are arrays over the cases (m); returns m (-). This is a
    fit, to be reported as one.
    """
    w1, w_rest, w_target = (np.asarray(v, float) for v in (w1, w_rest, w_target))
    denom = float(np.sum(w1 ** 2))
    if denom <= 0:
        raise ValueError("cannot fit m: every w1 is zero")
    return float(np.sum(w1 * (w_target - w_rest)) / denom)


def column_head_settlements(unit, segments=200, reading=CONSISTENT, routes=("numeric", "closed")):
    """Both routes for one pile-soil unit: dict of w12 at the head (m) and diagnostics.

    The numerical route has no closed-form readings: it solves Eqs 9-27 with the kernels of
    theory/kernels.py whatever the reading. In the closed route, ``w_head_closed_m`` is the
    settlement Eq 49 takes, by the switch ``head_settlement``: the column's w12 ('pile') or
    the soil's w11 ('soil'), both at the head.
    """
    reading = get_reading(reading)
    out = {}
    if "numeric" in routes:
        num = solve_compatibility(unit, segments)
        out.update({
            "w12_numeric_m": num.head_settlement,
            "w11_numeric_m": num.soil_head_settlement,
            "base_force_numeric_N": num.base_force,
            "min_friction_numeric_Pa": float(np.min(num.friction)),
        })
    if "closed" in routes:
        prof, p1 = closed_form_profile(unit, reading=reading)
        w12, w11 = column_settlement(unit, prof, 0.0), head_soil_settlement(unit, prof, reading)
        out.update({
            "w12_closed_m": w12,
            "w11_closed_m": w11,
            "w_head_closed_m": w11 if reading.head_settlement == "soil" else w12,
            "base_force_closed_N": prof.base_force,
            "bulging_zone_base_force_closed_N": p1,
            "head_stress_mismatch_closed": head_stress_mismatch(unit, reading),
        })
    return out
