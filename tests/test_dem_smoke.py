"""The DEM model at the smoke scale through the real `yade` (a missing yade is a failure): the runs, the
search of the model time per cycle and the resume."""
import json
import os

import pytest

from tests.conftest import REPO, read_csv, script, yade

# every test here runs YADE (make test-fast leaves them out)
pytestmark = pytest.mark.dem

# the documented column lists, written out here so that a change to gesc.dem_files fails this test
HISTORY = ["cycle", "settlement_peak_mm", "settlement_residual_mm", "plate_force_N", "pile_stress_kPa",
           "soil_stress_kPa", "stress_ratio", "encasement_load_share", "broken_bonds", "elapsed_s",
           "pile_stress_unloaded_kPa", "soil_stress_unloaded_kPa"]
ENCASEMENT = ["cycle", "id", "column", "side", "index", "x_mm", "y_mm"]
FINE = ["cycle", "step_in_cycle", "phase", "plate_force_N", "settlement_mm", "pile_stress_kPa", "soil_stress_kPa"]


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
