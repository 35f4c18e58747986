"""The validation diagnostics (validation/): the extrapolation check, the creep law and profile, the
study table, the rate search's table and the resolution table, on synthetic runs."""
import json

import numpy as np
import pandas as pd
import pytest

from validation.study_table import main as study_table_main, study_table


def _long_history(law, cycles=1500):
    n = np.arange(1, cycles + 1)
    w = law(n)
    return pd.DataFrame({"cycle": n, "settlement_peak_mm": w, "settlement_residual_mm": w})


def test_extrapolation_check_recovers_the_law_that_made_the_data():
    from validation.extrapolation_check import check
    rows = check(_long_history(lambda n: 0.5 * n ** 0.3), [20, 150], 1500)
    for r in rows:
        assert r["power_law_error_pct"] == pytest.approx(0.0, abs=1e-8) and r["measured_within_1sd"]
        assert r["log_law_error_pct"] < -10.0       # the wrong law under-predicts a power law
    rows = check(_long_history(lambda n: 1.0 + 0.4 * np.log(n)), [20], 1500)
    assert rows[0]["log_law_error_pct"] == pytest.approx(0.0, abs=1e-8)
    assert rows[0]["power_law_error_pct"] > 5.0       # and the power law over-predicts a log law


def test_extrapolation_check_refuses_a_short_run():
    from validation.extrapolation_check import check
    with pytest.raises(ValueError, match="fewer than the target"):
        check(_long_history(lambda n: 0.5 * n ** 0.3, cycles=100), [20], 1500)
    with pytest.raises(ValueError, match="fit length 2"):
        check(_long_history(lambda n: 0.5 * n ** 0.3), [2], 1500)


def test_creep_power_law_recovers_the_exponent_and_refuses_no_creep():
    from validation.creep import creep_power_law, creep_rate_per_decade
    s = np.arange(500, 200001, 500, dtype=float)
    w = 2.0 + 0.003 * (s - 500.0) ** 0.35
    a, b, dw = creep_power_law(s, w)
    assert b == pytest.approx(0.35, abs=1e-9) and a == pytest.approx(0.003, rel=1e-9)
    assert dw == pytest.approx(w[-1] - w[0])
    # a logarithmic creep has a constant settlement per decade
    w_log = 1.0 + 0.05 * np.log10(s)
    assert creep_rate_per_decade(s, w_log) == pytest.approx(0.05, rel=1e-9)
    with pytest.raises(ValueError, match="positive settlement increment"):
        creep_power_law(s, np.full_like(s, 2.0))       # a ground that has stopped


def test_settlement_profile_splits_the_ground_under_the_plate_by_layer_and_zone():
    from validation.creep import settlement_profile
    geometry = {"surface_y_mm": 330.0, "plate_x_mm": 300.0, "plate_width_mm": 290.0,
                "column_x_mm": [250.0, 350.0], "column_half_width_mm": 14.3}
    field = pd.DataFrame({
        "x_mm":       [250.0, 352.0, 300.0, 200.0, 300.0, 250.0, 500.0],
        "y_mm":       [325.0, 315.0, 325.0, 301.0, 255.0, 255.0, 325.0],
        "dy_load_mm": [-1.0, -1.0, -2.0, -4.0, -0.5, -0.2, -9.0],
        "dy_hold_mm": [-0.1, -0.3, -0.4, -0.6, 0.0, -0.05, -9.0]})
    prof = settlement_profile(field, geometry, bin_mm=10.0)
    got = {(r.depth_top_mm, r.zone): (r.discs, r.load_mm, r.hold_mm) for r in prof.itertuples()}
    # the disc at x = 500 mm is outside the plate and left out
    assert got == {(0.0, "column"): (1, 1.0, 0.1), (0.0, "soil"): (1, 2.0, 0.4),
                   (10.0, "column"): (1, 1.0, 0.3), (20.0, "soil"): (1, 4.0, 0.6),
                   (70.0, "column"): (1, 0.2, 0.05), (70.0, "soil"): (1, 0.5, 0.0)}
    # the control case: no footprints, everything under the plate is soil
    plain = settlement_profile(field, dict(geometry, column_x_mm=[], column_half_width_mm=None), bin_mm=100.0)
    assert list(plain.zone) == ["soil"] and int(plain.discs.iloc[0]) == 6
    assert plain.hold_mm.iloc[0] == pytest.approx((0.1 + 0.3 + 0.4 + 0.6 + 0.0 + 0.05) / 6)
    with pytest.raises(ValueError, match="bin_mm"):
        settlement_profile(field, geometry, bin_mm=0.0)


