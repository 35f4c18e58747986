"""The workflow's reruns and targets on the finished smoke study (dry runs): what each kind of change
reruns and what it leaves alone, a model variant's study apart, the validation studies as targets."""
import contextlib
import os
import re

import pytest
import yaml

from tests.conftest import run, snakemake_exe

# every test here needs the smoke study's jobs (make test-fast leaves them out)
pytestmark = pytest.mark.dem


def _dry_run_jobs(work, extra=()):
    res = run([snakemake_exe(), "-n", "--cores", "1", "--config", "scale=smoke"] + list(extra), cwd=work, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    out = res.stdout + res.stderr
    return set(re.findall(r"^(\w+)\s+\d+\s*$", out, flags=re.M)) - {"total"}, out


@contextlib.contextmanager
def edited_config(work, edit):
    """The study's config.yaml with ``edit(cfg)`` applied, restored afterwards (the dry-run tests)."""
    path = os.path.join(work, "config.yaml")
    with open(path) as fh:
        original = fh.read()
    cfg = yaml.safe_load(original)
    edit(cfg)
    try:
        with open(path, "w") as fh:
            yaml.safe_dump(cfg, fh)
        yield
    finally:
        with open(path, "w") as fh:
            fh.write(original)


def test_nothing_to_do_after_the_study(smoke_study):
    jobs, out = _dry_run_jobs(smoke_study)
    assert not jobs, "an up-to-date study wants to rerun: %s" % jobs


def test_theory_change_reruns_no_dem_job(smoke_study):
    with edited_config(smoke_study, lambda cfg: cfg["theory"].update(beta_R=0.8)):
        jobs, out = _dry_run_jobs(smoke_study)
    assert "tables" in jobs, out[-2000:]
    assert not jobs & {"packing", "build_case", "find_steps_per_cycle", "simulate_case", "case_summary",
                       "calibrate_material"}, jobs


def test_a_new_case_runs_alone(smoke_study):
    def edit(cfg):
        cfg["cases"]["G"] = {"column_radius_mm": 10.0, "column_length_mm": 150.0}
    with edited_config(smoke_study, edit):
        _, out = _dry_run_jobs(smoke_study)
        blocks = out.split("\nrule ")
        dem_jobs = {"build_case": set(), "simulate_case": set()}
        for b in blocks:
            rule = b.split(":", 1)[0]
            if rule in dem_jobs:
                dem_jobs[rule] |= set(re.findall(r"case=(\w+)", b))
            assert rule not in ("packing", "find_steps_per_cycle", "calibrate_material"), out[-3000:]
        assert dem_jobs == {"build_case": {"G"}, "simulate_case": {"G"}}, out[-3000:]


def test_a_new_seed_runs_alone(smoke_study):
    def edit(cfg):
        cfg["seeds"] = [1, 2]
    with edited_config(smoke_study, edit):
        _, out = _dry_run_jobs(smoke_study)
        seeds = {}
        for b in out.split("\nrule ")[1:]:
            rule = b.split(":", 1)[0]
            if rule in ("packing", "build_case", "simulate_case", "case_summary"):
                seeds.setdefault(rule, set()).update(re.findall(r"seed=(\d+)", b))
            assert rule not in ("find_steps_per_cycle", "calibrate_material"), out[-3000:]
        assert seeds == {r: {"2"} for r in ("packing", "build_case", "simulate_case", "case_summary")}, seeds


def test_a_build_setting_rebuilds_the_cases_from_the_same_packing(smoke_study):
    # the zero-load drift check is read by the builds, not by the packing (gesc/config.py:
    # PACKING_READS), so the sand is not packed again
    def edit(cfg):
        cfg["scales"]["smoke"]["dem"]["zero_load_drift_max_windows"] += 1
    with edited_config(smoke_study, edit):
        jobs, out = _dry_run_jobs(smoke_study)
        assert {"build_case", "simulate_case"} <= jobs, out[-3000:]
        assert "packing" not in jobs, out[-3000:]


def test_a_loading_run_setting_reruns_the_loading_runs_only(smoke_study):
    # the band of the column-head stresses is read by the loading runs, not by the packing, the
    # builds or the step calibration (rules/common.smk: LOADING_RUN_KEYS)
    def edit(cfg):
        cfg["dem"]["stress_band_mm"] = 20.0
    with edited_config(smoke_study, edit):
        jobs, out = _dry_run_jobs(smoke_study)
        assert {"simulate_case", "case_summary"} <= jobs, out[-3000:]
        assert not jobs & {"packing", "build_case", "find_steps_per_cycle", "calibrate_material"}, jobs


def test_a_rate_band_of_named_cases_reruns_no_loading_run(smoke_study):
    # which cases carry the band is the workflow's: no run reads dem.rate_band (rules/common.smk)
    def edit(cfg):
        cfg["dem"]["rate_band"] = ["A"]
    with edited_config(smoke_study, edit):
        jobs, out = _dry_run_jobs(smoke_study)
        assert "case_summary" in jobs, out[-3000:]
        assert not jobs & {"packing", "build_case", "find_steps_per_cycle", "simulate_case",
                           "simulate_case_at_twice_the_time"}, jobs
        summaries = re.findall(r"^(?:local)?rule case_summary:.*?wildcards: case=(\w+)", out, flags=re.M | re.S)
        assert "A" not in summaries, summaries        # A keeps its band, and its summary


def test_a_staged_setting_reruns_no_continuous_run(smoke_study):
    # continuous runs read none of dem.staged_loading: their configs leave it out (rules/common.smk)
    def edit(cfg):
        cfg["dem"]["staged_loading"]["rest_settlement_mm"] = 0.5
    with edited_config(smoke_study, edit):
        jobs, out = _dry_run_jobs(smoke_study)
        assert not jobs & {"packing", "build_case", "find_steps_per_cycle", "simulate_case", "case_summary",
                           "calibrate_material"}, jobs


def test_a_step_calibration_setting_reruns_it_and_the_runs_but_no_build(smoke_study):
    # the candidates and the criterion of the step calibration are read by it alone; its
    # steps_per_cycle.json feeds every loading run (rules/common.smk: STEP_CALIBRATION_KEYS)
    def edit(cfg):
        cfg["scales"]["smoke"]["dem"]["step_calibration"]["tolerance"] = 0.04
    with edited_config(smoke_study, edit):
        jobs, out = _dry_run_jobs(smoke_study)
        assert {"find_steps_per_cycle", "simulate_case", "case_summary"} <= jobs, out[-3000:]
        assert not jobs & {"packing", "build_case", "calibrate_material"}, jobs


def test_staged_cycles_rerun_the_loading_runs_without_a_step_calibration(smoke_study):
    # staged cycles hold each force level to rest: the runs read no steps_per_cycle.json, and the builds
    # do not depend on the protocol (rules/common.smk: STAGED, LOADING_RUN_KEYS)
    def edit(cfg):
        cfg["dem"]["loading_protocol"] = "staged"
    steps = os.path.join(smoke_study, "results", "smoke", "steps_per_cycle.json")
    os.rename(steps, steps + ".away")       # a staged study needs none
    try:
        with edited_config(smoke_study, edit):
            jobs, out = _dry_run_jobs(smoke_study)
            assert {"simulate_case", "case_summary"} <= jobs, out[-3000:]
            assert not jobs & {"packing", "build_case", "find_steps_per_cycle", "calibrate_material"}, jobs
            assert "--from-built" in out and "--steps-file" not in out, out[-3000:]   # the runs, without a count
    finally:
        os.rename(steps + ".away", steps)


def test_a_configured_count_reruns_the_loading_runs_without_a_step_calibration(smoke_study):
    # dem.steps_per_cycle_source: config: the runs take dem.steps_per_cycle and need no steps_per_cycle.json;
    # nothing upstream of the runs depends on the source (gesc/config.py: LOADING_RUN_KEYS)
    def edit(cfg):
        cfg["dem"]["steps_per_cycle_source"] = "config"
        cfg["scales"]["smoke"]["dem"]["steps_per_cycle"] = 640
    steps = os.path.join(smoke_study, "results", "smoke", "steps_per_cycle.json")
    os.rename(steps, steps + ".away")
    try:
        with edited_config(smoke_study, edit):
            jobs, out = _dry_run_jobs(smoke_study)
            assert {"simulate_case", "case_summary"} <= jobs, out[-3000:]
            assert not jobs & {"packing", "build_case", "find_steps_per_cycle", "calibrate_material"}, jobs
            # the script reads the source itself (next test): the runs are given no count
            assert "--from-built" in out, out[-3000:]
            assert "--steps-per-cycle" not in out and "--steps-file" not in out, out[-3000:]
    finally:
        os.rename(steps + ".away", steps)


def test_a_configured_count_is_taken_over_the_step_calibration_in_results(smoke_study):
    # dem.steps_per_cycle_source: config: foundation.py takes dem.steps_per_cycle, not the scale's
    # steps_per_cycle.json lying in results/, and says so in run.json
    r = os.path.join(smoke_study, "results", "smoke")
    with open(os.path.join(r, "steps_per_cycle.json")) as fh:
        calibrated = int(yaml.safe_load(fh)["steps_per_cycle"])
    configured = 640 if calibrated != 640 else 800
    with open(os.path.join(r, "config", "case_D.json")) as fh:
        cfg = yaml.safe_load(fh)
    cfg["dem"]["steps_per_cycle_source"] = "config"
    cfg["dem"]["steps_per_cycle"] = configured     # (the case config is resolved: its scale holds no keys)
    config = os.path.join(smoke_study, "configured_count.yaml")
    with open(config, "w") as fh:
        yaml.safe_dump(cfg, fh)
    out = os.path.join(smoke_study, "configured_count")
    res = run(["yade", "-n", "-x", "-j1", "yade_scripts/load_case.py", "--config", config, "--case", "D",
               "--seed", "1", "--from-built", os.path.join(r, "dem", "D", "seed1", "built.yade.gz"),
               "--materials", os.path.join(r, "materials"), "--out", out, "--cycles", "1"],
              cwd=smoke_study, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    with open(os.path.join(out, "run.json")) as fh:
        record = yaml.safe_load(fh)
    assert record["steps_per_cycle"] == configured and record["loading_steps"] == configured
    assert record["steps_per_cycle_source"] == "config (dem.steps_per_cycle_source: config)"


def test_a_material_change_recalibrates_that_material_only(smoke_study):
    # (last: rewriting the config and back leaves newer config files behind, which Snakemake's
    # mtime trigger then takes for changes)
    def edit(cfg):
        cfg["materials"]["aggregate"]["youngs_modulus_MPa"] = 25.0
    with edited_config(smoke_study, edit):
        _, out = _dry_run_jobs(smoke_study)
        recalibrated = set(re.findall(r"materials/(\w+)\.json", " ".join(
            line for line in out.splitlines() if line.strip().startswith("output:"))))
        assert "aggregate" in recalibrated, out[-3000:]
        assert "sand" not in recalibrated, out[-3000:]



def test_a_model_variant_is_a_whole_study_of_its_own(smoke_study):
    # the variant's jobs write under results/<variant>/<scale>/ and leave the default's alone
    jobs, out = _dry_run_jobs(smoke_study, ["--configfile", "config.yaml", "configs/variants/paper_regime.yaml"])
    assert {"packing", "calibrate_material", "all"} <= jobs, jobs
    outputs = re.findall(r"^\s+output: (.+)$", out, flags=re.M)
    # (results/theory/: the paper's own theory column, of no model)
    outside = [o for line in outputs for o in line.split(", ")
               if not o.startswith(("results/paper_regime/smoke/", "results/theory/"))]
    assert outputs and not outside, outside[:5]
    jobs, _ = _dry_run_jobs(smoke_study)
    assert not jobs, "the variant's dry run touched the default study: %s" % jobs


def _dry_run_target(work, target, settings=(), configfiles=()):
    """(exit status, jobs, output) of a dry run of ``target`` with ``--config`` settings."""
    cmd = [snakemake_exe(), target, "-n", "-p", "--cores", "1"]
    if configfiles:
        cmd += ["--configfile", "config.yaml"] + list(configfiles)
    res = run(cmd + ["--config", "scale=smoke"] + list(settings), cwd=work, timeout=300)
    out = res.stdout + res.stderr
    return res.returncode, set(re.findall(r"^(\w+)\s+\d+\s*$", out, flags=re.M)) - {"total"}, out


def test_the_validation_studies_are_targets_of_the_workflow(smoke_study):
    # each study the validation pages cite is a Snakemake target (rules/validation/), its settings
    # given as --config keys; the study's own files are reused, nothing of the study reruns
    res = ["res_materials=results/smoke/materials", "res_scale=smoke", "res_cases=A D"]
    for target, settings, expected in [
            ("paper_resolution", res, {"res_packing", "res_build", "res_built_state", "res_cycles",
                                       "res_cycles_table", "res_ground_state", "paper_resolution"}),
            ("unit_cell", [], {"cell_config", "cell_packing", "cell_build", "cell_state", "cell_single_loading",
                               "cell_aggregate_as_sand", "unit_cell"}),
            ("validate_extrapolation", ["long_cases=A"], {"long_packing", "long_build", "long_steps_per_cycle",
                                                         "long_cycles", "long_extrapolation",
                                                         "validate_extrapolation"}),
            ("bench_dem", ["bench_scale=smoke"], {"bench_dem"}),
            ("bench_threads", res, {"res_packing", "res_build", "bench_threads"})]:
        rc, jobs, out = _dry_run_target(smoke_study, target, settings)
        assert rc == 0, out[-3000:]
        assert jobs == expected, (target, jobs)
    # a variant's settings go to every step, and its runs apart from the default's
    rc, jobs, out = _dry_run_target(smoke_study, "paper_resolution", res, ["configs/variants/paper_regime.yaml"])
    assert rc == 0, out[-3000:]
    outputs = [o for line in re.findall(r"^\s+output: (.+)$", out, flags=re.M) for o in line.split(", ")]
    assert outputs and all(o.startswith("results/paper_regime/smoke_resolution/seed1/") for o in outputs), outputs[:5]
    packing = [line for line in out.splitlines() if "yade_scripts/packing.py" in line]
    assert packing and "packing.deposit=\"frictional\"" in packing[0], packing
    # bad settings stop before any job, naming the setting
    for target, settings, message in [
            ("paper_resolution", res[:2] + ["res_cases=B D"], "res_cases = ['B', 'D'] must hold the control, A"),
            ("paper_resolution", ["res_materials=results/none"], "res_materials = results/none holds no sand.json"),
            ("unit_cell", ["cell_geometry=round"], "cell_geometry = round must be one of study, balaam_booker"),
            ("validate_extrapolation", ["long_cases=A Z"], "long_cases holds Z, not a case of the config")]:
        rc, _, out = _dry_run_target(smoke_study, target, settings)
        assert rc != 0 and message in out, (target, out[-2000:])
