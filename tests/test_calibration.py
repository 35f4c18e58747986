"""The biaxial calibration: the analysis on synthetic records, the search step, the config
plumbing, and a smoke-size biaxial test through the real YADE."""
import json
import math
import os
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest
import yaml

from gesc import biaxial as bx
from gesc import calibration as gcal
from gesc.config import ConfigError, load_config

from conftest import REPO


def linear_record(E_kpa, nu, sigma3, eps_max=0.02, n=200, q_peak_at=0.6):
    """An elastic-perfectly-plastic-looking record: linear up to a peak, then flat."""
    eps = np.linspace(0, eps_max, n)
    q = E_kpa * eps
    q_peak = E_kpa * q_peak_at * eps_max
    q = np.minimum(q, q_peak)
    # make the peak unique: soften slightly after it
    k = int(np.argmax(q >= q_peak))
    q[k + 1:] -= 1e-6 * np.arange(1, n - k)
    return {"axial_strain": eps, "lateral_strain": -nu * eps, "volumetric_strain": (1 - nu) * eps,
            "axial_stress_kPa": sigma3 + q, "lateral_stress_kPa": np.full(n, sigma3), "deviator_kPa": q,
            "platen_imbalance": np.zeros(n), "inertial_number": np.full(n, 1e-4)}


def test_secant_modulus_of_a_linear_record_is_recovered_exactly():
    rec = linear_record(E_kpa=12345.0, nu=0.3, sigma3=10.0)
    E50, e50 = bx.secant_modulus_50(rec["axial_strain"], rec["deviator_kPa"])
    assert E50 == pytest.approx(12345.0, rel=1e-12)
    assert bx.poisson_ratio_secant(rec["axial_strain"], rec["lateral_strain"], e50) == pytest.approx(0.3, rel=1e-12)


def test_secant_modulus_ignores_the_start_offset_and_uses_half_the_peak():
    eps = np.array([0.0, 0.001, 0.002, 0.004, 0.008, 0.010])
    q = np.array([1.0, 3.0, 5.0, 7.0, 9.0, 8.0])      # peak 9 at 0.008; half-way from q0=1 is 5 at 0.002
    E50, e50 = bx.secant_modulus_50(eps, q)
    assert e50 == pytest.approx(0.002)
    assert E50 == pytest.approx((5.0 - 1.0) / 0.002)


def test_a_record_that_never_rises_is_refused():
    with pytest.raises(ValueError, match="never rises"):
        bx.secant_modulus_50(np.linspace(0, 0.01, 5), np.array([5.0, 4.0, 3.0, 2.0, 1.0]))


def test_mohr_coulomb_envelope_recovers_phi_and_c():
    phi, c = math.radians(33.0), 2.0
    s3 = np.array([5.0, 10.0, 20.0])
    # sigma1 on the envelope: sigma1 = sigma3 (1 + sin)/(1 - sin) + 2 c cos/(1 - sin)
    s1 = s3 * (1 + math.sin(phi)) / (1 - math.sin(phi)) + 2 * c * math.cos(phi) / (1 - math.sin(phi))
    phi_fit, c_fit = bx.mohr_coulomb_envelope(s1, s3)
    assert phi_fit == pytest.approx(33.0, abs=1e-9)
    assert c_fit == pytest.approx(2.0, abs=1e-9)


def test_dilatancy_angle_of_a_constant_dilation_rate():
    eps1 = np.linspace(0, 0.05, 101)
    slope = -0.4                                   # eps_v falls: dilation
    psi = bx.dilatancy_angle(eps1, slope * eps1, eps_peak=0.02)
    assert psi == pytest.approx(math.degrees(math.asin(0.4 / 2.4)), abs=1e-9)


def test_plane_strain_equivalent():
    E, nu = bx.plane_strain_equivalent(10.0, 0.25)
    assert nu == pytest.approx(0.2)
    assert E == pytest.approx(10.0 * 0.96)


def test_macro_properties_over_three_confinements():
    recs = {s: linear_record(E_kpa=8000.0 + 100 * s, nu=0.28, sigma3=s) for s in (5.0, 10.0, 20.0)}
    macro = bx.macro_properties(recs, reference_kpa=10.0)
    assert macro["reference_confining_kPa"] == 10.0
    assert macro["youngs_modulus_MPa"] == pytest.approx(9.0, rel=1e-9)
    assert macro["poisson_ratio"] == pytest.approx(0.28, rel=1e-9)
    assert len(macro["per_test"]) == 3


