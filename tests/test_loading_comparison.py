"""validation/loading_comparison.py on synthetic runs: peaks, accumulation, costs, refusals."""
import json

import pandas as pd
import pytest

from validation import loading_comparison as lc
from gesc.dem_files import HISTORY_COLUMNS, STAGE_COLUMNS


def fake_run(path, peaks, protocol="continuous", steps=1000, stages=None):
    path.mkdir()
    rows = [{c: 0.0 for c in HISTORY_COLUMNS} for _ in peaks]
    for k, (r, w) in enumerate(zip(rows, peaks, strict=True), start=1):
        r.update(cycle=k, settlement_peak_mm=w, settlement_residual_mm=w - 0.5)
    pd.DataFrame(rows, columns=HISTORY_COLUMNS).to_csv(path / "history.csv", index=False)
    run = {"complete": True, "cycles": len(peaks), "steps_per_cycle": steps, "loading_protocol": protocol}
    (path / "run.json").write_text(json.dumps(run))
    if stages is not None:
        pd.DataFrame([dict({c: 0 for c in STAGE_COLUMNS}, cycle=c, level=j, level_steps=s, at_rest=r)
                      for c, j, s, r in stages], columns=STAGE_COLUMNS).to_csv(path / "stages.csv", index=False)
    return str(path)


def test_accumulation_and_changes_against_the_run_before(tmp_path):
    a = fake_run(tmp_path / "a", [2.0, 2.2, 2.3])
    b = fake_run(tmp_path / "b", [2.0, 2.3, 2.5, 9.9], protocol="staged",
                 stages=[(1, 1, 500, 1), (1, 2, 700, 0), (2, 1, 300, 1), (2, 2, 300, 1), (3, 1, 100, 1),
                         (3, 2, 100, 1), (4, 1, 100, 0), (4, 2, 100, 0)])
    rows = lc.compare([a, b], ["a", "b"], from_cycle=1, cycles=3)
    assert rows[0]["accumulated_mm"] == pytest.approx(0.3)
    assert rows[1]["accumulated_mm"] == pytest.approx(0.5)
    assert rows[1]["accumulated_change_pct"] == pytest.approx(100 * 0.2 / 0.3)
    assert rows[1]["first_peak_change_pct"] == pytest.approx(0.0)
    assert rows[1]["last_peak_mm"] == 2.5                    # cycle 4 is not compared
    assert rows[1]["first_cycle_steps"] == 1200 and rows[1]["mean_steps_per_cycle"] == pytest.approx((1200 + 600 + 200) / 3)
    assert rows[1]["levels_not_at_rest"] == 1                # cycle 4's two are not counted
    assert rows[0]["levels_not_at_rest"] is None and rows[0]["mean_steps_per_cycle"] == 1000
    assert lc.accumulated_settlement([1.0, 1.5, 1.7], 2) == pytest.approx(0.2)     # gesc.convergence's
    assert lc.change_pct(1.0, 0.0) is None


def test_runs_of_one_cycle_compare_the_first_loading_only(tmp_path, capsys):
    a = fake_run(tmp_path / "a", [2.0])
    b = fake_run(tmp_path / "b", [2.1, 2.6])
    rows = lc.compare([a, b], ["a", "b"], from_cycle=1, cycles=1)
    assert rows[0]["accumulated_mm"] is None and rows[1]["accumulated_mm"] is None
    assert rows[1]["accumulated_change_pct"] is None
    assert rows[1]["first_peak_change_pct"] == pytest.approx(5.0)
    assert lc.main([a, b, "--cycles", "1"]) == 0
    assert "nothing accumulated" in capsys.readouterr().out


def test_the_first_loading_is_compared_at_the_force_levels_all_staged_runs_share(tmp_path, capsys):
    def staged_run(name, forces, settlements):
        d = fake_run(tmp_path / name, [max(settlements)], protocol="staged",
                     stages=[(1, j, 100, 1) for j in range(1, len(forces) + 1)])
        st = pd.read_csv(tmp_path / name / "stages.csv")
        st["plate_force_N"], st["settlement_mm"] = forces, settlements
        st.to_csv(tmp_path / name / "stages.csv", index=False)
        return d
    # m = 1 and m = 2: (rise, then the fall); they share the peak only, and the 2nd level of m = 2
    # is not the peak
    a = staged_run("a", [1500.0, 0.0], [2.0, 1.5])
    b = staged_run("b", [1060.66, 1500.0, 1060.66, 0.0], [1.4, 1.9, 1.8, 1.4])
    c = fake_run(tmp_path / "c", [2.2])                    # continuous: no levels, left out
    forces, curves = lc.first_loading([a, b, c], ["a", "b", "c"])
    assert forces == [1500.0] and curves == {"a": [2.0], "b": [1.9]}
    forces, curves = lc.first_loading([b, b], ["b1", "b2"])
    assert forces == pytest.approx([1060.66, 1500.0]) and curves["b1"] == [1.4, 1.9]   # the fall is not read
    assert lc.main([a, b, c, "--cycles", "1", "--first-loading"]) == 0
    assert "1500 N:" in capsys.readouterr().out


def test_runs_of_other_lengths_and_unfinished_runs_are_refused(tmp_path):
    a = fake_run(tmp_path / "a", [2.0, 2.2, 2.3])
    b = fake_run(tmp_path / "b", [2.0, 2.3])
    with pytest.raises(ValueError, match="same length"):
        lc.compare([a, b], ["a", "b"], 1)
    with pytest.raises(ValueError, match="fewer than --cycles"):
        lc.compare([a, b], ["a", "b"], 1, cycles=3)
    with pytest.raises(ValueError, match="from_cycle"):
        lc.compare([a], ["a"], 3)
    (tmp_path / "a" / "run.json").unlink()
    assert lc.main([a, "--labels", "a"]) == 2
    c = fake_run(tmp_path / "c", [2.0, 2.2], protocol="staged")     # staged without its stages.csv
    assert lc.main([c]) == 2
    with pytest.raises(lc.IncompleteRun, match="without stages.csv"):
        lc.first_loading([c], ["c"])                                # refused, not left out
    d = fake_run(tmp_path / "d", [2.0, 2.2], protocol="staged", stages=[(1, 1, 100, 1), (2, 1, 100, 1)])
    pd.read_csv(tmp_path / "d" / "stages.csv").drop(columns=["level_steps"]).to_csv(
        tmp_path / "d" / "stages.csv", index=False)
    with pytest.raises(lc.IncompleteRun, match="lacks columns"):
        lc.compare([d], ["d"], 1)


def test_the_command_line_writes_the_table(tmp_path, capsys):
    a = fake_run(tmp_path / "a", [2.0, 2.2, 2.3])
    b = fake_run(tmp_path / "b", [2.1, 2.4, 2.6])
    out = tmp_path / "t.csv"
    assert lc.main([a, b, "--labels", "coarse", "fine", "--csv", str(out)]) == 0
    text = capsys.readouterr().out
    assert "coarse [continuous]" in text and "(+66.7 %)" in text     # 0.5 against 0.3 mm
    table = pd.read_csv(out)
    assert list(table["label"]) == ["coarse", "fine"]
