"""The screen of the paper's unstated choices: its spec checked before any job, its rows and table."""
import json
import os

import pytest
import yaml

from analysis import regime_screen as rs
from gesc.config import ConfigError, load_config
from gesc.screen import check_level_configs, control_level, level_settings, load_screen, screen_errors
from tests.conftest import REPO

SCREEN = os.path.join(REPO, "configs", "regime_screen.yaml")


@pytest.fixture(scope="module")
def cases():
    return load_config()["cases"]


def test_the_shipped_screen_is_sound_and_every_level_loads(cases):
    screen = load_screen(SCREEN, cases)
    check_level_configs(screen, None, "quick")
    assert "reference" in screen["levels"] and not level_settings(screen, "reference")
    assert control_level(screen, "bonded_chain") == "reference"
    assert level_settings(screen, "radius_expansion_0.80") == [
        "packing.deposit=radius_expansion", "packing.expansion_area_fraction=0.80"]


@pytest.mark.parametrize("edit, named", [
    (lambda s: s["levels"]["reference"].update(ground="nowhere"), "levels.reference.ground"),
    (lambda s: s["materials"]["sand_mu_0.5"].update(sand_contact_friction_deg=95), "sand_contact_friction_deg"),
    (lambda s: s["levels"]["bonded_chain"].pop("control_from"), "levels.bonded_chain"),
    (lambda s: s.update(cases=["D"]), "`cases`"),
    (lambda s: s.update(cycles=0), "`cycles`"),
    (lambda s: s["grounds"]["dense"].update(packing="packing.deposit=frictional"), "grounds.dense.packing"),
    (lambda s: s["materials"]["sand_mu_0.5"].update(search=True), "materials.sand_mu_0.5"),
    (lambda s: s["materials"]["in_place_expansion"].update(search="yes"), "materials.in_place_expansion.search"),
    (lambda s: s["materials"]["in_place_expansion"].update(settings="packing.deposit=frictional"),
     "materials.in_place_expansion.settings"),
])
def test_a_bad_screen_is_refused_naming_the_key(cases, edit, named):
    with open(SCREEN) as fh:
        screen = yaml.safe_load(fh)
    edit(screen)
    problems = screen_errors(screen, cases)
    assert any(named in p for p in problems), problems


def test_a_bad_setting_of_a_level_is_refused_naming_the_level(cases):
    screen = load_screen(SCREEN, cases)
    screen["grounds"]["expansion_0.78"]["packing"] = ["packing.deposit=radius_expansion",
                                                     "packing.expansion_area_fraction=0.95"]
    with pytest.raises(ConfigError, match="level radius_expansion_0.78.*expansion_area_fraction"):
        check_level_configs(screen, None, "quick")


def _single(level, case, seed, w, n, **extra):
    return dict({"kind": "single", "level": level, "case": case, "seed": seed, "w_peak_mm": w, "n_peak": n,
                 "w_twin_mm": 0.1, "recovered_fraction": 0.5, "plate_contacts_peak": 10, "zero_load_drift_mm": 0.001,
                 "area_fraction": 0.8, "coordination": 3.3, "sand_phi_deg": 30.0}, **extra)


def test_the_table_compares_each_column_case_with_its_own_control(cases):
    screen = load_screen(SCREEN, cases)
    screen["seeds"] = [1, 2]
    rows = [_single("reference", "A", 1, 0.2, 1.0), _single("reference", "A", 2, 0.4, 1.0),
            _single("reference", "D", 1, 0.1, 1.5), _single("reference", "D", 2, 0.3, 2.0),
            _single("bonded_chain", "D", 1, 0.15, 3.0)]
    df, md = rs.screen_table(screen, rows, "A")
    ref = df[df["level"] == "reference"].set_index("seed")
    assert ref.loc[1, "D_against_A_pct"] == pytest.approx(-50.0)
    assert ref.loc[2, "D_against_A_pct"] == pytest.approx(-25.0)
    assert ref.loc[1, "A_over_twin"] == pytest.approx(2.0)
    chain = df[df["level"] == "bonded_chain"].set_index("seed")
    assert chain.loc[1, "D_against_A_pct"] == pytest.approx(-25.0)     # against reference's A
    assert chain.loc[1, "n_D_over_A"] == pytest.approx(3.0)
    assert list(chain.index) == [1, 2] and chain["D_against_A_pct"].isna().tolist() == [False, True]
    line = next(x for x in md.splitlines() if x.startswith("| reference |"))
    assert "-37.5 (-50–-25)" in line                                    # mean (min–max) over the seeds


