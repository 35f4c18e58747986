"""Staged cycles at the smoke scale through the real `yade`: the levels, their rest and the resume."""
import json
import os

import pytest

from tests.conftest import read_csv, script, yade

# every test here runs YADE (make test-fast leaves them out)
pytestmark = pytest.mark.dem


# ----------------------------------------------------------------------------- staged cycles
STAGES = ["cycle", "level", "phase", "plate_force_N", "settlement_mm", "level_steps", "cycle_steps", "at_rest",
          "unbalanced_force", "rest_tolerance_mm"]


def staged(**settings):
    """--set arguments for staged cycles with these dem.staged_loading settings (the command line's
    own override, validated like the file)."""
    args = ["--set", "dem.loading_protocol=staged"]
    for key, value in settings.items():
        args += ["--set", "dem.staged_loading.%s=%r" % (key, value)]
    return args


# few, short levels: the tests check the protocol, not the physics
RAMP, WINDOW, MAX_HELD = 200, 200, 600


@pytest.fixture(scope="module")
def staged_run(built_D, nominal_config, tmp_path_factory):
    args = ["--config", nominal_config] + staged(levels_per_half_cycle=2, ramp_steps=RAMP, window_steps=WINDOW,
                                                 rest_settlement_mm=1.0, max_unbalanced_force=1.0,
                                                 max_steps_per_level=MAX_HELD)
    out = str(tmp_path_factory.mktemp("staged"))
    res = yade(script("load"), *args, "--scale", "smoke", "--case", "D", "--from-built", built_D, "--out", out,
               "--cycles", "2")
    assert res.returncode == 0, res.stderr[-4000:]
    return args, out


def test_staged_cycles_go_through_the_levels_and_record_each(staged_run):
    _, out = staged_run
    stages = read_csv(os.path.join(out, "stages.csv"))
    with open(os.path.join(out, "stages.csv")) as fh:
        assert fh.readline().strip().split(",") == STAGES
    assert [(int(r["cycle"]), int(r["level"])) for r in stages] == [(k, j) for k in (1, 2) for j in (1, 2, 3, 4)]
    peak = 1500.0
    expected = [peak * 2 ** -0.5, peak, peak * 2 ** -0.5, 0.0]     # F_peak sin(pi j / 4)
    for r in stages:
        assert float(r["plate_force_N"]) == pytest.approx(expected[int(r["level"]) - 1], rel=1e-8, abs=1e-9)
        held = int(r["level_steps"]) - RAMP
        assert held % WINDOW == 0 and WINDOW <= held <= MAX_HELD
        if r["at_rest"] == "0":          # only the limit ends a level that is not at rest
            assert held == MAX_HELD
    assert any(r["at_rest"] == "1" for r in stages), "the rest criterion never ended a level"
    hist = read_csv(os.path.join(out, "history.csv"))
    for k, h in enumerate(hist, start=1):
        rows = [r for r in stages if int(r["cycle"]) == k]
        # history.csv reads the peak at rest at the peak level, the residual at the zero level
        assert h["settlement_peak_mm"] == rows[1]["settlement_mm"]
        assert h["settlement_residual_mm"] == rows[-1]["settlement_mm"]
        assert float(h["plate_force_N"]) == pytest.approx(peak)
        assert int(rows[-1]["cycle_steps"]) == sum(int(r["level_steps"]) for r in rows)
    run_ = json.load(open(os.path.join(out, "run.json")))
    assert run_["loading_protocol"] == "staged"
    assert run_["loading_steps"] == sum(int(r["level_steps"]) for r in stages)
    assert run_["staged_loading"]["levels_not_at_rest"] == sum(r["at_rest"] == "0" for r in stages)
    fine = read_csv(os.path.join(out, "fine.csv"))       # the staged cycle's fine record: its levels
    assert [r["settlement_mm"] for r in fine] == [r["settlement_mm"] for r in stages if r["cycle"] == "1"]


