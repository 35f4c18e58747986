"""The DEM model at the smoke scale through the real `yade` (a missing yade is a failure)."""
import csv
import json
import os
import re

import pytest

from tests.conftest import REPO, write_nominal_config, yade

# every test here runs YADE (make test-fast leaves them out)
pytestmark = pytest.mark.dem

def script(job):
    """The entry script of one job on a case (yade_scripts/case_cli.py)."""
    return os.path.join(REPO, "yade_scripts", {"build": "build_case.py", "steps_per_cycle": "steps_per_cycle.py",
                                                "load": "load_case.py", "creep_test": "creep_test.py",
                                                "single_loading": "single_loading.py",
                                                "build_state": "build_state.py"}[job])
# the documented column lists, written out here so that a change to gesc.dem_files fails this test
HISTORY = ["cycle", "settlement_peak_mm", "settlement_residual_mm", "plate_force_N", "pile_stress_kPa",
           "soil_stress_kPa", "stress_ratio", "encasement_load_share", "broken_bonds", "elapsed_s",
           "pile_stress_unloaded_kPa", "soil_stress_unloaded_kPa"]
ENCASEMENT = ["cycle", "id", "column", "side", "index", "x_mm", "y_mm"]
FINE = ["cycle", "step_in_cycle", "phase", "plate_force_N", "settlement_mm", "pile_stress_kPa", "soil_stress_kPa"]


@pytest.fixture(scope="module")
def nominal_config(tmp_path_factory):
    """config.yaml with the config's own contact values (no biaxial calibration needed).

    These tests check the DEM model alone; the calibrated micro-parameters are checked end to end
    in tests/test_workflow.py.
    """
    return write_nominal_config(tmp_path_factory.mktemp("config"))


def read_csv(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_the_packing_fills_the_box(smoke_packing):
    # (smoke_packing, tests/conftest.py: packing.py of seed 1; that the seed gives the same particles
    # again is checked against the workflow's own packing, tests/test_workflow.py)
    stats = json.load(open(smoke_packing + ".json"))
    assert 0.75 < stats["area_fraction"] < 0.9069


@pytest.fixture(scope="module")
def full_run(smoke_packing, nominal_config, tmp_path_factory):
    out = str(tmp_path_factory.mktemp("runD"))
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               "--out", out, "--cycles", "3")
    assert res.returncode == 0, res.stderr[-4000:]
    return out


