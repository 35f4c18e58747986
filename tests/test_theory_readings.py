"""theory/: the two readings (theory/readings.py, theory/README.md: the table of switches) and the
derivations behind the switches."""
import math

import numpy as np
import pytest

from theory import readings as rd
from theory.__main__ import fitted_predictions, paper_table3, paper_terms
from theory.closed_form import (_zone, closed_form_profile, coefficient_A, coefficient_B, decay_rho,
                                head_soil_settlement, reflected_decay_kappa, soil_compression_gradient_zeta,
                                zone_base_force)
from theory.kernels import base_reaction_settlement, soil_load_settlement
from theory.paper_data import TABLE3 as TABLE3_PAPER
from theory.pile import friction_from_axial_stress_gradient
from tests.test_theory import E_A, E_S, NU_A, NU_S, PHI_A, unit


# --- the two readings (theory/readings.py, theory/README.md: table of switches) ---------------


@pytest.fixture(scope="module")
def cfg():
    from gesc.config import load_config
    return load_config(None)


# Captured from the code before the readings existed (commit 089c65d, venv numpy 2, rel 1e-9), by
# this module's `table` fixture (theory/__main__.py's paper_table3 on config.yaml, as `python -m
# theory paper` runs it) at that commit: the reading `consistent` must give these numbers unchanged.
BEFORE_M = {"numeric": 289.3060245777317, "closed": 71.91384211785031}
BEFORE = {
    "B": (4.79869783706e-05, 0.000245307177195, 5.99146695735e-05, 1.55172413793e-05, 6.83553814051e-06, 12.9947015912, 4.10522588696),
    "C": (3.46183698508e-05, 0.000132049850693, 4.12617829567e-05, 1.55172413793e-05, 6.83553814051e-06, 12.5851532269, 6.14229108022),
    "D": (2.83293463316e-05, 8.82767956008e-05, 3.24500903564e-05, 1.55172413793e-05, 6.83553814051e-06, 12.7054384284, 7.99289507029),
    "E": (3.85931505661e-05, 7.4765436378e-05, 4.67409918473e-05, 1.55172413793e-05, 2.75795570363e-05, 12.1910226848, 7.85031164157),
    "F": (3.39448426853e-05, 8.54091672393e-05, 4.02566717547e-05, 1.55172413793e-05, 1.57444984628e-05, 13.5022852054, 8.16257998188),
}
BEFORE_KEYS = ("w1_numeric_m", "w1_closed_m", "w11_closed_m", "w2_m", "w3_m", "base_force_closed_N",
               "bulging_zone_base_force_closed_N")


@pytest.fixture(scope="module")
def table(cfg):
    return paper_table3(cfg, cfg["theory"]["numeric_segments"])


def test_consistent_reading_gives_the_numbers_of_before(table):
    rows, summary = table
    for route, m in BEFORE_M.items():
        assert summary["m"][route] == pytest.approx(m, rel=1e-9), route
    for name, values in BEFORE.items():
        terms = summary["terms"][name]
        for key, before in zip(BEFORE_KEYS, values, strict=True):
            assert terms[key] == pytest.approx(before, rel=1e-9), "%s %s: before %r, now %r" % (name, key, before, terms[key])


def test_as_printed_reproduces_the_paper_and_beats_the_constant_predictor(table):
    """The as_printed target: rms <= 5 %, max <= 10 %, one m, rms at most half the constant's."""
    rows, summary = table
    rms, mx = summary["rms_err_pct"], summary["max_abs_err_pct"]
    # the constant predictor (one settlement for every case, the paper's mean) against the paper's
    # Table 3 (every case 10.86 mm): arithmetic on the paper's five values (theory/README.md), 8.6 % rms,
    # 14.0 % max
    assert rms["constant"] == pytest.approx(8.6, abs=0.05) and mx["constant"] == pytest.approx(14.0, abs=0.05)
    assert rms["as_printed"] <= 5.0, "as_printed rms %.2f %%" % rms["as_printed"]
    assert mx["as_printed"] <= 10.0, "as_printed max %.2f %%" % mx["as_printed"]
    assert rms["as_printed"] <= 0.5 * rms["constant"], (rms["as_printed"], rms["constant"])
    assert isinstance(summary["m"]["as_printed"], float) and summary["m"]["as_printed"] > 0   # one m for all cases