def test_search_moves_each_micro_parameter_the_right_way_and_stays_in_bounds():
    goal = {"youngs_modulus_MPa": 10.0, "poisson_ratio": 0.3, "friction_angle_deg": 35.0}
    bounds = {"kn_N_per_m": [1e5, 1e10], "ks_ratio": [0.02, 1.0], "friction_deg": [5.0, 80.0]}
    micro = {"kn_N_per_m": 1e7, "ks_ratio": 0.5, "friction_deg": 30.0}
    macro = {"youngs_modulus_MPa": 5.0, "poisson_ratio": 0.2, "friction_angle_deg": 25.0}
    new = bx.next_micro([(micro, macro)], goal, bounds)
    assert new["kn_N_per_m"] == pytest.approx(2e7)         # E proportional to kn
    assert new["ks_ratio"] < 0.5                           # nu too low: softer shear springs
    assert new["friction_deg"] > 30.0                      # phi too low: more friction
    far = {"youngs_modulus_MPa": 5.0, "poisson_ratio": 0.2, "friction_angle_deg": 0.1}
    assert bx.next_micro([(micro, far)], goal, bounds)["friction_deg"] == 80.0


def test_calibration_search_converges_on_a_model_material():
    """The search on a smooth made-up response E = kn/1e6 * (1 + r), nu = (1 - r)/(3 + r), phi = 0.6 mu + 8."""
    goal = {"youngs_modulus_MPa": 10.0, "poisson_ratio": 0.3, "friction_angle_deg": 35.0}
    bounds = {"kn_N_per_m": [1e5, 1e10], "ks_ratio": [0.02, 1.0], "friction_deg": [5.0, 80.0]}

    def response(m):
        r = m["ks_ratio"]
        return {"youngs_modulus_MPa": m["kn_N_per_m"] / 1e6 * (1 + r), "poisson_ratio": (1 - r) / (3 + r),
                "friction_angle_deg": 0.6 * m["friction_deg"] + 8.0}

    hist = []
    micro = {"kn_N_per_m": 1e7, "ks_ratio": 0.5, "friction_deg": 26.6}
    for _ in range(8):
        macro = response(micro)
        hist.append((micro, macro))
        if max(abs(e) for e in bx.relative_errors(macro, goal).values()) < 0.01:
            break
        micro = bx.next_micro(hist, goal, bounds)
    assert max(abs(e) for e in bx.relative_errors(hist[-1][1], goal).values()) < 0.01


def test_config_refuses_a_reference_outside_the_confining_stresses():
    cfg = load_config(None, "smoke")
    from gesc.config_checks import cross_field_errors
    cfg["calibration"]["reference_confining_kPa"] = 50.0
    problems = cross_field_errors(cfg, cfg)
    assert any("calibration.reference_confining_kPa" in p for p in problems)


def test_missing_calibration_file_is_a_clear_error(tmp_path):
    cfg = load_config(None, "smoke")
    with pytest.raises(ConfigError, match="biaxial"):
        gcal.with_micro_parameters(cfg, str(tmp_path))


def test_calibrated_values_reach_the_config(tmp_path):
    cfg = load_config(None, "smoke")
    for m in ("sand", "aggregate"):
        (tmp_path / ("%s.json" % m)).write_text(json.dumps({
            "material": m, "converged": True,
            "micro": {"kn_N_per_m": 2.5e7, "ks_ratio": 0.2, "friction_deg": 33.0},
            "macro": {"youngs_modulus_MPa": 9.5, "poisson_ratio": 0.31, "friction_angle_deg": 30.0}}))
    out, source = gcal.with_micro_parameters(cfg, str(tmp_path))
    assert out["materials"]["sand"]["contact_normal_stiffness_N_per_m"] == 2.5e7
    assert out["materials"]["aggregate"]["contact_stiffness_ratio"] == 0.2
    assert source["sand"]["converged"] is True
    macro = gcal.with_measured_macro(cfg, str(tmp_path))
    assert macro["materials"]["sand"]["youngs_modulus_MPa"] == 9.5
    assert macro["materials"]["aggregate"]["friction_angle_deg"] == 30.0
    assert macro["materials"]["sand"]["friction_angle_deg"] == 30.0
    del cfg["materials"]["sand"]["friction_angle_deg"]  # a material without a phi target gets none
    assert "friction_angle_deg" not in gcal.with_measured_macro(cfg, str(tmp_path))["materials"]["sand"]


def test_calibration_start_is_the_warm_start_or_the_contact_values():
    cfg = load_config(None, "smoke")
    sand = cfg["materials"]["sand"]
    sand["calibration_start"] = {"kn_N_per_m": 3.0e7}
    start = gcal.calibration_start(cfg, "sand")
    assert start == {"kn_N_per_m": 3.0e7, "ks_ratio": sand["contact_stiffness_ratio"],
                     "friction_deg": sand["contact_friction_deg"]}
    del sand["calibration_start"]
    assert gcal.calibration_start(cfg, "sand")["kn_N_per_m"] == sand["contact_normal_stiffness_N_per_m"]


