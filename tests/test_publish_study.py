"""A study's committed summary (analysis/publish_study.py) and the page table made from it."""
import json
import os

import pandas as pd
import pytest

from analysis import doc_tables
from analysis.publish_study import publish


# each case's settlement is the control's times this (D 30 % below A), each seed's the first's plus this
FACTOR, SEED_STEP = {"A": 1.0, "D": 0.7}, 0.1


def _study(tmp_path, cases=("A", "D"), seeds=(1,), cycles=3, missing=None):
    study = tmp_path / "results" / "paper_regime" / "quick"
    (study / "config").mkdir(parents=True)
    cfg = {"model_variant": "paper_regime", "scale": "quick", "seeds": list(seeds),
           "cases": {c: {"column_radius_mm": None if c == "A" else 12.5} for c in cases}}
    (study / "config" / "dem.json").write_text(json.dumps(cfg))
    pd.DataFrame({"case": list(cases), "n_dem": [1.1, 2.2][:len(cases)], "n_paper": [float("nan"), 9.2][:len(cases)],
                  "n_dem_over_control": [1.0, 2.0][:len(cases)]}).to_csv(study / "table2.csv", index=False)
    pd.DataFrame({"case": list(cases), "r_mm": [float("nan"), 12.5][:len(cases)], "l_mm": [float("nan"), 250][:len(cases)],
                  "w_dem_mm": [2.0, 1.5][:len(cases)], "reduction_vs_A_pct": [float("nan"), 25.0][:len(cases)],
                  "w_theory_mm": [float("nan"), 1.4][:len(cases)], "w_dem_paper_mm": [float("nan"), 9.29][:len(cases)]}
                 ).to_csv(study / "table3.csv", index=False)
    (study / "steps_per_cycle.json").write_text(json.dumps({"cycle_model_time_s": 0.27}))
    for c in cases:
        for s in seeds:
            if (c, s) == missing:
                continue
            run = study / "dem" / c / ("seed%d" % s)
            run.mkdir(parents=True)
            (run / "run.json").write_text(json.dumps({"cycles": cycles, "complete": True}))
            f, d = FACTOR[c], SEED_STEP * (s - 1)
            pd.DataFrame({"cycle": range(1, cycles + 1),
                          "settlement_peak_mm": [f * (w + d) for w in [1.0, 1.5, 1.75][:cycles]],
                          "settlement_residual_mm": [f * (w + d) for w in [0.8, 1.3, 1.55][:cycles]],
                          "stress_ratio": [f * 3 * n for n in [2.0, 2.1, 2.2][:cycles]],
                          **{k: 0.0 for k in ("plate_force_N", "pile_stress_kPa", "soil_stress_kPa",
                                              "encasement_load_share", "broken_bonds", "elapsed_s")}}
                         ).to_csv(run / "history.csv", index=False)
            summary = study / "analysis" / c / ("seed%d" % s)
            summary.mkdir(parents=True)
            column = c != "A"
            (summary / "summary.json").write_text(json.dumps(
                {"case": c, "seed": s, "r_mm": 12.5 if column else None, "l_mm": 250 if column else None,
                 "w_dem_mm": f * (1.75 + d), "n_limit": 2.2, "cycle_model_time_s": 0.27, "re_mm": 13.0 + d if column else None,
                 "max_bulge_mm": 0.4 + d if column else None, "max_bulge_depth_mm": 60.0 if column else None}))
            if column:
                pd.DataFrame({"depth_mm": [5.0, 15.0], "left_mm": [0.1, 0.05], "right_mm": [0.2, 0.05],
                              "widening_mm": [0.3 + d, 0.1], "n": [10, 9], "cycle": [cycles, cycles]}
                             ).to_csv(summary / "bulge.csv", index=False)
    pd.DataFrame({"case": list(cases), "w_mm": [0.1, 0.08][:len(cases)]}).to_csv(study / "elastic_twin.csv", index=False)
    (study / "packing").mkdir()
    for s in seeds:
        (study / "packing" / ("seed%d.txt.json" % s)).write_text(json.dumps(
            {"deposit": "frictional", "particles": 3939, "area_fraction": 0.80 + 0.01 * s, "mean_coordination": 3.4}))
    (study / "materials").mkdir()
    (study / "materials" / "sand.json").write_text(json.dumps(
        {"sample": {"preparation": "frictionless"}, "targets": {"youngs_modulus_MPa": 10.0, "poisson_ratio": 0.3,
                                                                "friction_angle_deg": 30.0},
         "converged": True, "chosen_iteration": 1, "micro": {},
         "iterations": [{"micro": {}, "macro": {"youngs_modulus_MPa": 10.2, "poisson_ratio": 0.315, "friction_angle_deg": 29.6},
                         "tests": {"5.0": {"consolidated": {"area_fraction": 0.83, "coordination": 3.92}}}}]}))
    return study