def _as_printed_fit(cfg, reading):
    """(rms %, {case: w1}) of the closed route in ``reading``, m fitted to the paper's theory column."""
    target = {n: TABLE3_PAPER[n][4] * 1e-3 for n in TABLE3_PAPER}
    terms = paper_terms(cfg, 20, reading, routes=("closed",))
    _, w = fitted_predictions(terms, "closed", target)
    errs = [100 * (w[n] / target[n] - 1) for n in target]
    return math.sqrt(sum(e * e for e in errs) / len(errs)), terms


@pytest.fixture(scope="module")
def as_printed_fit(cfg):
    """_as_printed_fit of as_printed itself: what each flipped switch is compared with."""
    return _as_printed_fit(cfg, rd.AS_PRINTED)


@pytest.mark.parametrize("switch", sorted(rd.SWITCHES))
def test_no_dead_switch(cfg, as_printed_fit, switch):
    """Flipping any one switch of as_printed changes every case's w1 and the fitted rms."""
    base_rms, base = as_printed_fit
    rms, flipped = _as_printed_fit(cfg, rd.AS_PRINTED.flipped(switch))
    assert abs(rms - base_rms) > 0.05, "%s: rms %.3f %% -> %.3f %%" % (switch, base_rms, rms)
    for name in base:
        change = abs(flipped[name]["w1_closed_m"] / base[name]["w1_closed_m"] - 1)
        assert change > 1e-4, "%s leaves w1 of case %s unchanged (%.2g)" % (switch, name, change)


# what a switch must leave alone: the quantities upstream of it
UPSTREAM = {
    "head_settlement": ("w11_closed_m", "w12_closed_m", "base_force_closed_N", "w2_m", "w3_m"),
    "base_kernel": ("w12_closed_m", "base_force_closed_N", "bulging_zone_base_force_closed_N", "w2_m"),
    "friction_kernel": ("w12_closed_m", "base_force_closed_N", "bulging_zone_base_force_closed_N", "w2_m"),
    "friction_distance": ("w12_closed_m", "base_force_closed_N", "bulging_zone_base_force_closed_N", "w2_m"),
    "soil_load_kernel": ("w12_closed_m", "base_force_closed_N", "bulging_zone_base_force_closed_N", "w2_m"),
    "coefficient_radius": ("bulging_zone_base_force_closed_N", "pile_top_force_N", "w2_m", "w3_m"),
    "lower_zone_depth": ("bulging_zone_base_force_closed_N", "pile_top_force_N", "w2_m", "w3_m"),
    "lower_zone_n1": ("bulging_zone_base_force_closed_N", "pile_top_force_N", "w2_m", "w3_m"),
    "kappa_exponent": ("pile_top_force_N", "soil_pressure_Pa", "w2_m", "w3_m"),
    "zeta": ("pile_top_force_N", "soil_pressure_Pa", "w2_m", "w3_m"),
    "kappa_friction_sign": ("pile_top_force_N", "soil_pressure_Pa", "w2_m", "w3_m"),
    "zone_forces": ("pile_top_force_N", "soil_pressure_Pa", "w2_m", "w3_m"),
    "plate_shape": ("bulging_length_m",),
}


@pytest.fixture(scope="module")
def closed_terms(cfg):
    """paper_terms of each reading (closed route): what each flipped switch is compared with."""
    return {reading.name: paper_terms(cfg, 20, reading, routes=("closed",)) for reading in (rd.AS_PRINTED, rd.CONSISTENT)}


@pytest.mark.parametrize("switch", sorted(rd.SWITCHES))
def test_a_switch_leaves_what_it_does_not_read_unchanged(cfg, closed_terms, switch):
    """Both readings share everything upstream of a switch: flipping it leaves that identical."""
    assert set(UPSTREAM) == set(rd.SWITCHES)
    for reading in (rd.AS_PRINTED, rd.CONSISTENT):
        a = closed_terms[reading.name]
        b = paper_terms(cfg, 20, reading.flipped(switch), routes=("closed",))
        for name in a:
            for key in UPSTREAM[switch]:
                assert b[name][key] == a[name][key], "%s flips %s of case %s" % (switch, key, name)


def test_reading_from_config_and_validation(cfg):
    from theory import case_from_config
    assert cfg["theory"]["reading"] == "consistent"
    as_printed = dict(cfg, theory=dict(cfg["theory"], reading="as_printed"))
    assert case_from_config(as_printed, 12.5, 14.84, 250.0, 9.2).reading == "as_printed"
    without = dict(cfg, theory={k: v for k, v in cfg["theory"].items() if k != "reading"})
    assert case_from_config(without, 12.5, 14.84, 250.0, 9.2).reading == "consistent"
    with pytest.raises(ValueError, match="reading"):
        rd.get_reading("literal")
    with pytest.raises(ValueError, match="zeta"):
        rd.Reading(**dict(rd.AS_PRINTED.switches(), name="bad", zeta="sometimes"))


