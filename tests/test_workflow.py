"""The real workflow at the smoke scale, end to end (YADE included), and what reruns when."""
import csv
import os
import re
import shutil

import pytest
import yaml

from tests.conftest import copy_workflow, run, snakemake_exe

TABLE2 = "case,r_mm,l_mm,n_dem,n_dem_sd,n_paper".split(",")
TABLE3 = ("case,r_mm,re_mm,l_mm,w_dem_mm,w_theory_mm,err_pct,w_dem_paper_mm,w_theory_paper_mm,"
          "reduction_vs_A_pct").split(",")


@pytest.fixture(scope="module")
def smoke_study(tmp_path_factory):
    assert shutil.which("yade"), "yade is not installed (make test installs it)"
    work = copy_workflow(str(tmp_path_factory.mktemp("study")))
    res = run([snakemake_exe(), "--profile", "profiles/default", "--cores", "2", "--config", "scale=smoke"],
              cwd=work, timeout=1500)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-4000:]
    res = run([snakemake_exe(), "--profile", "profiles/default", "--cores", "1", "--config", "scale=smoke",
               "--report", "results/smoke/report.html"], cwd=work, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    return work


def header(path):
    with open(path) as fh:
        return next(csv.reader(fh))


def rows(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_every_output_exists_and_parses(smoke_study):
    r = os.path.join(smoke_study, "results", "smoke")
    assert header(os.path.join(r, "table2.csv")) == TABLE2
    assert header(os.path.join(r, "table3.csv"))[:len(TABLE3)] == TABLE3
    t3 = rows(os.path.join(r, "table3.csv"))
    assert [x["case"] for x in t3] == ["A", "B", "C", "D", "E", "F"]
    for x in t3[1:]:
        assert float(x["w_dem_mm"]) > 0 and float(x["w_theory_mm"]) > 0 and float(x["re_mm"]) > 0
        for k in ("w_priebe_mm", "w_balaam_booker_mm", "m"):
            assert float(x[k]) > 0
    for fig in ("fig6_bulge.png", "fig7_settlement.png", "fig8_settlement_vs_geometry.png", "stress_ratio.png"):
        path = os.path.join(r, "figures", fig)
        assert os.path.getsize(path) > 10000
        with open(path, "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(os.path.join(r, "report.html")) > 10000
    assert header(os.path.join(smoke_study, "results", "theory", "paper_table3.csv"))[0] == "case"
    for case in "ABCDEF":
        assert os.path.exists(os.path.join(r, "benchmarks", "simulate_%s_seed1.tsv" % case))


def _dry_run_jobs(work, extra=()):
    res = run([snakemake_exe(), "-n", "--cores", "1", "--config", "scale=smoke"] + list(extra), cwd=work, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    out = res.stdout + res.stderr
    return set(re.findall(r"^(\w+)\s+\d+\s*$", out, flags=re.M)) - {"total"}, out


def test_nothing_to_do_after_the_study(smoke_study):
    jobs, out = _dry_run_jobs(smoke_study)
    assert not jobs, "an up-to-date study wants to rerun: %s" % jobs


def test_theory_change_reruns_no_dem_job(smoke_study):
    path = os.path.join(smoke_study, "config.yaml")
    with open(path) as fh:
        cfg = yaml.safe_load(fh)
    cfg["theory"]["beta_R"] = 0.8
    with open(path, "w") as fh:
        yaml.safe_dump(cfg, fh)
    jobs, out = _dry_run_jobs(smoke_study)
    assert "tables" in jobs, out[-2000:]
    assert not jobs & {"packing", "calibrate_steps_per_cycle", "simulate_case", "case_summary"}, jobs