def test_outputs_exist_with_their_columns(full_run):
    hist = read_csv(os.path.join(full_run, "history.csv"))
    assert list(hist[0].keys()) == HISTORY and [int(r["cycle"]) for r in hist] == [1, 2, 3]
    enc = read_csv(os.path.join(full_run, "encasement.csv"))
    assert list(enc[0].keys()) == ENCASEMENT
    assert {"0", "3"} <= {r["cycle"] for r in enc}
    assert {r["side"] for r in enc} == {"left", "right", "bottom"}
    fine = read_csv(os.path.join(full_run, "fine.csv"))
    assert fine and {r["cycle"] for r in fine} == {"1"} and list(fine[0].keys()) == FINE
    # the fine record's head stresses at the peak are the history's, read at the same step
    run_steps = json.load(open(os.path.join(full_run, "run.json")))["steps_per_cycle"]
    at_peak = [r for r in fine if int(r["step_in_cycle"]) == run_steps // 2]
    assert len(at_peak) == 1
    for key in ("pile_stress_kPa", "soil_stress_kPa"):
        assert float(at_peak[0][key]) == pytest.approx(float(hist[0][key]), rel=1e-8) and float(hist[0][key]) > 0
    run_ = json.load(open(os.path.join(full_run, "run.json")))
    for key in ("particles", "bonds", "broken_bonds", "dt_s", "steps_per_cycle", "steps", "loading_wall_s",
                "steps_per_s", "seed", "threads", "yade_version", "scale"):
        assert key in run_, key
    assert run_["complete"] is True and run_["threads"] == 1 and run_["scale"] == "smoke"
    # the loading clock: the checkpoint after cycle 2 must not count cycles 1-2 a second time
    # (it did: cycle 3 then took longer than cycles 1 and 2 together)
    e = [float(r["elapsed_s"]) for r in hist]
    assert 0 < e[0] < e[1] and e[2] - e[1] < e[1], e
    assert e[2] <= run_["loading_wall_s"] < e[2] + (e[2] - e[1]), (run_["loading_wall_s"], e)


def test_physics_sanity(full_run):
    run_ = json.load(open(os.path.join(full_run, "run.json")))
    hist = read_csv(os.path.join(full_run, "history.csv"))
    assert run_["max_particle_excursion_mm"] == 0.0, "a particle left the box"
    peaks = [float(r["settlement_peak_mm"]) for r in hist]
    assert peaks[0] > 0 and peaks[-1] > peaks[0], "the plate did not move down under load: %s" % peaks
    assert abs(float(hist[0]["plate_force_N"]) - 1500.0) < 5.0, "the peak force is not the configured 1500 N"
    # at the end of each cycle (zero load, the plate's weight on) the heads carry less than at the peak
    for r in hist:
        for head in ("pile", "soil"):
            assert 0 < float(r[head + "_stress_unloaded_kPa"]) < float(r[head + "_stress_kPa"]), (head, r)
    assert run_["broken_bonds"] == 0 and 0 < run_["max_bond_tension_N"] < run_["bond_strength_N"]
    # each column's chain is open at the head: one bond fewer than discs (a chain build), or two
    # strings j to j + 2 along the membrane's path (encased_membrane); and only those are bonded
    p = run_["particles"]
    if "membrane_path" in p:
        assert p["encasement"] == 0 and run_["columns"] == 3
        assert run_["bonds"] + p["membrane_gaps"] == p["membrane_path"] - 2 * run_["columns"]
    else:
        assert run_["columns"] == 3 and run_["bonds"] == p["encasement"] - run_["columns"]
    assert p["total"] == p["sand"] + p["aggregate"] + p["encasement"]
    assert run_["cohesive_interactions"] == run_["bonds"] - run_["broken_bonds"]
    # rolling resistance: every unbonded disc contact capped at eta min(R) Fn, every bond uncapped
    roll = run_["rolling_resistance"]
    assert roll["unbonded_capped"] > 0 and roll["unbonded_other"] == 0, roll
    assert roll["unbonded_with_moment"] > roll["unbonded_capped"] // 2, roll     # the law applies it
    assert roll["bonds_uncapped"] == run_["cohesive_interactions"], roll


@pytest.fixture(scope="module")
def built_D(smoke_packing, nominal_config, tmp_path_factory):
    out = str(tmp_path_factory.mktemp("builtD"))
    res = yade(script("build"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    return os.path.join(out, "built.yade.gz")


# the runs below start from the module's one build of case D (built_D), as the workflow's runs start
# from its builds; full_run above builds in memory (load_case.py --packing)
@pytest.fixture(scope="module")
def run_from_built_D(built_D, nominal_config, tmp_path_factory):
    """3 cycles from built_D, uninterrupted: the reference of the resumed run."""
    out = str(tmp_path_factory.mktemp("runD_from_built"))
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "3")
    assert res.returncode == 0, res.stderr[-4000:]
    return out


@pytest.fixture(scope="module")
def steps_search_D(built_D, nominal_config, tmp_path_factory):
    """The step calibration on built_D, uninterrupted (its output directory)."""
    out = str(tmp_path_factory.mktemp("steps_D"))
    res = yade(script("steps_per_cycle"), "--config", nominal_config, "--scale", "smoke", "--case", "D",
               "--from-built", built_D, "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    return out


def test_kill_and_resume_matches(run_from_built_D, built_D, nominal_config, tmp_path):
    out = str(tmp_path)
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "3",
               "--stop-after-cycle", "2")
    assert res.returncode == 0, res.stderr[-3000:]
    assert not os.path.exists(os.path.join(out, "run.json")), "an interrupted run must not look finished"
    assert os.path.exists(os.path.join(out, "checkpoint.yade.gz"))
    # the workflow deletes a job's outputs before it runs it again: the resume must not need them
    for f in ("history.csv", "fine.csv", "encasement.csv"):
        os.remove(os.path.join(out, f))
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "3",
               "--resume")
    assert res.returncode == 0, res.stderr[-3000:]
    assert "resumed from the checkpoint after cycle 2" in res.stderr
    a = read_csv(os.path.join(run_from_built_D, "history.csv"))
    b = read_csv(os.path.join(out, "history.csv"))
    assert [r["cycle"] for r in b] == ["1", "2", "3"]
    # one thread: the cycles before the checkpoint repeat exactly
    for ra, rb in zip(a[:2], b[:2], strict=True):
        assert ra["settlement_peak_mm"] == rb["settlement_peak_mm"]
    # after it, a resume is not bit-identical in YADE (contact order is rebuilt on load)
    wa, wb = float(a[2]["settlement_peak_mm"]), float(b[2]["settlement_peak_mm"])
    incr = wa - float(a[1]["settlement_peak_mm"])
    assert abs(wb - wa) <= 0.1 * abs(incr) + 1e-3, "resumed %.4f vs uninterrupted %.4f mm (increment %.4f)" % (
        wb, wa, incr)
    assert json.load(open(os.path.join(out, "run.json")))["resumed_from_cycles"] == [2]
    assert [r["cycle"] for r in read_csv(os.path.join(out, "fine.csv"))] == \
        [r["cycle"] for r in read_csv(os.path.join(run_from_built_D, "fine.csv"))]
    assert read_csv(os.path.join(out, "encasement.csv"))[0] == read_csv(os.path.join(run_from_built_D, "encasement.csv"))[0]
    assert not [f for f in os.listdir(out) if f.startswith("records_at_cycle")], "a finished run keeps no copies"


def test_the_step_calibration_runs_the_model_the_run_runs(built_D, steps_search_D, nominal_config, tmp_path):
    # the search tries each model time from an in-memory copy of the built model (O.saveTmp /
    # O.loadTmp); what a saved scene does not hold (the permanent forces that keep the mass-scaled
    # chain and aggregate discs at their physical weight) must be set again, or the search
    # loads heavier columns than the run it sets the rate of
    runs = str(tmp_path / "run")
    common = ["--config", nominal_config, "--scale", "smoke", "--case", "D"]
    found = json.load(open(os.path.join(steps_search_D, "steps_per_cycle.json")))
    first = min(found["results"], key=float)
    cand = found["results"][first]
    res = yade(script("load"), *common, "--from-built", built_D, "--out", runs, "--steps-per-cycle",
               str(cand["steps"]), "--cycles", "1")
    assert res.returncode == 0, res.stderr[-3000:]
    row = read_csv(os.path.join(runs, "history.csv"))[0]
    # both start from the same file on one thread: the same numbers (history.csv keeps 9 digits)
    for key, name in (("peak_mm", "settlement_peak_mm"), ("residual_mm", "settlement_residual_mm"),
                      ("stress_ratio", "stress_ratio")):
        assert abs(cand[key] - float(row[name])) <= 1e-6 + 1e-8 * abs(cand[key]), (key, cand[key], row[name])
    # and the chosen time is one of the candidates, its count at D's own time step
    assert found["cycle_model_time_s"] in [float(k) for k in found["results"]]
    assert found["steps_per_cycle"] == found["results"]["%.6g" % found["cycle_model_time_s"]]["steps"]


def test_the_search_judges_each_time_against_its_double(steps_search_D):
    found = json.load(open(os.path.join(steps_search_D, "steps_per_cycle.json")))
    times = sorted(found["results"], key=float)
    assert len(times) >= 2
    for short, long_ in zip(times[:-1], times[1:], strict=True):
        a, b = found["results"][short], found["results"][long_]
        assert float(long_) == pytest.approx(2 * float(short))
        change = a["change_against_double"]
        assert change["peak"] == pytest.approx((a["peak_mm"] - b["peak_mm"]) / b["peak_mm"])
        # each criterion's margin is its limit over the value, and T passes where all are at least min_margin
        m = a["margins"]
        assert m["peak"] == pytest.approx(found["tolerance"] / abs(change["peak"]))
        assert m["inertial_number"] == pytest.approx(found["inertial_number_limit"] / a["inertial_number"])
        assert a["passes"] == (abs(change["peak"]) * found["min_margin"] <= found["tolerance"]
                               and abs(change["stress_ratio"]) * found["min_margin"] <= found["tolerance"]
                               and a["inertial_number"] * found["min_margin"] <= found["inertial_number_limit"])
    passed = [t for t in times if found["results"][t].get("passes")]
    assert found["converged"] == bool(passed)
    if passed:   # the first that passes is taken, and no longer time is run after its double
        assert found["cycle_model_time_s"] == float(passed[0]) and times[-1] == "%.6g" % (2 * float(passed[0]))


def test_an_interrupted_step_calibration_resumes(built_D, steps_search_D, nominal_config, tmp_path):
    # the search keeps the candidates done, and --resume goes on from there
    common = ["--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D]
    whole, cut = steps_search_D, str(tmp_path / "cut")
    a = json.load(open(os.path.join(whole, "steps_per_cycle.json")))
    first = sorted(a["results"], key=float)[0]
    # stopped after the first candidate: no answer yet, the first candidate kept
    res = yade(script("steps_per_cycle"), *common, "--out", cut, "--stop-after-cycle", "1")
    assert res.returncode == 0, res.stderr[-3000:]
    assert not os.path.exists(os.path.join(cut, "steps_per_cycle.json"))
    kept = json.load(open(os.path.join(cut, "step_calibration_progress.json")))["results"]
    assert sorted(kept) == [first]
    res = yade(script("steps_per_cycle"), *common, "--out", cut, "--resume")
    assert res.returncode == 0, res.stderr[-3000:]
    assert "%g s per cycle done before" % float(first) in res.stderr
    b = json.load(open(os.path.join(cut, "steps_per_cycle.json")))
    assert sorted(b["results"]) == sorted(a["results"])
    assert b["results"][first]["wall_s"] == kept[first]["wall_s"]     # read back, not rerun
    for t in a["results"]:        # each from the built model, on one thread: the same numbers
        assert b["results"][t]["peak_mm"] == a["results"][t]["peak_mm"]
    assert b["cycle_model_time_s"] == a["cycle_model_time_s"]
    # a resume under another load is a fresh start, not a mix of two models
    res = yade(script("steps_per_cycle"), *common, "--out", cut, "--resume", "--set", "load.peak_load_N=1400",
               "--stop-after-cycle", "1")
    assert res.returncode == 0, res.stderr[-3000:]
    assert "of another build or config; starting afresh" in res.stderr
    assert not os.path.exists(os.path.join(cut, "steps_per_cycle.json"))
    assert "done before" not in res.stderr


def test_a_run_from_a_build_loads_at_the_damping_it_is_given(built_D, nominal_config, tmp_path):
    # a saved scene keeps the damping it was saved with (the build's: the config's 0.7); a run
    # from it under another dem.local_damping must run at that one (it once ran at the file's)
    out = str(tmp_path / "run")
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "1", "--set", "dem.local_damping=0.35")
    assert res.returncode == 0, res.stderr[-3000:]
    assert json.load(open(os.path.join(out, "run.json")))["local_damping"] == 0.35


def test_a_build_is_refused_under_settings_it_was_not_built_with(built_D, nominal_config, tmp_path):
    # the scaled masses (and dt, geometry, contacts) live in the saved scene: a run under another
    # mass scale would compensate the weight of masses the discs do not have
    out = str(tmp_path / "run")
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--out", out, "--cycles", "1", "--set", "dem.aggregate_mass_scale=2.0")
    assert res.returncode == 2, res.stderr[-3000:]
    assert "built with dem.aggregate_mass_scale = 4.0, this config has 2.0" in res.stderr, res.stderr[-3000:]
    assert not os.path.exists(os.path.join(out, "history.csv"))


def test_bad_case_is_refused_before_building(smoke_packing, nominal_config, tmp_path):
    res = yade(script("load"), "--config", nominal_config, "--scale", "smoke", "--case", "Z", "--packing", smoke_packing,
               "--out", str(tmp_path))
    assert res.returncode == 2
    assert "--case 'Z'" in res.stderr and not os.listdir(tmp_path)


def test_column_head_stresses_of_known_contact_forces(tmp_path):
    """The band average of head_stresses on two disc stacks of known force (tests/yade/stress_band_check.py).

    A stack transmits its contact force F across every level: sigma = F / (footprint width x t),
    compression positive; a stack beyond the plate counts for neither; the encasement's share is
    the fraction of the column's force in contacts that touch an encasement disc.
    """
    out = str(tmp_path / "stresses.json")
    res = yade(os.path.join(REPO, "tests", "yade", "stress_band_check.py"), out)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.load(open(out))
    assert r["sigma_column"] == pytest.approx(r["expected_column"], rel=1e-9)
    assert r["sigma_soil"] == pytest.approx(r["expected_soil"], rel=1e-9)
    assert r["expected_column"] > 0 and r["expected_soil"] > 0          # compression positive
    assert r["encasement_share"] == pytest.approx(0.5, rel=1e-9) and r["share_without_encasement"] == 0.0


def test_this_yade_has_a_bond_soft_in_compression(tmp_path):
    """The README's claim about InelastCohFrictMat (tests/yade/compression_soft_bond_check.py):
    normal stiffness E_T r in extension, E_C r in compression, each pulling the discs back."""
    out = str(tmp_path / "bond.json")
    res = yade(os.path.join(REPO, "tests", "yade", "compression_soft_bond_check.py"), out)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.load(open(out))
    assert r["knT"] == pytest.approx(r["E_T"] * r["radius_m"], rel=1e-9)
    assert r["knC"] == pytest.approx(r["E_C"] * r["radius_m"], rel=1e-9)
    pulled, pushed = r["rows"]
    assert pulled["force_on_b_x_N"] == pytest.approx(-r["knT"] * pulled["extension_m"], rel=1e-6)
    assert pushed["force_on_b_x_N"] == pytest.approx(-r["knC"] * pushed["extension_m"], rel=1e-6)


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


# ----------------------------------------------------------------------------- diagnostics of the build
def quick_build_state(build, packing, config, tmp_path, extra=()):
    """A short smoke build of case D with ``columns.build`` = ``build`` (few settle steps, one drift
    window; ``extra``: more --set values) and its state dump; returns the dump's directory."""
    settings = ["--set", "columns.build=" + build, "--set", "dem.settle_steps=200",
                "--set", "dem.zero_load_drift_max_windows=1"] + sum((["--set", e] for e in extra), [])
    res = yade(script("build"), "--config", config, "--scale", "smoke", "--case", "D", "--packing", packing,
               *settings, "--out", str(tmp_path / "b"))
    assert res.returncode == 0, res.stderr[-3000:]
    res = yade(script("build_state"), "--config", config, "--scale", "smoke", "--case", "D", *settings,
               "--from-built", str(tmp_path / "b" / "built.yade.gz"), "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    return str(tmp_path)


def packed_radii_mm(packing):
    """The sorted radii (mm) of a packing file (SpherePack.save: x y z r per line)."""
    return sorted(float(p.split()[3]) * 1000 for p in open(packing)
                  if p.strip() and not p.startswith("#") and len(p.split()) >= 4)


def test_every_disc_of_a_build_weighs_its_own_area(built_D, nominal_config, tmp_path):
    """The mass of every disc is its density times its own area times t (the chain and the
    aggregate: times their inertia scale, their weight kept), also for sand discs shrunk at a
    column's edge; the region table of the ground state is made from the dump."""
    res = yade(script("build_state"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D, "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    import pandas as pd
    from analysis import ground_state
    discs, contacts, info = ground_state.read_state(str(tmp_path))
    # the default build's membrane runs through sand and aggregate discs: no encasement material
    expected = {"sand", "aggregate"} if info["column_build"] == "encased_membrane" else {"sand", "aggregate", "encasement"}
    assert set(discs["material"]) == expected
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5, "mass off its area by %.3g (weight), %.3g (inertia)" % (weight, inertia)
    table = ground_state.region_table(discs, contacts, info)
    assert list(table["region"]) == list(ground_state.REGIONS)
    assert table["area_fraction"].between(0.3, 0.91).all(), table
    assert (table["sigma_v_kPa"] > 0).all() and isinstance(table, pd.DataFrame)


def test_a_single_loading_goes_up_and_down_through_tenths_of_the_load(built_D, nominal_config, tmp_path):
    ramp = 200
    res = yade(script("single_loading"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--ramp-steps", str(ramp), "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    rows = read_csv(os.path.join(str(tmp_path), "single_loading.csv"))
    assert [r["phase"] for r in rows] == ["start"] + ["loading"] * 10 + ["unloading"] * 10 + ["rest"]
    start, rows = rows[0], rows[1:]
    assert float(start["plate_force_N"]) == 0.0 and float(start["settlement_peak_mm"]) == pytest.approx(0.0, abs=1e-9)
    forces = [float(r["plate_force_N"]) for r in rows]
    # the force engine sets the force of a step from the time at its start: a record after n steps
    # of the ramp reads the force of step n - 1
    assert all(abs(forces[k] - 1500.0 * ((k + 1) * ramp // 10 - 1) / ramp) < 1e-6 for k in range(10)), forces[:10]
    assert forces[-1] < 1e-6
    summary = json.load(open(os.path.join(str(tmp_path), "single_loading.json")))
    assert summary["complete"] and summary["ramp_steps"] == ramp and summary["rest_steps"] == ramp // 5
    assert summary["settlement_peak_mm"] > summary["settlement_at_tenth_mm"] > 0
    assert summary["max_inertial_number"] > 0
    settlements = [float(r["settlement_peak_mm"]) for r in rows]
    assert summary["settlement_max_mm"] == pytest.approx(max(settlements), abs=1e-9)
    assert summary["settlement_recovered_mm"] == pytest.approx(max(settlements) - settlements[-1], abs=1e-9)
    # (a ramp of 200 steps is a blow, not a slow loading: the plate may leave the ground for a moment)
    assert all(int(r["plate_contacts"]) >= 0 for r in rows) and max(int(r["plate_contacts"]) for r in rows) >= 1
    assert summary["plate_contacts_peak"] == int(rows[9]["plate_contacts"])
    # n of the load alone: the head stresses' increments from the start row to the peak
    peak = rows[9]
    d_soil = float(peak["soil_stress_kPa"]) - float(start["soil_stress_kPa"])
    if d_soil > 0:
        assert summary["stress_ratio_increment_peak"] == pytest.approx(
            (float(peak["pile_stress_kPa"]) - float(start["pile_stress_kPa"])) / d_soil, rel=1e-9)
    assert summary["pile_stress_start_kPa"] == pytest.approx(float(start["pile_stress_kPa"]), rel=1e-12)


def test_a_material_swap_column_removes_no_sand(smoke_packing, nominal_config, tmp_path):
    """The reference column: the footprint's sand discs become aggregate; none is erased or shrunk by
    the build of the column, and there is no chain. Compacted at installation
    (`columns.installation_expansion`), the column's discs, and only they, grow by that radial strain
    (the sand's kept radii are the uncompacted build's check too: it skips the growth)."""
    expansion = 0.004
    settings = ["--set", "columns.build=material_swap", "--set", "dem.settle_steps=200",
                "--set", "dem.zero_load_drift_max_windows=1",
                "--set", "columns.installation_expansion=%g" % expansion]
    res = yade(script("build"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               *settings, "--out", str(tmp_path / "b"))
    assert res.returncode == 0, res.stderr[-3000:]
    res = yade(script("build_state"), "--config", nominal_config, "--scale", "smoke", "--case", "D", *settings,
               "--from-built", str(tmp_path / "b" / "built.yade.gz"), "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    from analysis import ground_state
    discs, _, info = ground_state.read_state(str(tmp_path))
    packed = [line.split() for line in open(smoke_packing) if line.strip() and not line.startswith("#")]
    packed = [p for p in packed if len(p) >= 4]
    assert len(discs) == len(packed), "%d discs in the build, %d in the packing" % (len(discs), len(packed))
    assert set(discs["material"]) == {"sand", "aggregate"}
    # every disc keeps its packed radius (state_discs.csv holds them to 1e-6 mm), the column's
    # grown by (1 + expansion); the build appends the packing's discs first, in its order
    import numpy as np
    packed_r = np.array([float(p[3]) * 1000 for p in packed])
    for material, factor in (("sand", 1.0), ("aggregate", 1.0 + expansion)):
        sub = discs[discs["material"] == material]
        r0 = packed_r[sub["id"].to_numpy() - discs["id"].min()]
        assert np.abs(sub["r_mm"].to_numpy() - factor * r0).max() < 1e-5, material
    aggregate = discs[discs["material"] == "aggregate"]
    assert len(aggregate) > 0 and info["column_build"] == "material_swap"
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5


@pytest.mark.parametrize("job, args, named", [
    ("single_loading", ["--ramp-steps", "5"], "--ramp-steps 5"),
    ("creep_test", ["--hold-steps", "10"], "--hold-steps 10"),
    ("load", ["--cycles", "0"], "--cycles 0"),
])
def test_each_job_refuses_a_bad_argument_before_building(job, args, named, smoke_packing, nominal_config, tmp_path):
    out = tmp_path / "out"
    res = yade(script(job), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               "--out", str(out), *args)
    assert res.returncode == 2, res.stderr[-2000:]
    assert named in res.stderr and "must be" in res.stderr, res.stderr[-2000:]
    assert not out.exists(), "a refused job wrote %s" % sorted(os.listdir(out))


def test_a_frictionless_first_deposit_is_better_connected(smoke_packing, nominal_config, tmp_path):
    """packing.deposit: frictionless_first settles the grown packing frictionless under gravity before
    friction holds it, as the biaxial samples are compacted: more contacts than the frictional deposit
    of the same seed (both under the config's contact law), at least as dense."""
    text = open(nominal_config).read()
    old = "  deposit: frictional"
    assert text.count(old) == 1, "config.yaml no longer says '%s'" % old
    config = tmp_path / "config.yaml"
    config.write_text(text.replace(old, "  deposit: frictionless_first"))
    out = str(tmp_path / "seed1.txt")
    res = yade(os.path.join(REPO, "yade_scripts", "packing.py"), "--config", str(config), "--scale", "smoke",
               "--seed", "1", "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    frictional, frictionless = json.load(open(smoke_packing + ".json")), json.load(open(out + ".json"))
    assert frictionless["mean_coordination"] > frictional["mean_coordination"] + 0.2, (frictional, frictionless)
    assert frictionless["area_fraction"] >= frictional["area_fraction"] - 0.005


@pytest.mark.parametrize("build", ["encased_in_place"])
def test_a_build_that_resizes_sand_gives_every_disc_its_own_mass(build, smoke_packing, nominal_config, tmp_path):
    """The builds that clear room for the chain shrink (and, in place, move) the sand discs at the
    column's edge: each must weigh its own new area (it kept its old mass once, up to 16 times).
    `encased_in_place` here (its search for the discs is clear_sand's too); `encased` passes it as
    well (`-k resizes` with "encased" added), left out of the suite for its time."""
    from analysis import ground_state
    discs, _, info = ground_state.read_state(quick_build_state(build, smoke_packing, nominal_config, tmp_path))
    assert info["column_build"] == build and set(discs["material"]) == {"sand", "aggregate", "encasement"}
    packed = packed_radii_mm(smoke_packing)
    sand = sorted(discs[discs["material"] != "encasement"]["r_mm"])
    assert sand[0] < packed[0] - 1e-3, "no sand disc was made smaller: the resize is not exercised"
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5, "mass off its area by %.3g (weight), %.3g (inertia)" % (weight, inertia)


def test_the_membrane_moves_resizes_and_re_materials_no_disc(built_D, smoke_packing, nominal_config, tmp_path):
    """encased_membrane (the default) is the material swap's column plus springs: every disc keeps its
    radius and its own material; the springs link every second disc of each column's path, with
    the sheet's J split over two strings, and are not counted as contacts."""
    res = yade(script("build_state"), "--config", nominal_config, "--scale", "smoke", "--case", "D",
               "--from-built", built_D, "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    from analysis import ground_state
    discs, contacts, info = ground_state.read_state(str(tmp_path))
    assert info["column_build"] == "encased_membrane"
    assert set(discs["material"]) == {"sand", "aggregate"}
    packed = packed_radii_mm(smoke_packing)
    assert len(discs) == len(packed)
    assert max(abs(a - b) for a, b in zip(sorted(discs["r_mm"]), packed, strict=True)) < 1e-5
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5
    springs = contacts[contacts["kind"] == "spring"]
    # each column's path of n discs carries n - 2 springs (j to j + 2), less the pairs already in
    # contact (built.json's membrane_gaps), each disc in one path
    built = json.load(open(os.path.join(os.path.dirname(built_D), "built.json")))["particles"]
    assert len(springs) > 0 and len(springs) + built["membrane_gaps"] == built["membrane_path"] - 2 * len(info["column_x_mm"])
    # a spring spans two discs that need not touch: as long as two grains at least
    radius = discs.set_index("id")["r_mm"]
    span = (springs["lx_mm"] ** 2 + springs["ly_mm"] ** 2) ** 0.5
    reach = radius.loc[springs["id1"]].to_numpy() + radius.loc[springs["id2"]].to_numpy()
    assert (span > 0.9 * reach).mean() > 0.9
    # the springs are no contacts: the coordination is the one of the same dump without them
    with_springs = ground_state.region_table(discs, contacts.assign(kind="disc"), info)
    without = ground_state.region_table(discs, contacts, info)
    assert (with_springs.set_index("region")["coordination"]["column"]
            > without.set_index("region")["coordination"]["column"])


def test_the_grain_encasement_moves_and_resizes_no_disc(smoke_packing, nominal_config, tmp_path):
    """encased_grains makes its chain of the packing's own discs: every radius kept."""
    from analysis import ground_state
    discs, _, info = ground_state.read_state(quick_build_state("encased_grains", smoke_packing, nominal_config,
                                                               tmp_path))
    assert info["column_build"] == "encased_grains"
    packed = packed_radii_mm(smoke_packing)
    assert len(discs) == len(packed)
    assert max(abs(a - b) for a, b in zip(sorted(discs["r_mm"]), packed, strict=True)) < 1e-5

def test_a_zero_load_hold_continues_the_builds_drift_check(built_D, nominal_config, tmp_path):
    """creep_test.py --zero-load: no force on the plate, its weight alone, for windows of the build's
    drift check; the built D stays within the build's drift limit in every window, and the table of
    validation.zero_load_drift reads it (a loaded hold would settle by tenths of a millimetre)."""
    out = str(tmp_path / "hold")
    res = yade(script("creep_test"), "--config", nominal_config, "--scale", "smoke", "--case", "D",
               "--from-built", built_D, "--steps-per-cycle", "1000", "--zero-load", "--hold-steps", "3000",
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    info = json.load(open(os.path.join(out, "creep.json")))
    assert info["held_force_N"] == 0.0
    import pandas as pd
    rows = pd.read_csv(os.path.join(out, "creep.csv"))
    assert (rows["plate_force_N"].abs() < 1e-9).all()
    from validation.zero_load_drift import drift_table
    row = drift_table([out], 1000).iloc[0]
    assert row["windows"] == 3
    from gesc.config import load_config
    limit = load_config(nominal_config, "smoke")["dem"]["zero_load_drift_limit_mm"]
    assert abs(row["first_window_mm"]) < limit and abs(row["largest_later_window_mm"]) < limit, row


def test_the_plate_is_placed_on_the_highest_disc_under_it_of_any_kind(smoke_packing, nominal_config, tmp_path):
    """A column that reaches the surface (no cushion, as in Balaam & Booker's cell) and spans nearly
    the whole plate has aggregate discs at the surface: the plate must rest on them, not be set at the
    top of the few sand discs beside them and kick the ground (set there, it kicks this build to 14.7 m/s)."""
    import yaml
    raw = yaml.safe_load(open(nominal_config))
    raw["cases"]["D"].update(column_radius_mm=140.0, column_length_mm=float(raw["model"]["height_mm"]))
    config = str(tmp_path / "config.yaml")
    yaml.safe_dump(raw, open(config, "w"), sort_keys=False)
    sets = ["model.cushion_thickness_mm=0", "columns.count_under_plate=1", "columns.build=material_swap",
            "dem.settle_steps=200", "dem.zero_load_drift_max_windows=1"]
    res = yade(script("build"), "--config", config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               *sum((["--set", s] for s in sets), []), "--out", str(tmp_path / "b"))
    assert res.returncode == 0, res.stderr[-3000:]
    placed = [line for line in res.stderr.splitlines() if "plate placed" in line]
    assert len(placed) == 1, res.stderr[-3000:]
    speed = float(re.search(r"max speed ([0-9.eE+-]+) m/s", placed[0]).group(1))
    assert speed < 0.05, placed[0]


def test_hoop_ties_pull_the_column_in_as_its_sheet_would(tmp_path):
    """column.hoop_ties (tests/yade/hoop_tie_check.py): each left-edge disc tied to the right-edge disc
    nearest in height, at zero force when made; the right edge moved out by u is pulled back by
    J t H u / (2 r^2) in all (the radial pressure J u / r^2 of the hoop tension over the edge's
    height H; each tie's share by its inclination), and moved in it is pushed out as much."""
    out = str(tmp_path / "ties.json")
    res = yade(os.path.join(REPO, "tests", "yade", "hoop_tie_check.py"), out)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.load(open(out))
    left, right = r["left"], r["right"]
    # the middle left disc (y 103 mm) is nearer the lower right one (100.5) than the upper (106)
    assert [tuple(p) for p in r["pairs"]] == [(left[0], right[0]), (left[1], right[0]), (left[2], right[1])]
    # each tie stands for the left edge's height halfway to its neighbours (1.5, 3.75, 2.25 mm of
    # the 7.5); a tie inclined at theta gives the edge's x motion k cos^2(theta)
    ly, ry, w = (0.10, 0.103, 0.1075), (0.1005, 0.106), 2 * r["radius_m"]
    heights = (0.0015, 0.00375, 0.00225)
    assert sum(heights) == pytest.approx(r["left_height_m"])
    k_total = sum(r["J_N_per_m"] * r["thickness_m"] * h / (2 * r["radius_m"] ** 2) * w ** 2 / (w ** 2 + (y - ry[j]) ** 2)
                  for h, y, j in zip(heights, ly, (0, 0, 1), strict=True))
    rest, out_row, in_row = r["rows"]
    assert abs(rest["force_on_right_x_N"]) < 1e-9 * k_total
    assert out_row["force_on_right_x_N"] == pytest.approx(-k_total * out_row["moved_out_m"], rel=1e-6)
    assert in_row["force_on_right_x_N"] == pytest.approx(-k_total * in_row["moved_out_m"], rel=1e-6)


def test_a_build_with_hoop_ties_dumps_them_across_each_column(smoke_packing, nominal_config, tmp_path):
    """`columns.hoop: ties`: the state dump writes the ties as kind ``tie``, each from a membrane disc
    left of its column's centre to one right of it at about its height (most within a grain); they count in no disc's
    coordination, and analysis.bulge reads their radial pressure."""
    import numpy as np
    from analysis import bulge, ground_state
    discs, contacts, info = ground_state.read_state(
        quick_build_state("encased_membrane", smoke_packing, nominal_config, tmp_path, ["columns.hoop=ties"]))
    ties = contacts[contacts["kind"] == "tie"]
    assert len(ties) > 0 and (contacts["kind"] == "spring").any()
    x = discs.set_index("id")["x_mm"]
    xs = np.asarray(info["column_x_mm"])
    x1, x2 = x.loc[ties["id1"]].to_numpy(), x.loc[ties["id2"]].to_numpy()
    centre = xs[np.abs(0.5 * (x1 + x2)[:, None] - xs[None, :]).argmin(axis=1)]
    assert ((x1 - centre) * (x2 - centre) < 0).all(), "a tie that does not cross its column"
    # at about its height: within two of the largest grains (a foot's tie leans to the right edge's lowest disc)
    assert (ties["ly_mm"].abs() < 4 * max(info["sand_radius_mm"])).all()
    assert ties["ly_mm"].abs().median() < max(info["sand_radius_mm"])
    pressure, n, _ = bulge.hoop_tie_pressure(contacts, info)
    assert n == len(ties) and np.isfinite(pressure)
    counted = ground_state.region_table(discs, contacts, info)
    without = ground_state.region_table(discs, contacts[contacts["kind"] != "tie"], info)
    assert counted["coordination"].tolist() == without["coordination"].tolist()


def test_the_radius_expansion_grows_the_sand_to_the_stated_porosity(smoke_packing, tmp_path):
    # PFC2D's generation (packing.deposit: radius_expansion): the radii are multiplied so that the
    # discs cover the stated fraction of the box, grown with friction; the frictional growth jams
    # looser, with fewer contacts, than the default frictionless deposit of the same count
    config = write_nominal_config(tmp_path)
    out = str(tmp_path / "expansion.txt")
    res = yade(os.path.join(REPO, "yade_scripts", "packing.py"), "--config", config, "--scale", "smoke", "--seed", "1",
               "--set", "packing.deposit=radius_expansion", "--set", "packing.expansion_area_fraction=0.80",
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    stats = json.load(open(out + ".json"))
    dense = json.load(open(smoke_packing + ".json"))
    from gesc.config import area_fraction, load_config
    own = area_fraction(load_config(config, "smoke"))        # the count's own fraction of the box
    assert stats["deposit"] == "radius_expansion"
    assert stats["radius_multiplier"] == pytest.approx((0.80 / own) ** 0.5, rel=1e-9)
    # the discs above the levelled surface are removed: the fraction in place is at most the stated one
    assert 0.76 < stats["area_fraction"] <= 0.80 + 1e-6
    # grown with friction, it jams with fewer contacts than a frictionless deposit's 3.8 (quick:
    # 3.2-3.3 against 3.81, docs/methods.md); the smoke study's own deposit is frictional too
    assert stats["mean_coordination"] < 3.6 and dense["deposit"] == "frictional", (stats, dense)


def test_the_membrane_path_crosses_the_gaps_of_a_loose_line_of_discs(tmp_path):
    """column.grain_chain (tests/yade/grain_chain_gap_check.py): discs along a column's U, each
    0.6 radii from the next (nowhere in contact): the path goes through all of them in order, at a
    gap tolerance above 0.5 radii, where a search limited to half a radius finds none."""
    out = str(tmp_path / "chain.json")
    res = yade(os.path.join(REPO, "tests", "yade", "grain_chain_gap_check.py"), out)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.load(open(out))
    assert r["smallest_gap_radii"] > 0.5
    assert r["path"] == r["ids"] and r["sides"] == ["left", "bottom", "right"]
    assert 0.5 < r["tolerance"] <= 1.5
    assert "no path" in r["tight_search"]