# --- derivations behind the switches (theory/README.md) ------------------------------------------

def test_printed_kappa_exponent_is_the_reflected_one_times_a_constant():
    """Eqs 30-31: the printed exponent multiplies kappa by e^(2 r/A) = e^(2 tan phi/mu_a) ~ 270;
    the log-derivative (psi, Eq 35) is the same for both, so only Eq 39 tells them apart."""
    r = 0.0148
    A, B = coefficient_A(r, NU_A, PHI_A), coefficient_B(r, E_A, E_S, NU_S)
    u = np.linspace(r, 0.06, 7)
    ratio = reflected_decay_kappa(u, A, B, r, printed=True) / reflected_decay_kappa(u, A, B, r)
    assert np.allclose(ratio, math.exp(2 * math.tan(PHI_A) / NU_A), rtol=1e-10)
    assert 260 < ratio[0] < 280
    assert reflected_decay_kappa(r, A, B, r) == pytest.approx(float(decay_rho(r, A, B)), rel=1e-14)   # = theta_1


def test_printed_zeta_is_not_the_gradient_of_n1():
    y = np.linspace(0.01, 0.3, 13)
    printed = soil_compression_gradient_zeta(y, 0.145, NU_S, printed=True)
    derivative = soil_compression_gradient_zeta(y, 0.145, NU_S)
    # they differ by 2 mu times the y a^2/q^3 term
    q = np.sqrt(y ** 2 + 0.145 ** 2)
    assert np.allclose(printed - derivative, 2 * NU_S * y * 0.145 ** 2 / q ** 3, rtol=1e-12)


def test_printed_zone_force_drops_the_rho_term_of_pi_r2_sigma():
    """Eq 38 with f read as P is pi r_e^2 sigma(l0) (Eq 26) without the P rho(l0) term."""
    u = unit()
    eq = rd.Reading(**dict(rd.CONSISTENT.switches(), name="eq"))
    printed = eq.flipped("zone_forces")
    r_e, l0 = u.equivalent_radius, u.l0
    A, B = coefficient_A(r_e, NU_A, PHI_A), coefficient_B(r_e, E_A, E_S, NU_S)
    full = zone_base_force(u, 0.0, l0, r_e, u.pile_top_force, eq)
    assert zone_base_force(u, 0.0, l0, r_e, u.pile_top_force, printed) == pytest.approx(
        full - u.pile_top_force * float(decay_rho(l0, A, B)), rel=1e-12)


def test_printed_kernels_against_the_consistent_ones():
    """Eq 9 is Eq 6 at zero distance with f = 2 P_R/(pi r^2): twice the mean-pressure kernel;
    Eq 14 carries 4/pi over the Boussinesq disc."""
    P, r, beta = 20.0, 0.0125, 0.65
    assert beta * (1 - NU_S ** 2) * P / (E_S * r) == pytest.approx(
        2 * base_reaction_settlement(P, r, 0.0, E_S, NU_S, beta), rel=1e-12)
    u = unit()
    prof, _ = closed_form_profile(u)
    consistent = head_soil_settlement(u, prof, rd.CONSISTENT)
    only_load = rd.CONSISTENT.flipped("soil_load_kernel")
    extra = (4 / math.pi - 1) * soil_load_settlement(u.soil_pressure, u.plate_half_width, 0.0, E_S, NU_S, u.beta_R)
    assert head_soil_settlement(u, prof, only_load) == pytest.approx(consistent + extra, rel=1e-12)


def test_as_printed_friction_is_not_in_equilibrium_and_p1_goes_negative():
    """Documented defects of the print kept by as_printed: with the printed + sign, tau is not
    -(r/2) d sigma/dy, and Eq 41 gives the non-bulging zone a negative head force (case D)."""
    u = unit()
    y = np.linspace(0.002, u.l0 - 0.002, 20)
    h = 1e-7
    args = (u, 0.0, u.l0, u.equivalent_radius, u.pile_top_force)
    s_plus, _ = _zone(*args, y + h, rd.AS_PRINTED)
    s_minus, _ = _zone(*args, y - h, rd.AS_PRINTED)
    _, tau = _zone(*args, y, rd.AS_PRINTED)
    expected = friction_from_axial_stress_gradient(u.equivalent_radius, (s_plus - s_minus) / (2 * h))
    assert not np.allclose(tau, expected, rtol=1e-3)
    _, p1 = closed_form_profile(u, reading=rd.AS_PRINTED)
    assert p1 < 0