def test_the_cycles_give_the_increments_and_the_course_of_D_against_A(cases):
    screen = load_screen(SCREEN, cases)
    screen["seeds"] = [1]
    rows = [_single("reference", "A", 1, 1.0, 1.0), _single("reference", "D", 1, 0.8, 2.0),
            {"kind": "cycles", "level": "reference", "case": "A", "seed": 1, "w_peak_mm": [1.0, 1.5, 1.7],
             "increments_mm": [0.5, 0.2], "n": [1.0, 1.0, 1.0]},
            {"kind": "cycles", "level": "reference", "case": "D", "seed": 1, "w_peak_mm": [0.8, 1.0, 1.02],
             "increments_mm": [0.2, 0.02], "n": [2.0, 2.2, 2.4]}]
    df, _ = rs.screen_table(screen, rows, "A")
    r = df[df["level"] == "reference"].iloc[0]
    assert r["A10_over_twin"] == pytest.approx(17.0)
    assert (r["A_increment_first_mm"], r["A_increment_last_mm"]) == (0.5, 0.2)
    assert r["D_against_A_first_pct"] == pytest.approx(-20.0)
    assert r["D_against_A_last_pct"] == pytest.approx(100 * (1.02 / 1.7 - 1))
    assert r["n_D_over_A_last"] == pytest.approx(2.4)
    _, md = rs.screen_table(screen, rows, "A", rs.CYCLE_COLUMNS)     # only the levels that were cycled
    assert [x.split("|")[1].strip() for x in md.splitlines()[2:]] == ["reference"]
    _, md = rs.screen_table(screen, rows, "A", rs.SINGLE_COLUMNS)    # every level, measured or not
    assert len(md.splitlines()) == 2 + len(screen["levels"])


def test_publish_records_each_row_once_with_its_provenance(tmp_path):
    row = {"kind": "single", "level": "reference", "case": "A", "seed": 1, "fingerprint": "abc", "w_peak_mm": 0.1}
    path = tmp_path / "results" / "quick" / "reference" / "A" / "seed1" / "single_row.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps(row))
    written = rs.publish(str(tmp_path / "results"), str(tmp_path / "records"))
    assert [os.path.relpath(p, tmp_path) for p in written] == ["records/quick/reference/A_seed1_single.json"]
    record = json.loads(open(written[0]).read())
    assert {"commit", "date", "machine"} <= set(record) and record["w_peak_mm"] == 0.1
    assert rs.publish(str(tmp_path / "results"), str(tmp_path / "records")) == []     # unchanged: not rewritten
    path.write_text(json.dumps(dict(row, w_peak_mm=0.2)))
    assert len(rs.publish(str(tmp_path / "results"), str(tmp_path / "records"))) == 1
    path.write_text(json.dumps(dict(row, commit="abc1234", date="2026-12-01", machine="m")))    # the run's own
    record = json.loads(open(rs.publish(str(tmp_path / "results"), str(tmp_path / "records"))[0]).read())
    assert (record["commit"], record["date"]) == ("abc1234", "2026-12-01")