def test_a_finished_study_is_recorded_with_its_cycles_and_provenance(tmp_path):
    out = publish(str(_study(tmp_path)), str(tmp_path / "records"))
    assert out.endswith(os.path.join("paper_regime", "quick"))
    cycles = pd.read_csv(os.path.join(out, "cycles.csv"))
    assert len(cycles) == 6 and list(cycles[cycles["case"] == "D"]["settlement_peak_mm"]) == [0.7, 1.05, 1.225]
    summaries = pd.read_csv(os.path.join(out, "summaries.csv")).set_index("case")
    assert summaries.loc["D", "max_bulge_mm"] == 0.4 and summaries.loc["D", "max_bulge_depth_mm"] == 60.0
    bulges = pd.read_csv(os.path.join(out, "bulges.csv"))
    assert list(bulges.columns[:2]) == ["case", "seed"] and list(bulges["case"]) == ["D", "D"]
    assert list(bulges["widening_mm"]) == [0.3, 0.1]
    meta = json.load(open(os.path.join(out, "provenance.json")))
    assert meta["variant"] == "paper_regime" and meta["cycle_model_time_s"] == 0.27
    search = json.load(open(os.path.join(out, "step_search.json")))
    assert search["search"] == {"cycle_model_time_s": 0.27} and search["used_by_the_runs"] is False
    assert meta["command"] == "make study VARIANT=paper_regime" and meta["commit"] and meta["date"]


def test_an_unfinished_study_is_refused_naming_the_missing_run(tmp_path):
    with pytest.raises(SystemExit, match="case D, seed 1"):
        publish(str(_study(tmp_path, missing=("D", 1))), str(tmp_path / "records"))
    assert not (tmp_path / "records").exists()          # nothing half-written


def test_a_config_that_no_longer_names_every_seed_run_is_refused(tmp_path):
    # a workflow started with other config files rewrites config/dem.json (here: seeds 1 and 2 run,
    # the config says seed 1): the record would lose seed 2 without a word
    study = _study(tmp_path, seeds=(1, 2))
    cfg = json.loads((study / "config" / "dem.json").read_text())
    (study / "config" / "dem.json").write_text(json.dumps(dict(cfg, seeds=[1])))
    with pytest.raises(SystemExit, match=r"seeds \[2\] that its config \(seeds \[1\]\)"):
        publish(str(study), str(tmp_path / "records"))
    assert not (tmp_path / "records").exists()


def test_the_page_table_of_a_study_is_made_from_its_record(tmp_path, monkeypatch):
    records = tmp_path / "repo" / "docs" / "data" / "study"
    publish(str(_study(tmp_path)), str(records))
    monkeypatch.setattr(doc_tables, "REPO", str(tmp_path / "repo"))
    md = doc_tables.study_table("paper_regime", "quick")
    row = next(x for x in md.splitlines() if x.startswith("| D |"))
    assert "| 1.5 |" in row and "| 25 |" in row and "| 9.29 | 9.2 |" in row
    assert "make study VARIANT=paper_regime" in md


def test_the_course_over_the_deposits_gives_mean_range_and_the_checks(tmp_path):
    from analysis import deposit_course
    out = publish(str(_study(tmp_path, seeds=(1, 2))), str(tmp_path / "records"), command="make study X")
    table = deposit_course.case_table(out)
    d = [x.strip() for x in next(r for r in table.splitlines() if r.startswith("| D |")).split("|")[1:-1]]
    # w at cycle 3: 0.7 x 1.75 and 0.7 x 1.85, their mean and range; over the twin's 0.08 mm
    assert d[1] == "1.26 (1.225–1.295)" and d[2] == "15.8 (15.3–16.2)"
    assert d[3] == d[4] == "30"              # D 30 % less than A in each deposit and cycle
    assert d[7] == "0.7"                       # n over the control's reading in the same deposit
    assert d[9:12] == ["0.45 (0.4–0.5)", "60", "0.55 (0.5–0.6)"]
    checks = {what.split(" (")[0]: (fig, ok) for what, fig, ok in deposit_course.checks(out)}
    assert checks["A after cycle 3 over its elastic twin"] == ("18", True)         # (1.75 + 1.85) / 2 / 0.1
    assert checks["D less than A after cycle 3, mean over the deposits"] == ("30 %", True)
    grows = checks["D's reduction against A grows from cycle 1 to 3, in every deposit"]
    assert grows == ("30 → 30 %; 30 → 30 % (0 of 2)", False)                        # 30 % throughout: it does not
    assert checks["settlement after cycle 3: E > F > D"] == ("the study lacks E, F", None)
    # the control's added settlement: first peak 1.05, then 0.5, then 0.25 mm: falling
    assert checks["A's settlement added per cycle: first peak; cycles 2-2; 3-3"] == ("1.05; 0.5; 0.25", True)
    assert "make study X" in deposit_course.provenance_note(out)
    states = deposit_course.states_table(out).splitlines()
    assert "| frictionless, at 5 kPa | 0.83 | 3.92 | 10.2 | 0.315 | 29.6 |" in states[2]
    assert states[3] == "| the ground (2 deposits, as deposited) | frictional | 0.815 (0.81–0.82) | 3.4 | – | – | – |"
    page = doc_tables.deposit_course_tables(out)            # the page's block: all four tables
    assert all(x in page for x in ("The samples and the ground", "Checks:", "The cases:", "each cycle adds"))