@pytest.fixture(scope="module")
def smoke_biaxial(tmp_path_factory):
    assert shutil.which("yade"), "yade is not installed (make test installs it with apt-get)"
    out = tmp_path_factory.mktemp("biaxial") / "sand.json"
    proc = subprocess.run(["yade", "-n", "-x", "-j1", os.path.join(REPO, "yade_scripts", "biaxial.py"),
                           "--material", "sand", "--scale", "smoke", "--no-search", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return out


@pytest.mark.dem
def test_smoke_biaxial_writes_the_calibration_and_its_records(smoke_biaxial):
    cal = json.loads(smoke_biaxial.read_text())
    assert cal["material"] == "sand"
    for key in ("micro", "macro", "targets", "iterations", "relative_errors", "method"):
        assert key in cal
    # the sand's targets: E, nu and phi (config.yaml materials.sand)
    assert set(cal["targets"]) == {"youngs_modulus_MPa", "poisson_ratio", "friction_angle_deg"}
    assert cal["targets"]["friction_angle_deg"] == load_config(None, "smoke")["materials"]["sand"]["friction_angle_deg"]
    # the search starts where the config says (materials.sand.calibration_start)
    start = gcal.calibration_start(load_config(None, "smoke"), "sand")
    assert cal["iterations"][0]["micro"] == pytest.approx(start)
    tests = pd.read_csv(str(smoke_biaxial).replace(".json", "_tests.csv"))
    cfg = load_config(None, "smoke")
    assert sorted(tests["confining_kPa"].unique()) == sorted(cfg["calibration"]["confining_stresses_kPa"])


@pytest.mark.dem
def test_smoke_biaxial_stress_rises_with_strain_and_confinement_holds(smoke_biaxial):
    tests = pd.read_csv(str(smoke_biaxial).replace(".json", "_tests.csv"))
    for sigma, df in tests.groupby("confining_kPa"):
        q = df["deviator_kPa"].to_numpy()
        eps = df["axial_strain"].to_numpy()
        assert eps[-1] > eps[0]
        k_peak = int(np.argmax(q))
        assert q[k_peak] > q[0] + 0.3 * sigma          # the sample carries a deviator
        assert eps[k_peak] > 0
        # the lateral servo holds sigma3: median within 5 %, over the whole test
        lat = df["lateral_stress_kPa"].to_numpy()
        assert abs(np.median(lat) - sigma) < 0.05 * sigma


@pytest.mark.dem
def test_a_sand_sample_made_as_a_radius_expansion_ground_is_looser(smoke_biaxial, tmp_path):
    # calibration.sample_preparation: as_the_ground: the sample is grown and compacted with friction
    # to the deposit's fraction, as packing.deposit: radius_expansion makes the ground: it is
    # looser, with fewer contacts, than the default (frictionless) sample at every confinement
    with open(os.path.join(REPO, "config.yaml")) as fh:
        raw = yaml.safe_load(fh)
    raw["calibration"]["sample_preparation"] = "as_the_ground"
    raw["scales"]["smoke"]["packing"].update(deposit="radius_expansion", expansion_area_fraction=0.80)
    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump(raw))
    out = tmp_path / "sand.json"
    proc = subprocess.run(["yade", "-n", "-x", "-j1", os.path.join(REPO, "yade_scripts", "biaxial.py"),
                           "--config", str(config), "--material", "sand", "--scale", "smoke", "--no-search",
                           "--out", str(out)], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    loose, dense = json.loads(out.read_text()), json.loads(smoke_biaxial.read_text())
    assert loose["sample"]["preparation"] == "as_the_ground" and loose["sample"]["grown_to_area_fraction"] == 0.80
    assert loose["sample"]["growth_friction_deg"] == loose["iterations"][0]["micro"]["friction_deg"] > 0
    for sigma, test in loose["iterations"][0]["tests"].items():
        state, ref = test["consolidated"], dense["iterations"][0]["tests"][sigma]["consolidated"]
        assert state["area_fraction"] < ref["area_fraction"] - 0.01, (sigma, state, ref)
        assert state["coordination"] < ref["coordination"] - 0.2, (sigma, state, ref)


@pytest.mark.dem
def test_smoke_biaxial_macro_values_are_physical(smoke_biaxial):
    cal = json.loads(smoke_biaxial.read_text())
    macro = cal["macro"]
    assert macro["youngs_modulus_MPa"] > 0
    assert 0 < macro["poisson_ratio"] < 1.0
    assert 5.0 < macro["friction_angle_deg"] < 45.0


# ----------------------------------------------------------------------------- the sample in an oedometer
def oedometer_record(material, E_MPa, nu, M_load, M_unload, prepare=0.5, start=1.0, increment=5.0):
    """What yade_scripts/oedometer.py writes, for a sample of known constrained moduli."""
    return {"material": material, "prepare_kPa": prepare, "start_kPa": start, "increment_kPa": increment,
            "calibration": {"plane_strain_equivalent": {"youngs_modulus_MPa": E_MPa, "poisson_ratio": nu}},
            "consolidated": {"area_fraction": 0.83, "coordination": 3.9, "rattler_fraction": 0.05},
            "constrained_modulus_loading_MPa": M_load, "constrained_modulus_unloading_MPa": M_unload,
            "lateral_stress_ratio_loading": 0.3}


def test_the_oedometer_table_sets_the_measured_modulus_against_the_calibrated_one():
    from validation import sample_oedometer as so
    # E = 10 MPa, nu = 0.25: M = 10 (0.75)/(1.25 x 0.5) = 12 MPa
    sand = so.row(oedometer_record("sand", 10.0, 0.25, 9.0, 12.0))
    assert sand["M_calibrated_MPa"] == pytest.approx(12.0)
    assert sand["loading_over_calibrated"] == pytest.approx(0.75)
    assert sand["unloading_over_calibrated"] == pytest.approx(1.0)
    # nu = 0: M = E
    agg = so.row(oedometer_record("aggregate", 30.0, 0.0, 27.0, 36.0))
    assert agg["M_calibrated_MPa"] == pytest.approx(30.0)
    ratios = so.stiffness_ratios([sand, agg, so.row(oedometer_record("sand", 10.0, 0.25, 5.0, 6.0, start=2.0))])
    assert ratios == [pytest.approx((0.5, 1.0, 3.0, 3.0, 2.5))]      # only the pair of one preparation and start
    with pytest.raises(ValueError, match="two aggregate tests"):
        so.stiffness_ratios([sand, agg, so.row(oedometer_record("aggregate", 30.0, 0.0, 20.0, 25.0))])


@pytest.mark.dem
def test_the_sample_in_an_oedometer_is_loaded_without_lateral_strain_and_measured(smoke_biaxial, tmp_path):
    out = tmp_path / "oed.json"
    proc = subprocess.run(["yade", "-n", "-x", "-j1", os.path.join(REPO, "yade_scripts", "oedometer.py"),
                           "--material", "sand", "--scale", "smoke", "--materials", str(smoke_biaxial.parent),
                           "--prepare-kPa", "2.5", "--start-kPa", "5", "--increment-kPa", "5", "--levels", "2",
                           "--out", str(out)], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    test = json.loads(out.read_text())
    levels = test["levels_table"]
    assert [round(r["goal_kPa"], 6) for r in levels] == [5.0, 7.5, 10.0, 7.5, 5.0]
    for r in levels:      # every level held at its goal
        assert r["axial_stress_kPa"] == pytest.approx(r["goal_kPa"], rel=0.011)
    assert max(abs(r["width_mm"] - levels[0]["width_mm"]) for r in levels) < 1e-9     # no lateral strain
    assert all(r["tangent_modulus_MPa"] > 0 for r in levels[1:3])
    strains = [r["axial_strain"] for r in levels]
    assert strains[1] > 0 and strains[2] > strains[1] and strains[3] < strains[2]
    # the lateral stress rises with the axial one (the lateral platens do not give way), less than it
    assert 0 < test["lateral_stress_ratio_loading"] < 1
    assert test["constrained_modulus_loading_MPa"] > 0
    assert test["constrained_modulus_unloading_MPa"] >= 0.9 * test["constrained_modulus_loading_MPa"]
    cal = json.loads(smoke_biaxial.read_text())
    assert test["micro"] == cal["micro"]


@pytest.mark.dem
def test_the_oedometer_refuses_a_sample_prepared_above_its_start(smoke_biaxial, tmp_path):
    proc = subprocess.run(["yade", "-n", "-x", "-j1", os.path.join(REPO, "yade_scripts", "oedometer.py"),
                           "--material", "sand", "--scale", "smoke", "--materials", str(smoke_biaxial.parent),
                           "--prepare-kPa", "3", "--start-kPa", "2", "--out", str(tmp_path / "o.json")],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    assert "--prepare-kPa" in proc.stderr and "[0.1, --start-kPa" in proc.stderr
    assert not (tmp_path / "o.json").exists()