def test_the_sand_of_another_friction_keeps_the_calibrated_stiffness(tmp_path):
    cal = tmp_path / "sand.json"
    cal.write_text(json.dumps({"micro": {"kn_N_per_m": 2.0e7, "ks_ratio": 0.5, "friction_deg": 14.6}}))
    assert rs.micro_args(str(cal), 26.565) == "--kn 20000000.0 --ks-ratio 0.5 --friction-deg 26.565"


def test_a_bad_setting_of_a_material_is_refused_before_any_job(cases):
    screen = load_screen(SCREEN, cases)
    screen["materials"]["in_place_expansion"]["settings"] = ["calibration.sample_preparation=loose"]
    with pytest.raises(ConfigError, match="materials in_place_expansion"):
        check_level_configs(screen, None, "quick")


def test_the_sand_calibrations_are_recorded_iteration_by_iteration(tmp_path, monkeypatch):
    from analysis import doc_tables

    def calibration(kn, E, af):
        return {"sample": {"preparation": "as_the_ground", "grown_to_area_fraction": 0.818}, "targets": {},
                "converged": True, "chosen_iteration": 2, "micro": {"kn_N_per_m": kn},
                "iterations": [{"micro": {"kn_N_per_m": 1e7, "ks_ratio": 0.5, "friction_deg": 14.6},
                                "macro": {"youngs_modulus_MPa": 0.87, "poisson_ratio": 0.39, "friction_angle_deg": 20.1},
                                "tests": {"5.0": {"consolidated": {"area_fraction": af, "coordination": 3.16}},
                                          "20.0": {"consolidated": {"area_fraction": 0.8, "coordination": 3.3}}},
                                "within_tolerance": False},
                               {"micro": {"kn_N_per_m": kn, "ks_ratio": 0.5, "friction_deg": 14.6},
                                "macro": {"youngs_modulus_MPa": E, "poisson_ratio": 0.3, "friction_angle_deg": 21.0},
                                "tests": {"5.0": {"consolidated": {"area_fraction": af, "coordination": 3.1}}},
                                "within_tolerance": True}]}
    for path, kn in ((tmp_path / "results" / "screen" / "quick" / "materials" / "as_expansion" / "sand.json", 1.2e8),
                     (tmp_path / "results" / "quick" / "materials" / "sand.json", 1.9e7)):
        path.parent.mkdir(parents=True)
        path.write_text(json.dumps(calibration(kn, 10.1, 0.789)))
    records = tmp_path / "repo" / "docs" / "data" / "regime_screen_materials"
    written = rs.publish_materials(str(tmp_path / "results" / "screen"), str(records), {"commit": "c", "date": "d",
                                                                                          "machine": "m"})
    assert sorted(os.path.basename(p) for p in written) == ["as_expansion.json", "calibrated.json"]
    assert rs.publish_materials(str(tmp_path / "results" / "screen"), str(records),
                                {"commit": "c", "date": "d", "machine": "m"}) == []        # unchanged: left alone
    # the calibration's fingerprint, written beside it by the workflow, joins its record; the same
    # calibration recorded before keeps the provenance it was made with
    (tmp_path / "results" / "screen" / "quick" / "materials" / "as_expansion" / "fingerprint.txt").write_text("f00\n")
    written = rs.publish_materials(str(tmp_path / "results" / "screen"), str(records),
                                   {"commit": "later", "date": "d2", "machine": "m"})
    record = json.loads((records / "quick" / "as_expansion.json").read_text())
    assert [os.path.basename(p) for p in written] == ["as_expansion.json"]
    assert record["fingerprint"] == "f00" and (record["commit"], record["date"]) == ("c", "d")
    monkeypatch.setattr(doc_tables, "REPO", str(tmp_path / "repo"))
    md = doc_tables.screen_materials_table("quick")
    first = next(x for x in md.splitlines() if x.startswith("| as_expansion |") and "| 1 |" in x)
    assert "| 0.87 | 0.39 | 20.1 | 0.789 | 3.16 | no |" in first          # the lowest confinement's state
    assert any("2 (chosen)" in x and "1.2e+08" in x for x in md.splitlines())