def test_creep_cli_of_a_ground_that_stopped_reports_no_fit_but_the_profile(tmp_path, capsys):
    import json
    from validation.creep import main
    pd.DataFrame({"hold_steps": [500, 1000, 1500, 2000], "settlement_mm": [1.9] * 4}).to_csv(
        tmp_path / "creep.csv", index=False)
    pd.DataFrame({"id": [1, 2], "material": ["sand", "sand"], "x_mm": [300.0, 310.0], "y_mm": [320.0, 200.0],
                  "dx_load_mm": [0.0, 0.0], "dy_load_mm": [-0.5, -0.1], "dx_hold_mm": [0.0, 0.0],
                  "dy_hold_mm": [0.0, 0.0]}).to_csv(tmp_path / "creep_field.csv", index=False)
    (tmp_path / "creep.json").write_text(json.dumps({
        "settlement_rise_mm": 1.9, "settlement_hold_mm": 0.0,
        "geometry": {"surface_y_mm": 330.0, "plate_x_mm": 300.0, "plate_width_mm": 290.0,
                     "column_x_mm": [], "column_half_width_mm": None}}))
    assert main([str(tmp_path / "creep.csv"), "--field", "--bin-mm", "100", "--csv", str(tmp_path / "p.csv")]) == 2
    assert "positive settlement increment" in capsys.readouterr().err
    prof = pd.read_csv(tmp_path / "p.csv")
    assert list(prof.depth_top_mm) == [0.0, 100.0] and list(prof.load_mm) == [0.5, 0.1]


def test_study_table_says_where_each_runs_steps_per_cycle_came_from(tmp_path):
    (tmp_path / "table3.csv").write_text("case,r_mm,l_mm,w_dem_mm,re_mm,w_theory_mm,w_dem_paper_mm\n"
                                         "A,,,2.25,,,9.3\nD,12.5,250,2.76,12.5,3.0,9.9\n")
    for case, source in (("A", "--steps-per-cycle"), ("D", None)):
        run_dir, ana_dir = tmp_path / "dem" / case / "seed1", tmp_path / "analysis" / case / "seed1"
        run_dir.mkdir(parents=True)
        ana_dir.mkdir(parents=True)
        run = {"broken_bonds": 0, "steps_per_cycle": 64000, "zero_load_drift_ok": True, "zero_load_drift_mm": 0.01,
               "build_wall_s": 1.0, "loading_wall_s": 2.0, "complete": True}
        if source:
            run["steps_per_cycle_source"] = source
        (run_dir / "run.json").write_text(json.dumps(run))
        (ana_dir / "summary.json").write_text(json.dumps({"n_limit": 1.0}))
    text = study_table(str(tmp_path))
    assert "| A |" in text and "| D |" in text
    assert text.rstrip().splitlines()[-1] == (
        "steps per cycle from: --steps-per-cycle (A); not recorded (run.json format 1) (D)")


def test_study_table_of_a_study_still_running_lists_the_cases_summarised(tmp_path, capsys):
    # a results dir with no table3.csv and no summary is refused, naming what is missing
    assert study_table_main([str(tmp_path)]) == 2
    assert "no table3.csv and no case summary" in capsys.readouterr().err
    # A and E summarised, F's run without a summary (still running): rows A and E, from the summaries
    for case, r_mm, l_mm, w in (("A", None, None, 2.25), ("E", 12.5, 200.0, 3.01), ("F", 12.5, 300.0, None)):
        run_dir, ana_dir = tmp_path / "dem" / case / "seed1", tmp_path / "analysis" / case / "seed1"
        run_dir.mkdir(parents=True)
        (run_dir / "run.json").write_text(json.dumps(
            {"broken_bonds": 0, "steps_per_cycle": 64000, "zero_load_drift_ok": True, "zero_load_drift_mm": 0.01,
             "build_wall_s": 1.0, "loading_wall_s": 2.0, "complete": True, "steps_per_cycle_source": "config"}))
        if w is not None:
            ana_dir.mkdir(parents=True)
            (ana_dir / "summary.json").write_text(json.dumps({"n_limit": 1.1, "r_mm": r_mm, "l_mm": l_mm,
                                                              "w_dem_mm": w, "re_mm": None if r_mm is None else 12.6}))
    assert study_table_main([str(tmp_path)]) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = [line for line in lines if line.startswith("| ") and not line.startswith("| case")]
    assert [row.split(" | ")[0] for row in rows] == ["| A", "| E"]
    e = [cell.strip() for cell in rows[1].split("|")[1:-1]]
    # r, l, w, (against A: with table3.csv; no rate band), n, r_e from the summary
    assert e[1:4] + e[8:10] == ["12.5", "200", "3.01", "1.1", "12.6"]
    assert e[4:8] == ["", "", "", ""]
    assert e[-2:] == ["", ""]                                   # w theory, w paper DEM: with table3.csv
    assert "steps per cycle from: config (A, E)" in lines
    assert lines[-1].endswith("not written yet (the study is still running): the cases summarised so far;"
                              " w theory and w paper DEM come with it")


