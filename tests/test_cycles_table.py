"""validation/cycles_table.py on synthetic runs with known stresses: n at the peak and on unloading, over the control's."""
import json

import numpy as np
import pandas as pd
import pytest

from validation import cycles_table as ct
from gesc.dem_files import HISTORY_COLUMNS


def fake_run(path, case, peaks, pile, soil, pile_unloaded, soil_unloaded, share=0.1, model_time=0.0675, seed=1):
    """A finished run whose head stresses at each peak and at each cycle's end are given."""
    path.mkdir()
    rows = []
    for k, w in enumerate(peaks):
        row = {c: 0.0 for c in HISTORY_COLUMNS}
        row.update(cycle=k + 1, settlement_peak_mm=w, pile_stress_kPa=pile[k], soil_stress_kPa=soil[k],
                   stress_ratio=pile[k] / soil[k], pile_stress_unloaded_kPa=pile_unloaded[k],
                   soil_stress_unloaded_kPa=soil_unloaded[k], encasement_load_share=share)
        rows.append(row)
    pd.DataFrame(rows).to_csv(path / "history.csv", index=False)
    (path / "run.json").write_text(json.dumps({"complete": True, "case": case, "cycles": len(peaks),
                                               "cycle_model_time_s": model_time, "scale": "paper", "seed": seed,
                                               "columns": 0 if case == "A" else 3}))
    return str(path)


def test_unloading_n_and_the_ratio_to_the_control(tmp_path):
    a = fake_run(tmp_path / "a", "A", [0.20, 0.25], [6.0, 6.0], [5.0, 5.0], [1.0, 2.0], [1.0, 1.5], share=0.0)
    d = fake_run(tmp_path / "d", "D", [0.15, 0.19], [9.0, 8.0], [5.0, 5.0], [1.0, 2.0], [1.0, 1.0])
    table = ct.cycles_table(a, [("D", d)]).set_index("case")
    # D's unloading: (9 - 1)/(5 - 1) = 2 in cycle 1, (8 - 2)/(5 - 1) = 1.5 in cycle 2;
    # the control's: (6 - 1)/(5 - 1) = 1.25, then (6 - 2)/(5 - 1.5) = 8/7
    assert table.loc["D", "n_unloading_first"] == pytest.approx(2.0)
    assert table.loc["D", "n_unloading_last"] == pytest.approx(1.5)
    assert table.loc["A", "n_unloading_last"] == pytest.approx(8 / 7)
    assert table.loc["D", "over_control_unloading_first"] == pytest.approx(2.0 / 1.25)
    assert table.loc["D", "over_control_peak_last"] == pytest.approx((8 / 5) / (6 / 5))
    assert table.loc["D", "against_control_pct"] == pytest.approx(100 * (0.19 / 0.25 - 1))
    assert np.isnan(table.loc["A", "against_control_pct"]) and np.isnan(table.loc["A", "membrane_share_last"])
    by = ct.by_cycle(pd.read_csv(tmp_path / "a" / "history.csv"), pd.read_csv(tmp_path / "d" / "history.csv"))
    assert list(by["n_unloading"]) == pytest.approx([2.0, 1.5])


def test_runs_at_other_rates_or_cycle_counts_are_refused(tmp_path, capsys):
    a = fake_run(tmp_path / "a", "A", [0.2, 0.25], [6, 6], [5, 5], [1, 1], [1, 1])
    slow = fake_run(tmp_path / "slow", "D", [0.1, 0.12], [9, 9], [5, 5], [1, 1], [1, 1], model_time=0.135)
    short = fake_run(tmp_path / "short", "D", [0.1], [9], [5], [1], [1])
    assert ct.main(["--control", a, "--run", "D", slow]) == 2
    assert "model time per cycle" in capsys.readouterr().err
    assert ct.main(["--control", a, "--run", "D", short]) == 2
    assert "1 cycles, the control 2" in capsys.readouterr().err
    assert ct.main(["--control", a, "--run", "D", short, "--by-cycle", "E"]) == 2
    assert "no --run E" in capsys.readouterr().err


def test_runs_of_another_deposit_case_or_loading_are_refused(tmp_path, capsys):
    a = fake_run(tmp_path / "a", "A", [0.2], [6], [5], [1], [1])
    other_seed = fake_run(tmp_path / "s2", "D", [0.1], [9], [5], [1], [1], seed=2)
    d = fake_run(tmp_path / "d", "D", [0.1], [9], [5], [1], [1])
    staged = fake_run(tmp_path / "staged", "D", [0.1], [9], [5], [1], [1], model_time=None)
    assert ct.main(["--control", a, "--run", "D", other_seed]) == 2
    assert "seed 2, the control's 1" in capsys.readouterr().err
    assert ct.main(["--control", a, "--run", "E", d]) == 2
    assert "its run.json is of case D" in capsys.readouterr().err
    assert ct.main(["--control", d, "--run", "D", d]) == 2
    assert "the control is the pure-sand case" in capsys.readouterr().err
    assert ct.main(["--control", a, "--run", "D", staged]) == 2
    assert "no model time per cycle" in capsys.readouterr().err
    assert ct.main(["--control", a, "--run", "D", d]) == 0
