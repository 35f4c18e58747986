"""The real workflow at the smoke scale, end to end (YADE included), and what reruns when."""
import csv
import json
import os
import sys

import pytest
import yaml

from tests.conftest import REPO, run

# every test here runs the workflow's jobs (make test-fast leaves them out)
pytestmark = pytest.mark.dem

TABLE2 = "case,r_mm,l_mm,n_dem,n_dem_sd,n_paper,encasement_load_share,n_dem_over_control".split(",")
TABLE3 = ("case,r_mm,re_mm,l_mm,w_dem_mm,w_theory_mm,err_pct,w_dem_paper_mm,w_theory_paper_mm,"
          "reduction_vs_A_pct").split(",")


def header(path):
    with open(path) as fh:
        return next(csv.reader(fh))


def rows(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_every_output_exists_and_parses(smoke_study):
    r = os.path.join(smoke_study, "results", "smoke")
    assert header(os.path.join(r, "table2.csv")) == TABLE2
    t2 = rows(os.path.join(r, "table2.csv"))
    assert not float(t2[0]["encasement_load_share"]) > 0                    # A: no encasement
    # signed, compression positive: negative where the encasement's forces in the band pull (its
    # springs in tension or shear on near-horizontal contacts; the smoke scale's D-F with the sand
    # of phi 30); either way less than the column's force as a whole
    assert all(abs(float(x["encasement_load_share"])) < 1.0 for x in t2[1:]), t2
    trends = rows(os.path.join(r, "trends.csv"))
    assert list(trends[0].keys()) == ["trend", "holds", "evidence"] and len(trends) == 6
    assert {t["holds"] for t in trends} <= {"True", "False"}
    assert header(os.path.join(r, "table3.csv"))[:len(TABLE3)] == TABLE3
    t3 = rows(os.path.join(r, "table3.csv"))
    assert [x["case"] for x in t3] == ["A", "B", "C", "D", "E", "F"]
    for x in t3[1:]:
        assert float(x["w_dem_mm"]) > 0 and float(x["w_theory_mm"]) > 0 and float(x["re_mm"]) > 0
        for k in ("w_priebe_mm", "w_balaam_booker_mm", "m"):
            assert float(x[k]) > 0
    for mat in ("sand", "aggregate"):
        cal = yaml.safe_load(open(os.path.join(r, "materials", "%s.json" % mat)))
        assert cal["material"] == mat and cal["iterations"]
        for k in cal["targets"]:
            assert cal["macro"][k] > 0
        assert header(os.path.join(r, "materials", "%s_tests.csv" % mat))[:2] == ["confining_kPa", "axial_strain"]
    run_d = yaml.safe_load(open(os.path.join(r, "dem", "D", "seed1", "run.json")))
    cal_d = yaml.safe_load(open(os.path.join(r, "materials", "aggregate.json")))
    # the run loaded the scene its build job saved
    built_d = yaml.safe_load(open(os.path.join(r, "dem", "D", "seed1", "built.json")))
    assert run_d["build_wall_s"] == built_d["build_wall_s"] and run_d["zero_load_drift_mm"] == \
        built_d["zero_load_drift_mm"]
    # ... at the step calibration's count, and says so
    steps_d = yaml.safe_load(open(os.path.join(r, "steps_per_cycle.json")))
    assert run_d["steps_per_cycle"] == steps_d["steps_per_cycle"]
    assert run_d["steps_per_cycle_source"] == "steps-per-cycle search (results/smoke/steps_per_cycle.json)"
    # the foundation ran with the calibrated micro-parameters
    assert run_d["micro_parameters"]["aggregate"]["kn_N_per_m"] == cal_d["micro"]["kn_N_per_m"]
    for fig in ("fig6_bulge.png", "fig7_settlement.png", "fig8_settlement_vs_geometry.png", "stress_ratio.png",
                "calibration_sand.png", "calibration_aggregate.png"):
        path = os.path.join(r, "figures", fig)
        assert os.path.getsize(path) > 10000
        with open(path, "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(os.path.join(r, "report.html")) > 10000
    assert header(os.path.join(smoke_study, "results", "theory", "paper_table3.csv"))[0] == "case"
    for case in "ABCDEF":
        assert os.path.exists(os.path.join(r, "benchmarks", "simulate_%s_seed1.tsv" % case))


def test_packing_is_reproducible_from_its_seed(smoke_study, tmp_path):
    # the workflow's packing job and packing.py run straight from config.yaml with the study's
    # sand calibration, both of seed 1: the same particles (the packing reads only gesc/config.py's
    # PACKING_READS and the sand's calibrated contact law)
    r = os.path.join(smoke_study, "results", "smoke")
    out = str(tmp_path / "seed1.txt")
    res = run(["yade", "-n", "-x", "-j1", os.path.join(REPO, "yade_scripts", "packing.py"), "--scale", "smoke",
               "--seed", "1", "--materials", os.path.join(r, "materials"), "--out", out], cwd=REPO, timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "sand.json" in res.stderr        # deposited under the calibrated law, as the workflow's
    with open(out) as a, open(os.path.join(r, "packing", "seed1.txt")) as b:
        assert a.read() == b.read(), "the same seed gave different particles"
    stats = json.load(open(os.path.join(r, "packing", "seed1.txt.json")))
    cal = json.load(open(os.path.join(r, "materials", "sand.json")))["micro"]
    assert stats["contact_law"]["kn_N_per_m"] == cal["kn_N_per_m"]
    assert stats["contact_law"]["ks_ratio"] == cal["ks_ratio"]


def test_dem_benchmark_runs_from_the_built_model(smoke_study):
    """bench_dem.py from a saved build: the three rates, the overhead and the projections are printed."""
    r = os.path.join(smoke_study, "results", "smoke")
    out = os.path.join(smoke_study, "bench.json")
    res = run(["yade", "-n", "-x", "-j1", "yade_scripts/bench_dem.py", "--scale", "smoke", "--case", "D",
               "--from-built", os.path.join(r, "dem", "D", "seed1", "built.yade.gz"),
               "--materials", os.path.join(r, "materials"), "--steps", "1000", "--out", out],
              cwd=smoke_study, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    bench = yaml.safe_load(open(out))
    built = yaml.safe_load(open(os.path.join(r, "dem", "D", "seed1", "built.json")))
    assert bench["build_s"] == built["build_wall_s"] and bench["build_steps"] == built["build_steps"]
    for k in ("naive", "bare", "full"):
        assert bench[k]["steps_per_s"] > 0
    assert bench["steps_per_cycle_source"] == "steps-per-cycle search (results/smoke/steps_per_cycle.json)"
    assert bench["micro_parameters"].startswith("material calibration")
    assert bench["projected_1500_cycles_h"] > 0
    assert len(bench["recorder_overhead_pct_each"]) == bench["repeats"] == 3
    assert 0 < bench["recorder_cpu_s_per_cycle"] and 0 < bench["recorder_share_of_cycle_pct"] < 100
    for label in ("naive engines", "bare (tuned)", "full recorders", "overhead", "in CPU time", "1500 cycles"):
        assert label in res.stderr
    # a build of another case is refused, not benchmarked
    res = run(["yade", "-n", "-x", "-j1", "yade_scripts/bench_dem.py", "--scale", "smoke", "--case", "B",
               "--from-built", os.path.join(r, "dem", "D", "seed1", "built.yade.gz"), "--steps", "1000"],
              cwd=smoke_study, timeout=300)
    assert res.returncode == 2 and "holds case D" in res.stderr


def test_creep_test_holds_the_peak_load_from_the_built_model(smoke_study):
    r = os.path.join(smoke_study, "results", "smoke")
    out = os.path.join(smoke_study, "creep")
    res = run(["yade", "-n", "-x", "-j1", "yade_scripts/creep_test.py", "--scale", "smoke", "--case", "D",
               "--from-built", os.path.join(r, "dem", "D", "seed1", "built.yade.gz"), "--out", out,
               "--hold-steps", "2000"], cwd=smoke_study, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    creep = rows(os.path.join(out, "creep.csv"))
    assert [int(x["hold_steps"]) for x in creep] == [500, 1000, 1500, 2000]
    peak = yaml.safe_load(open(os.path.join(r, "config", "dem.json")))["load"]["peak_load_N"]
    for x in creep:                      # the load is held at its peak over the whole hold
        assert float(x["plate_force_N"]) == pytest.approx(peak, rel=1e-6)
        assert float(x["settlement_mm"]) > 0
    info = yaml.safe_load(open(os.path.join(out, "creep.json")))
    assert info["complete"] is True
    assert info["settlement_rise_mm"] > 0
    assert info["settlement_rise_mm"] + info["settlement_hold_mm"] == pytest.approx(
        float(creep[-1]["settlement_mm"]), rel=1e-9)
    # where it settles: every disc's displacement, and the profile with depth from it
    field = rows(os.path.join(out, "creep_field.csv"))
    built = yaml.safe_load(open(os.path.join(r, "dem", "D", "seed1", "built.json")))
    counts = built["particles"]
    assert len(field) == counts["sand"] + counts["aggregate"] + counts["encasement"]
    # the membrane's path discs are sand and aggregate discs (encased_membrane); a chain is its own
    assert {x["material"] for x in field} == ({"sand", "aggregate"} if "membrane_path" in counts
                                              else {"sand", "aggregate", "encasement"})
    res = run([sys.executable, "-m", "validation.creep", os.path.join(out, "creep.csv"), "--field",
               "--csv", os.path.join(out, "profile.csv")], cwd=smoke_study, timeout=120)
    assert res.returncode == 0, res.stderr[-3000:]
    profile = rows(os.path.join(out, "profile.csv"))
    assert {x["zone"] for x in profile} == {"column", "soil"}
    top = [x for x in profile if float(x["depth_top_mm"]) == 0.0]
    assert top and all(float(x["load_mm"]) > 0 for x in top)     # the plate pushes the surface down