def test_the_rate_search_table_marks_the_time_chosen_and_each_criterion_margin():
    from validation.rate_search import search_table
    found = {"case": "D", "cycle_model_time_s": 0.1, "steps_per_cycle": 3000, "dt_s": 3.3e-5, "converged": True,
             "tolerance": 0.05, "inertial_number_limit": 1e-3, "min_margin": 1.5,
             "results": {"0.05": {"steps": 1500, "peak_mm": 0.097, "stress_ratio": 1.62, "residual_mm": 0.012,
                                  "inertial_number": 1e-4},
                         "0.1": {"steps": 3000, "peak_mm": 0.100, "stress_ratio": 1.60, "residual_mm": 0.010,
                                 "inertial_number": 5e-5},
                         "0.2": {"steps": 6000, "peak_mm": 0.102, "stress_ratio": 1.58, "residual_mm": 0.008,
                                 "inertial_number": 2.5e-5}}}
    lines = search_table(found)
    # 0.05 against 0.1: the peak -3.0 % (margin 1.67), n +1.25 % (4), I 1e-4 (10): it passes and is chosen
    first = lines[2].split(" | ")
    assert first[0] == "| 0.05" and "-3.0 %" in first[6] and first[7] == "1.7" and first[9] == "4"
    assert first[10] == "10" and lines[2].endswith("| yes |")
    # 0.1 against 0.2: the peak -2 % (margin 2.5), n +1.3 %
    assert lines[3].startswith("| **0.1** | 3000 | 0.1000 | 1.600 |") and "-2.0 %" in lines[3]
    assert lines[4].startswith("| 0.2 | 6000 |") and lines[4].endswith("|  |  |  |  |  |  |  |")
    assert "It chooses T = 0.05 s" in lines[-1] and "T = 0.1 s per cycle (3000 steps for D" in lines[-1]
    # a margin under the minimum is bold, and the candidate does not pass
    found["results"]["0.05"]["peak_mm"] = 0.0965       # -3.5 %: margin 1.43
    lines = search_table(found)
    assert "**1.4**" in lines[2] and lines[2].endswith("| no |") and "It chooses T = 0.1 s" in lines[-1]
    # a search made under another criterion (no margins in its file) is judged by the config's
    old = {k: v for k, v in found.items() if k not in ("tolerance", "inertial_number_limit", "min_margin")}
    lines = search_table(old, {"tolerance": 0.05, "inertial_number_limit": 1e-5, "min_margin": 1.0})
    assert "It chooses none of the candidates" in lines[-1]


def _single(path, w, n, ramp=0.27, recovered=None, drift_mm=2e-5):
    import json
    path.mkdir()
    (path / "single_loading.json").write_text(json.dumps({"zero_load_drift_mm": drift_mm,
        "complete": True, "dt_s": 2e-5, "ramp_time_s": ramp, "settlement_peak_mm": w, "stress_ratio_peak": n,
        "settlement_recovered_mm": recovered if recovered is not None else 0.9 * w, "max_inertial_number": 1e-5,
        "plate_contacts_peak": 21, "encasement_load_share_peak": 0.07}))
    return str(path)


def test_the_resolution_table_compares_the_column_with_the_control(tmp_path):
    from validation.resolution import resolution_table
    runs = [("coarse", _single(tmp_path / "a1", 0.12, 1.2), _single(tmp_path / "d1", 0.09, 1.8)),
            ("fine", _single(tmp_path / "a2", 0.10, 1.0), _single(tmp_path / "d2", 0.08, 2.5, drift_mm=-3e-6))]
    t = resolution_table(runs).set_index("resolution")
    assert t.loc["fine", "drift_control_um"] == pytest.approx(0.02)
    assert t.loc["fine", "drift_column_um"] == pytest.approx(-0.003)
    assert t.loc["coarse", "column_against_control_pct"] == pytest.approx(-25.0)
    assert t.loc["fine", "n_column_over_control"] == pytest.approx(2.5)
    # two loading rates are not one comparison
    with pytest.raises(ValueError, match="ramp"):
        resolution_table([("mixed", _single(tmp_path / "a3", 0.1, 1.0), _single(tmp_path / "d3", 0.1, 1.0, ramp=0.54))])
    # a single loading that did not finish is not read as one that did
    from analysis.dem_io import IncompleteRun
    unfinished = _single(tmp_path / "d4", 0.1, 1.0)
    (tmp_path / "d4" / "single_loading.json").write_text('{"complete": false}')
    with pytest.raises(IncompleteRun, match="does not say complete"):
        resolution_table([("unfinished", runs[0][1], unfinished)])