def test_the_pages_figures_are_made_from_a_record_and_a_build_dump(tmp_path):
    from analysis import doc_figures
    out = publish(str(_study(tmp_path, seeds=(1, 2))), str(tmp_path / "records"))
    png = doc_figures.course_figure(out, str(tmp_path / "course.png"))
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    assert doc_figures.main(["bulge", out, "--out", str(tmp_path / "bulge.png")]) == 0
    with pytest.raises(SystemExit, match="no profile of case B"):        # a case the record has no profile of
        doc_figures.main(["bulge", out, "--case", "B", "--out", str(tmp_path / "b.png")])
    # the map of the grounds from screen records: the control's peak over its twin per level and deposit
    records = tmp_path / "screen"
    for level, af, w in (("dense", 0.82, 0.12), ("loose", 0.80, 2.5)):
        (records / level).mkdir(parents=True)
        (records / level / "A_seed1_single.json").write_text(json.dumps(
            {"level": level, "seed": 1, "area_fraction": af, "w_peak_mm": w, "w_twin_mm": 0.1}))
    assert doc_figures.main(["ground-map", str(records), "--out", str(tmp_path / "map.png")]) == 0
    assert (tmp_path / "map.png").stat().st_size > 1000
    state = tmp_path / "state"
    state.mkdir()
    (state / "state.json").write_text(json.dumps(
        {"case": "D", "scale": "smoke", "seed": 1, "height_mm": 330.0, "cushion_thickness_mm": 30.0, "width_mm": 600.0,
         "column_radius_mm": 12.5, "column_length_mm": 250.0, "column_x_mm": [300.0], "plate_width_mm": 290.0,
         "plate_x_mm": 300.0, "surface_mm": 326.0}))
    pd.DataFrame({"material": ["sand", "sand", "aggregate"], "x_mm": [100.0, 300.0, 300.0], "y_mm": [320.0, 100.0, 200.0],
                  "r_mm": [4.0, 4.0, 4.0]}).to_csv(state / "state_discs.csv", index=False)
    with pytest.raises(SystemExit):                                     # a missing dump is refused by name
        doc_figures.main(["model", str(tmp_path / "nowhere"), "--out", str(tmp_path / "m.png")])
    assert doc_figures.main(["model", str(state), "--out", str(tmp_path / "m.png")]) == 0
    assert (tmp_path / "m.png").stat().st_size > 1000


def test_the_readme_status_is_made_from_the_records(tmp_path, monkeypatch):
    # the README's sentences (analysis/readme_status.py) take every number from a record: here a
    # variant's record as publish writes it, the same as the default's with its theory's error,
    # the screen's control against its twin and the sand tested in the variant's ground
    import shutil
    from analysis import readme_status as rs
    data = tmp_path / "data"
    variant = publish(str(_study(tmp_path, seeds=(1, 2))), str(data / "study"))
    default = data / "study" / "dense_elastic" / "quick"
    shutil.copytree(variant, default)
    t3 = pd.read_csv(default / "table3.csv")
    t3["err_pct"] = [float("nan"), -7.5]
    t3.to_csv(default / "table3.csv", index=False)
    for seed, w in ((1, 0.12), (2, 0.14)):
        path = data / "regime_screen" / "quick" / "reference" / ("A_seed%d_single.json" % seed)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"w_peak_mm": w, "w_twin_mm": 0.1}))
    (data / "regime_screen_materials" / "quick").mkdir(parents=True)
    (data / "regime_screen_materials" / "quick" / "in_place_frictional.json").write_text(json.dumps(
        {"chosen_iteration": 1, "iterations": [{"macro": {"youngs_modulus_MPa": 3.11}}]}))
    monkeypatch.setattr(rs, "DATA", str(data))
    text = rs.readme_status("quick")
    lines = text.splitlines()
    assert len(lines) == 8 and all(line.startswith("- ") for line in lines)
    assert "settles 1.3 times the elastic twin of the same box (2 deposits" in lines[0]    # (1.2 + 1.4) / 2
    assert "settles 25 % less than the control" in lines[1]                               # table3: D 25 %
    assert "ratio n is 2.2," in lines[2]                                                  # table2: D 2.2
    assert "settlements are 116 times" in lines[3]                                        # 9.29 / 0.08 mm
    assert "within 7.5 % of" in lines[4]
    # the variant's control after its last cycle (1.75 + 0.05 mm on average) over its twin's 0.1 mm;
    # D 30 % less than A in each deposit (FACTOR 0.7); E_s in place against the calibration's 10.2 MPa
    assert "settles 18 times its twin after 3 cycles, in the mean over 2 deposits" in lines[5]
    assert "settle 30 % less than the control in the mean over 2 deposits" in lines[6]
    assert "E_s 3.1 MPa in place, against the 10.2 MPa" in lines[7]
    # a missing record is named, not passed over
    shutil.rmtree(default)
    with pytest.raises(KeyError, match="dense_elastic"):
        rs.readme_status("quick")
