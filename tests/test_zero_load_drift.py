"""The zero-load drift table (validation.zero_load_drift) on holds of known drift."""
import json

import numpy as np
import pandas as pd
import pytest

from validation.zero_load_drift import drift_table, window_drifts


def _hold(path, case, rate_mm_per_step, force=0.0, every=500, steps=6000):
    path.mkdir()
    s = np.arange(every, steps + 1, every)
    pd.DataFrame({"hold_steps": s, "hold_time_s": s * 1e-5, "plate_force_N": force,
                  "settlement_mm": rate_mm_per_step * s, "unbalanced_force": 1e-5}).to_csv(path / "creep.csv", index=False)
    (path / "creep.json").write_text(json.dumps({"case": case, "dt_s": 1e-5, "held_force_N": force,
                                                 "settlement_rise_mm": 0.0, "complete": True}))
    return str(path)


def test_window_drifts_are_the_settlement_per_window():
    d = window_drifts([500, 1000, 1500, 2000], [0.1, 0.3, 0.35, 0.4], 1000)
    assert d == pytest.approx([0.3, 0.1])
    with pytest.raises(ValueError, match="no row at 1000"):
        window_drifts([700, 1400], [0.1, 0.2], 1000)


def test_the_table_gives_each_drift_over_the_control(tmp_path):
    runs = [_hold(tmp_path / "A", "A", 1e-7), _hold(tmp_path / "D", "D", 3e-7)]
    t = drift_table(runs, 1000, peak_mm=0.1).set_index("case")
    assert t.loc["D", "windows"] == 6
    assert t.loc["D", "whole_hold_mm"] == pytest.approx(6000 * 3e-7)
    assert t.loc["D", "whole_hold_over_control"] == pytest.approx(3.0)
    assert t.loc["A", "whole_hold_over_peak"] == pytest.approx(6000 * 1e-7 / 0.1)


def test_a_loaded_hold_is_refused(tmp_path):
    with pytest.raises(ValueError, match="not a zero-load hold"):
        drift_table([_hold(tmp_path / "A", "A", 1e-7, force=1500.0)], 1000)


def test_an_unfinished_hold_is_refused(tmp_path):
    from analysis.dem_io import IncompleteRun
    run = _hold(tmp_path / "A", "A", 1e-7)
    (tmp_path / "A" / "creep.json").unlink()
    with pytest.raises(IncompleteRun, match="no creep.json"):
        drift_table([run], 1000)