def test_a_level_that_does_not_come_to_rest_ends_at_the_limit_and_is_counted(built_D, nominal_config, tmp_path):
    args = staged(levels_per_half_cycle=1, ramp_steps=RAMP, window_steps=WINDOW, rest_settlement_mm=1e-9,
                  max_unbalanced_force=1e-9, max_steps_per_level=2 * WINDOW)
    out = str(tmp_path / "run")
    res = yade(script("load"), "--config", nominal_config, *args, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "1")
    assert res.returncode == 0, res.stderr[-3000:]
    stages = read_csv(os.path.join(out, "stages.csv"))
    assert [r["at_rest"] for r in stages] == ["0", "0"]
    assert [int(r["level_steps"]) for r in stages] == [RAMP + 2 * WINDOW] * 2
    assert json.load(open(os.path.join(out, "run.json")))["staged_loading"]["levels_not_at_rest"] == 2
    assert "not at rest (max_steps_per_level)" in res.stderr


def test_a_relative_rest_tolerance_is_a_fraction_of_each_levels_own_settlement(built_D, nominal_config, tmp_path):
    fraction, floor = 0.05, 1e-6
    args = staged(levels_per_half_cycle=2, ramp_steps=RAMP, window_steps=WINDOW, rest_settlement_mm=floor,
                  rest_fraction=fraction, max_unbalanced_force=1.0, max_steps_per_level=MAX_HELD)
    out = str(tmp_path / "run")
    res = yade(script("load"), "--config", nominal_config, *args, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "1")
    assert res.returncode == 0, res.stderr[-3000:]
    stages = read_csv(os.path.join(out, "stages.csv"))
    assert len(stages) == 4
    for before, r in zip(stages[:-1], stages[1:], strict=True):        # a level begins where the one before it came to rest
        w0, w1 = float(before["settlement_mm"]), float(r["settlement_mm"])
        # the CSV keeps 9 significant digits (each value within 5e-9 of itself): a small step between
        # two large settlements is known to fraction * 5e-9 * (|w0| + |w1|), no better
        written = fraction * 5e-9 * (abs(w0) + abs(w1))
        assert float(r["rest_tolerance_mm"]) == pytest.approx(max(floor, fraction * abs(w1 - w0)), rel=1e-6,
                                                              abs=written)
    assert max(float(r["rest_tolerance_mm"]) for r in stages) > 10 * floor, "the fraction never set the tolerance"
    assert json.load(open(os.path.join(out, "run.json")))["staged_loading"]["rest_fraction"] == fraction


def test_a_staged_run_resumed_matches(staged_run, built_D, tmp_path):
    args, full = staged_run
    out = str(tmp_path)
    common = args + ["--scale", "smoke", "--case", "D", "--from-built", built_D, "--out", out, "--cycles", "2"]
    res = yade(script("load"), *common, "--stop-after-cycle", "1")
    assert res.returncode == 0, res.stderr[-3000:]
    res = yade(script("load"), *common, "--resume")
    assert res.returncode == 0, res.stderr[-3000:]
    assert "resumed from the checkpoint after cycle 1" in res.stderr
    a, b = read_csv(os.path.join(full, "stages.csv")), read_csv(os.path.join(out, "stages.csv"))
    assert [(r["cycle"], r["level"]) for r in b] == [(r["cycle"], r["level"]) for r in a]
    assert [r["settlement_mm"] for r in b[:4]] == [r["settlement_mm"] for r in a[:4]]     # before: exact
    ha, hb = read_csv(os.path.join(full, "history.csv")), read_csv(os.path.join(out, "history.csv"))
    wa, wb = float(ha[1]["settlement_peak_mm"]), float(hb[1]["settlement_peak_mm"])
    incr = wa - float(ha[0]["settlement_peak_mm"])
    assert abs(wb - wa) <= 0.1 * abs(incr) + 1e-3, "resumed %.4f vs uninterrupted %.4f mm" % (wb, wa)


def test_bare_and_a_bad_setting_are_refused_for_staged_cycles(built_D, nominal_config, tmp_path):
    res = yade(script("load"), "--config", nominal_config, *staged(), "--scale", "smoke", "--case", "D", "--from-built",
               built_D, "--out", str(tmp_path / "run"), "--bare")
    assert res.returncode == 2 and "--bare" in res.stderr
    # and a bad --set is refused by name before anything runs
    res = yade(script("load"), "--config", nominal_config, *staged(window_steps=0), "--scale", "smoke", "--case", "D",
               "--from-built", built_D, "--out", str(tmp_path / "run2"))
    assert res.returncode == 2 and "window_steps" in res.stderr and not os.path.exists(tmp_path / "run2")
