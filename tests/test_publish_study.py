"""A study's committed summary (analysis/publish_study.py) and the page table made from it."""
import json
import os

import pandas as pd
import pytest

from analysis import doc_tables
from analysis.publish_study import publish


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
            pd.DataFrame({"cycle": range(1, cycles + 1), "settlement_peak_mm": [1.0, 1.5, 2.0][:cycles],
                          "settlement_residual_mm": [0.8, 1.3, 1.8][:cycles], "stress_ratio": [2.0, 2.1, 2.2][:cycles],
                          **{k: 0.0 for k in ("plate_force_N", "pile_stress_kPa", "soil_stress_kPa",
                                              "encasement_load_share", "broken_bonds", "elapsed_s")}}
                         ).to_csv(run / "history.csv", index=False)
    return study


def test_a_finished_study_is_recorded_with_its_cycles_and_provenance(tmp_path):
    out = publish(str(_study(tmp_path)), str(tmp_path / "records"))
    assert out.endswith(os.path.join("paper_regime", "quick"))
    cycles = pd.read_csv(os.path.join(out, "cycles.csv"))
    assert len(cycles) == 6 and list(cycles[cycles["case"] == "D"]["settlement_peak_mm"]) == [1.0, 1.5, 2.0]
    meta = json.load(open(os.path.join(out, "provenance.json")))
    assert meta["variant"] == "paper_regime" and meta["cycle_model_time_s"] == 0.27
    assert meta["command"] == "make study VARIANT=paper_regime" and meta["commit"] and meta["date"]


def test_an_unfinished_study_is_refused_naming_the_missing_run(tmp_path):
    with pytest.raises(SystemExit, match="case D, seed 1"):
        publish(str(_study(tmp_path, missing=("D", 1))), str(tmp_path / "records"))
    assert not (tmp_path / "records").exists()          # nothing half-written


def test_the_page_table_of_a_study_is_made_from_its_record(tmp_path, monkeypatch):
    records = tmp_path / "repo" / "docs" / "data" / "study"
    publish(str(_study(tmp_path)), str(records))
    monkeypatch.setattr(doc_tables, "REPO", str(tmp_path / "repo"))
    md = doc_tables.study_table("paper_regime", "quick")
    row = next(x for x in md.splitlines() if x.startswith("| D |"))
    assert "| 1.5 |" in row and "| 25 |" in row and "| 9.29 | 9.2 |" in row
    assert "make study VARIANT=paper_regime" in md