def test_the_upper_part_of_the_load_leaves_out_a_surface_that_gives_way_first(tmp_path):
    """A control whose surface gives way in the first tenths settles more at the peak than a column
    case, which settles less on every tenth above them; the table reads both, and the tenths of
    the unloading are not read as the loading's."""
    from analysis.dem_io import read_single_loading_tenths
    from validation.resolution import resolution_table, settlement_over_upper_load

    def with_tenths(path, first, per_tenth, w):
        d = _single(path, w, 1.5)
        rows = ["phase,load_fraction,settlement_peak_mm", "start,0.0,0.0"]
        rows += ["loading,%r,%r" % (0.1 * k, first * min(k, 3) / 3 + per_tenth * max(k - 3, 0)) for k in range(1, 11)]
        rows += ["unloading,%r,%r" % (1.0 - 0.1 * k, 0.5) for k in range(1, 11)]
        (path / "single_loading.csv").write_text("\n".join(rows) + "\n")
        return d
    control = with_tenths(tmp_path / "a", 0.12, 0.010, 0.19)
    column = with_tenths(tmp_path / "d", 0.03, 0.008, 0.086)
    assert settlement_over_upper_load(read_single_loading_tenths(control), 0.3) == pytest.approx(0.07)
    assert settlement_over_upper_load(read_single_loading_tenths(column), 0.3) == pytest.approx(0.056)
    t = resolution_table([("gave way", control, column)]).iloc[0]
    assert t["upper_column_against_control_pct"] == pytest.approx(-20.0)
    assert (t["w_tenth_control_mm"], t["w_tenth_column_mm"]) == (pytest.approx(0.04), pytest.approx(0.01))
    assert settlement_over_upper_load(read_single_loading_tenths(str(tmp_path / "a" / "single_loading.json")), 0.0) \
        == pytest.approx(0.19)
    # a run without its tenths gives no upper part, not a zero
    bare = _single(tmp_path / "b", 0.1, 1.2)
    assert read_single_loading_tenths(bare) is None and settlement_over_upper_load(None, 0.3) is None
    assert resolution_table([("bare", bare, column)]).iloc[0]["upper_column_against_control_pct"] is None
    assert resolution_table([("bare", bare, column)]).iloc[0]["w_tenth_control_mm"] is None


def _thread_run(scale, threads, rate, spc=10000):
    return {"scale": scale, "threads": threads, "steps_per_s": rate, "steps_per_cycle": spc,
            "particles": 100, "interactions": 150}


def test_bench_threads_amdahl_projection():
    """A two-thread speed-up of 1.5 means p = 2/3 by Amdahl's law, 16 threads at most 2.67x."""
    from validation.bench_threads import amdahl_fraction, amdahl_speedup, summarise
    assert amdahl_fraction(1.5) == pytest.approx(2.0 / 3.0)
    assert amdahl_speedup(2.0 / 3.0, 2) == pytest.approx(1.5)
    assert amdahl_speedup(2.0 / 3.0, 16) == pytest.approx(1.0 / (1.0 / 3.0 + 2.0 / 48.0))
    (row,) = summarise([_thread_run("paper", 1, 40.0), _thread_run("paper", 2, 60.0)], cores=16)
    assert row["speedup_2"] == pytest.approx(1.5)
    assert row["s_per_cycle_1"] == pytest.approx(250.0)
    assert row["h_1500_cycles_1"] == pytest.approx(1500 * 250.0 / 3600.0)
    assert row["h_1500_cycles_cores"] == pytest.approx(row["h_1500_cycles_1"] / row["speedup_cores"])


def test_bench_threads_needs_both_thread_counts():
    from validation.bench_threads import summarise
    with pytest.raises(ValueError, match="quick scene needs a run at 1 and at 2 threads"):
        summarise([_thread_run("quick", 1, 200.0)])
