"""analysis/: pure functions on synthetic input with known answers."""
import json
import math

import numpy as np
import pandas as pd
import pytest

from analysis import bulge, settlement, stress_ratio
from analysis.ensemble import ensemble
from analysis.tables import TABLE2_COLUMNS, TABLE3_COLUMNS, table2, table3
from gesc.config import load_config


def synthetic_encasement(r_mm=12.5, l_mm=250.0, top_mm=300.0, outward=lambda d: 0.0, spacing=1.5):
    rows = []
    depths = np.arange(spacing / 2, l_mm, spacing)
    k = 0
    for column, xc in enumerate((200.0, 300.0)):
        for side, sign in (("left", -1), ("right", 1)):
            for j, d in enumerate(depths):
                x0 = xc + sign * (r_mm + 0.75)
                y = top_mm - d
                rows.append({"cycle": 0, "id": k, "column": column, "side": side, "index": j, "x_mm": x0, "y_mm": y})
                rows.append({"cycle": 5, "id": k, "column": column, "side": side, "index": j,
                             "x_mm": x0 + sign * outward(d), "y_mm": y - 0.3})
                k += 1
    return pd.DataFrame(rows)


def test_zero_bulge_gives_r():
    prof = bulge.bulge_profile(synthetic_encasement(), 300.0, 10.0)
    assert np.allclose(prof["widening_mm"], 0.0)
    l0, re = bulge.fitted_equivalent_radius(prof, 12.5, 35.0, 250.0)
    assert l0 == pytest.approx(48.0245, rel=1e-4)
    assert re == pytest.approx(12.5, abs=1e-12)


def test_uniform_bulge_raises_the_radius_by_the_displacement():
    prof = bulge.bulge_profile(synthetic_encasement(outward=lambda d: 0.4), 300.0, 10.0)
    assert np.allclose(prof["left_mm"], 0.4) and np.allclose(prof["right_mm"], 0.4)
    _, re = bulge.fitted_equivalent_radius(prof, 12.5, 35.0, 250.0)
    # widening 0.8 mm over 0..l0, taken as 0 at the head: just under r + 0.4
    assert 12.5 + 0.35 < re <= 12.9


def test_maximum_bulge_depth_is_found():
    prof = bulge.bulge_profile(synthetic_encasement(outward=lambda d: np.exp(-((d - 40.0) / 15.0) ** 2)), 300.0, 10.0)
    mb, depth = bulge.maximum_bulge(prof)
    assert depth == pytest.approx(45.0) or depth == pytest.approx(35.0)
    assert mb == pytest.approx(2 * np.exp(-((depth - 40.0) / 15.0) ** 2), rel=0.05)


def test_control_case_has_no_profile():
    df = synthetic_encasement()
    with pytest.raises(ValueError, match="no left/right"):
        bulge.bulge_profile(df[df["side"] == "top"], 300.0, 10.0)


def history(n=50, w1=0.5, b=0.3, ratio=lambda k: 5 - 4 * np.exp(-k / 5.0)):
    k = np.arange(1, n + 1)
    return pd.DataFrame({"cycle": k, "settlement_peak_mm": w1 * k ** b, "settlement_residual_mm": 0.9 * w1 * k ** b,
                         "stress_ratio": ratio(k)})


def test_unloading_stress_ratio_is_the_decrements_from_the_peak():
    import pandas as pd
    h = pd.DataFrame({"pile_stress_kPa": [7.0, 8.0, 5.0], "soil_stress_kPa": [4.0, 4.5, 3.0],
                      "pile_stress_unloaded_kPa": [1.0, 2.0, 5.0], "soil_stress_unloaded_kPa": [1.0, 1.5, 3.0]})
    n = stress_ratio.unloading_stress_ratio(h)
    assert n[0] == pytest.approx(2.0) and n[1] == pytest.approx(2.0) and np.isnan(n[2])


def test_limit_stress_ratio_is_the_plateau():
    n, sd, used = stress_ratio.limit_stress_ratio(history())
    assert used == 10
    assert n == pytest.approx(5.0, abs=0.01) and sd < 0.01


def test_encasement_load_share_is_the_plateau_mean():
    h = history()
    h["encasement_load_share"] = np.where(h["cycle"] > 40, 0.3, 0.9)
    h.loc[h.index[-1], "encasement_load_share"] = np.nan      # a cycle without a column force
    assert stress_ratio.encasement_load_share(h) == pytest.approx(0.3)


def test_power_law_fit_and_extrapolation():
    w1, b, cov = settlement.power_law_fit(history())
    assert w1 == pytest.approx(0.5, rel=1e-9) and b == pytest.approx(0.3, rel=1e-9)
    w, lo, hi = settlement.extrapolate(w1, b, cov, 1500)
    assert w == pytest.approx(0.5 * 1500 ** 0.3, rel=1e-9) and lo <= w <= hi


def test_reduction_and_ensemble():
    assert settlement.reduction_vs_control(7.0, 10.0) == pytest.approx(30.0)
    ens = ensemble([{"case": "B", "seed": 1, "w_dem_mm": 1.0}, {"case": "B", "seed": 2, "w_dem_mm": 3.0}])
    assert ens.loc[0, "w_dem_mm"] == 2.0 and ens.loc[0, "w_dem_mm_sd"] == pytest.approx(np.sqrt(2))


def _summary(case, r, l, w, w_first, n, re=None):
    return {"case": case, "seed": 1, "r_mm": r, "l_mm": l, "w_dem_mm": w, "w_first_peak_mm": w_first,
            "n_limit": n, "n_limit_sd_over_cycles": 0.1, "re_mm": re if re is not None else float("nan")}


def test_tables_have_the_columns_and_m_from_control():
    cfg = load_config(scale="smoke")
    ens = ensemble([_summary("A", None, None, 4.0, 0.5, float("nan")),
                    _summary("D", 12.5, 250.0, 3.0, 0.4, 6.0, re=13.5)])
    t2 = table2(cfg, ens)
    assert list(t2.columns) == TABLE2_COLUMNS
    t3, meta = table3(cfg, ens)
    assert list(t3.columns) == TABLE3_COLUMNS
    # m from the control: A's 4.0 mm over its elastic settlement in the theory (the unreinforced
    # ground's w1 + w2 + w3), in each reading and route with its own m
    assert meta["m_method"] == "from_control"
    for m_key, terms_key, w1_key in (("m", "control_elastic_terms", "w1_numeric_m"),
                                     ("m_closed", "control_elastic_terms", "w1_closed_m"),
                                     ("m_as_printed", "control_elastic_terms_as_printed", "w1_closed_m")):
        ct = meta[terms_key]
        assert meta[m_key] * (ct[w1_key] + ct["w2_m"] + ct["w3_m"]) == pytest.approx(4.0e-3, rel=1e-9)
    assert meta["m"] != pytest.approx(8.0)          # not A's settlement over its own first peak
    ct = meta["control_elastic_terms"]              # and the m that gives A back through Eq 1
    assert meta["m_giving_back_the_control"] * ct["w1_numeric_m"] + ct["w2_m"] + ct["w3_m"] == pytest.approx(4.0e-3)
    a = t3[t3["case"] == "A"].iloc[0]
    assert a["w_elastic_theory_mm"] > 0
    d = t3[t3["case"] == "D"].iloc[0]
    assert d["w_theory_as_printed_mm"] > 0 and d["w_elastic_theory_mm"] > 0
    t = meta["terms"]["D"]
    assert d["w_theory_mm"] == pytest.approx((meta["m"] * t["w1_numeric_m"] + t["w2_m"] + t["w3_m"]) * 1e3)
    assert d["reduction_vs_A_pct"] == pytest.approx(25.0)
    assert d["w_theory_mm"] > 0 and d["w_priebe_mm"] == pytest.approx(4.0 / d["priebe_n0"])


def test_table2_reads_n_over_the_controls_own_reading():
    cfg = load_config(scale="smoke")
    ens = ensemble([_summary("A", None, None, 4.0, 0.5, 0.8), _summary("D", 12.5, 250.0, 3.0, 0.4, 1.2, re=13.5)])
    t2 = table2(cfg, ens).set_index("case")
    assert t2.loc["D", "n_dem_over_control"] == pytest.approx(1.5) and t2.loc["A", "n_dem_over_control"] == pytest.approx(1.0)
    ens = ensemble([_summary("A", None, None, 4.0, 0.5, float("nan")), _summary("D", 12.5, 250.0, 3.0, 0.4, 1.2, re=13.5)])
    assert np.isnan(table2(cfg, ens).set_index("case").loc["D", "n_dem_over_control"])


def test_loading_inertial_number():
    from analysis.settlement import loading_inertial_number
    # 1 mm over 0.29 m in 0.01 s: eps_dot = 0.3448 /s; d = 5 mm; sqrt(2650 / 5172) = 0.7158
    I = loading_inertial_number(1e-3, 0.01, 0.29, 5e-3, 2650.0, 5172.4)
    assert abs(I - (1e-3 / (0.29 * 0.01)) * 5e-3 * (2650.0 / 5172.4) ** 0.5) < 1e-15
    with pytest.raises(ValueError):
        loading_inertial_number(1e-3, 0.0, 0.29, 5e-3, 2650.0, 5172.4)


def test_a_run_still_going_is_read_only_on_request(tmp_path):
    from analysis.dem_io import IncompleteRun, read_history, read_history_so_far
    from gesc.dem_files import HISTORY_COLUMNS
    rows = pd.DataFrame({c: [1.0, 2.0, 3.0] for c in HISTORY_COLUMNS})
    rows["cycle"] = [1, 2, 3]
    rows.to_csv(tmp_path / "history.csv", index=False)
    with pytest.raises(IncompleteRun, match="no run.json"):
        read_history(str(tmp_path))                  # the study's reader refuses a run without run.json
    assert list(read_history_so_far(str(tmp_path))["cycle"]) == [1, 2, 3]
    rows["cycle"] = [1, 2, 4]                        # a gap: not a run's own record
    rows.to_csv(tmp_path / "history.csv", index=False)
    with pytest.raises(IncompleteRun, match="not 1, 2"):
        read_history_so_far(str(tmp_path))


def test_an_earlier_history_reads_the_added_columns_as_nan_and_a_missing_one_is_refused(tmp_path):
    from analysis.dem_io import IncompleteRun, read_history_so_far
    from gesc.dem_files import HISTORY_COLUMNS, HISTORY_COLUMNS_ADDED
    earlier = [c for c in HISTORY_COLUMNS if c not in HISTORY_COLUMNS_ADDED]
    rows = pd.DataFrame({c: [1.0, 2.0] for c in earlier})
    rows["cycle"] = [1, 2]
    rows.to_csv(tmp_path / "history.csv", index=False)
    h = read_history_so_far(str(tmp_path))
    assert all(h[c].isna().all() for c in HISTORY_COLUMNS_ADDED)
    rows.drop(columns=["soil_stress_kPa"]).to_csv(tmp_path / "history.csv", index=False)
    with pytest.raises(IncompleteRun, match="soil_stress_kPa"):
        read_history_so_far(str(tmp_path))


def _paper_cases():
    """cases.csv as the paper's own DEM numbers would fill it (A: more than every column case)."""
    from theory.paper_data import TABLE2, TABLE3
    rows = [{"case": "A", "r_mm": float("nan"), "l_mm": float("nan"), "w_dem_mm": 14.0, "n_limit": float("nan"),
             "max_bulge_depth_mm": float("nan")}]
    for case, (r, _, l, w, _, _) in sorted(TABLE3.items()):
        rows.append({"case": case, "r_mm": r, "l_mm": l, "w_dem_mm": w, "n_limit": TABLE2[case],
                     "max_bulge_depth_mm": 0.2 * l})
    return pd.DataFrame(rows)


def test_the_papers_own_numbers_show_every_trend():
    from analysis.trends import paper_trends
    trends = paper_trends(_paper_cases())
    assert len(trends) == 6 and all(t["holds"] for t in trends), trends
    assert "B 11.6, C 10.5, D 9.29" in [t for t in trends if t["trend"].startswith("settlement falls as r")][0][
        "evidence"]


def test_a_reversed_trend_is_reported_as_not_holding():
    from analysis.trends import paper_trends
    cases = _paper_cases()
    cases.loc[cases["case"] == "B", "w_dem_mm"] = 9.0        # B now settles less than C and D
    cases.loc[cases["case"] == "A", "w_dem_mm"] = 10.0       # and A less than B... than E
    cases.loc[cases["case"] == "E", "max_bulge_depth_mm"] = 120.0
    holds = {t["trend"]: t["holds"] for t in paper_trends(cases)}
    assert holds["settlement falls as r grows (l = 250 mm)"] is False
    assert holds["the control (no column) settles most"] is False
    assert holds["the largest bulge sits in the upper half of the column"] is False
    assert holds["settlement falls as l grows (r = 12.5 mm)"] is True


def test_logarithmic_law_is_recovered_from_cycles_two_on():
    n = np.arange(1, 41)
    w = 1.5 + 0.8 * np.log(n)
    w[0] = 9.0                              # the first cycle is not fitted
    a, c = settlement.logarithmic_fit(pd.DataFrame({"cycle": n, "settlement_peak_mm": w}))
    assert a == pytest.approx(1.5, rel=1e-9) and c == pytest.approx(0.8, rel=1e-9)


def test_the_extrapolation_curve_joins_the_run_and_reaches_1500():
    from analysis.figures import extrapolation_curve
    n, w = extrapolation_curve(10, 0.2, 0.5, 1500)
    assert n[0] == 10 and n[-1] == pytest.approx(1500) and w[0] == pytest.approx(0.2) and w[-1] == pytest.approx(0.5)
    b = np.log(w[1:] / w[:-1]) / np.log(n[1:] / n[:-1])
    assert np.allclose(b, b[0])                       # one power law
    assert len(extrapolation_curve(10, 0.2, float("nan"))[0]) == 0
    assert len(extrapolation_curve(1500, 0.2, 0.5, 1500)[0]) == 0


def test_fig7_draws_on_a_log_axis_to_1500(tmp_path):
    from analysis import figures
    h = pd.DataFrame({"cycle": np.arange(1, 11), "settlement_peak_mm": np.linspace(0.1, 0.2, 10)})
    slow = pd.DataFrame({"cycle": np.arange(1, 11), "settlement_peak_mm": np.linspace(0.1, 0.19, 10)})
    t3 = pd.DataFrame([{"case": "D", "w_dem_1500_mm": 0.6, "w_dem_1500_lo_mm": 0.5, "w_dem_1500_hi_mm": 0.7,
                        "w_dem_1500_band_lo_mm": 0.45, "w_dem_1500_band_hi_mm": 0.72}])
    calls = {}
    real = figures.plt.subplots

    def spy(*a, **k):
        fig, axes = real(*a, **k)
        calls["axes"] = axes
        return fig, axes
    figures.plt.subplots = spy
    try:
        figures.fig7_settlement({"A": h, "D": h}, str(tmp_path / "f.png"), t3, slower={"D": slow})
    finally:
        figures.plt.subplots = real
    top, own = calls["axes"][0][0], calls["axes"][1][0]
    for ax in (top, own):
        assert ax.get_xscale() == "log" and ax.get_xlim()[1] >= 1500
        xs = [x for line in ax.get_lines() for x in line.get_xdata()]
        assert max(xs) == pytest.approx(1500)
    # the paper's star above, not on our scale; the rate band's run and its 1500-cycle bar below
    assert any(line.get_marker() == "*" for line in top.get_lines())
    assert not any(line.get_marker() == "*" for line in own.get_lines())
    dotted = [line for line in own.get_lines() if line.get_linestyle() == ":"]
    assert len(dotted) == 1 and list(dotted[0].get_ydata()) == list(slow["settlement_peak_mm"])
    assert any(list(line.get_ydata()) == [0.45, 0.72] for line in own.get_lines())
    assert (tmp_path / "f.png").exists()


def test_the_bulge_between_two_state_dumps_reads_the_membranes_discs():
    from analysis.bulge import bulge_profile, encasement_from_states
    info = {"height_mm": 330.0, "cushion_thickness_mm": 30.0, "column_length_mm": 250.0, "sand_radius_mm": [2.0, 4.0],
            "column_x_mm": [100.0]}
    # a path down the left (x 85), along the bottom (y 48) and up the right (x 115), and a sand disc
    ids = list(range(7))
    x = [85.0, 85.0, 85.0, 100.0, 115.0, 115.0, 115.0]
    y = [250.0, 150.0, 60.0, 48.0, 60.0, 150.0, 250.0]
    discs = pd.DataFrame({"id": ids + [9], "material": ["aggregate"] * 7 + ["sand"], "x_mm": x + [50.0],
                          "y_mm": y + [200.0], "r_mm": [3.0] * 8})
    springs = pd.DataFrame({"id1": ids[:-2], "id2": ids[2:], "kind": ["spring"] * 5})
    after = discs.assign(x_mm=[x_ - 0.1 if x_ < 100 else (x_ + 0.1 if x_ > 100 else x_) for x_ in x] + [50.0])
    rows = encasement_from_states((discs, springs, info), (after, springs, info))
    assert set(rows["id"]) == set(ids)                       # the sand disc is no part of it
    first = rows[rows["cycle"] == 0].set_index("id")
    assert list(first.loc[[0, 1, 2], "side"]) == ["left"] * 3 and first.loc[3, "side"] == "bottom"
    assert list(first.loc[[4, 5, 6], "side"]) == ["right"] * 3
    profile = bulge_profile(rows, 300.0, 10.0)
    assert profile["widening_mm"].max() == pytest.approx(0.2)   # 0.1 mm outward on each side


def _write_run(run_dir, peaks, steps, dt, format_version=3):
    from gesc.dem_files import HISTORY_COLUMNS
    run_dir.mkdir(parents=True)
    (run_dir / "run.json").write_text(json.dumps({"complete": True, "cycles": len(peaks), "steps_per_cycle": steps,
                                                  "dt_s": dt, "format_version": format_version}))
    rows = [{c: 0.0 for c in HISTORY_COLUMNS} for _ in peaks]
    for k, (r, w) in enumerate(zip(rows, peaks, strict=True)):
        r.update(cycle=k + 1, settlement_peak_mm=w)
    pd.DataFrame(rows, columns=HISTORY_COLUMNS).to_csv(run_dir / "history.csv", index=False)


def test_the_rate_band_sets_the_slower_run_beside_the_run_and_bounds_both(tmp_path):
    from analysis.case_summary import extrapolation, rate_band
    from analysis.dem_io import read_history
    peaks = [0.100 * (k + 1) ** 0.05 for k in range(10)]
    slow = [0.101 * (k + 1) ** 0.03 for k in range(10)]
    _write_run(tmp_path / "run", peaks, 2000, 3e-5)
    _write_run(tmp_path / "slow", slow, 4000, 3e-5)
    out = dict(extrapolation(read_history(str(tmp_path / "run"))), cycles=10)
    rate_band(out, str(tmp_path / "slow"))
    assert out["cycle_model_time_2T_s"] == pytest.approx(0.12)
    assert out["w_dem_2T_mm"] == pytest.approx(slow[-1])
    assert out["accumulated_2T_mm"] == pytest.approx(slow[-1] - slow[0])
    ext_slow = extrapolation(read_history(str(tmp_path / "slow")))
    assert out["w_1500_2T_mm"] == pytest.approx(ext_slow["w_1500_mm"])
    # the band is the envelope of both rates' ranges: the slower law is flatter, so it sets the bottom
    assert out["w_1500_band_lo_mm"] == pytest.approx(min(out["w_1500_lo_mm"], ext_slow["w_1500_lo_mm"]))
    assert out["w_1500_band_hi_mm"] == pytest.approx(max(out["w_1500_hi_mm"], ext_slow["w_1500_hi_mm"]))
    assert out["w_1500_band_lo_mm"] == pytest.approx(ext_slow["w_1500_lo_mm"])
    assert ext_slow["w_1500_lo_mm"] < out["w_1500_lo_mm"]
    # a slower run of another length is refused, not mixed in
    _write_run(tmp_path / "short", slow[:5], 4000, 3e-5)
    with pytest.raises(ValueError, match="5 cycles"):
        rate_band(dict(out), str(tmp_path / "short"))


def test_branch_stress_ratios_read_each_half_of_the_load_near_the_peak():
    """Cycles whose head stresses follow the load with one n on the way up and another on the way
    down (the soil's stress the plate force over 300 N/kPa, the column's from where the cycle
    before ended) give those back, over the upper half of the load and, with the history's
    stresses at each cycle's end, over the lower half; the first cycle's lower loading is NaN."""
    import math

    import pandas as pd
    rows, ends, start = [], [], 2.0
    for cycle, (n_up, n_down) in ((1, (1.5, 1.9)), (2, (1.2, 2.4)), (3, (1.7, 1.7))):
        marks = 32
        peak_pile = start + n_up * 1500.0 / 300.0
        for j in range(1, marks + 1):
            f = 1500.0 * math.sin(math.pi * j / marks)
            pile = start + n_up * f / 300.0 if j <= marks // 2 else peak_pile - n_down * (1500.0 - f) / 300.0
            rows.append({"cycle": cycle, "step_in_cycle": 100 * j, "phase": j / marks, "plate_force_N": f,
                         "settlement_mm": 0.0, "pile_stress_kPa": pile, "soil_stress_kPa": 1.0 + f / 300.0})
        start = peak_pile - n_down * 1500.0 / 300.0
        ends.append({"cycle": cycle, "pile_stress_unloaded_kPa": start, "soil_stress_unloaded_kPa": 1.0})
    fine = pd.DataFrame(rows)
    t = stress_ratio.branch_stress_ratios(fine)
    assert list(t["cycle"]) == [1, 2, 3] and "n_loading_lower" not in t
    assert t["n_loading"].tolist() == pytest.approx([1.5, 1.2, 1.7], rel=1e-9)
    assert t["n_unloading"].tolist() == pytest.approx([1.9, 2.4, 1.7], rel=1e-9)
    assert (t["loading_from_N"] >= 750.0).all() and (t["unloading_to_N"] <= 750.0).all()
    assert t["loading_from_N"].iloc[0] < 1100.0      # from about half the load, not next to the peak
    t = stress_ratio.branch_stress_ratios(fine, pd.DataFrame(ends))
    assert np.isnan(t["n_loading_lower"].iloc[0])
    assert t["n_loading_lower"].iloc[1:].tolist() == pytest.approx([1.2, 1.7], rel=1e-9)
    assert t["n_unloading_lower"].tolist() == pytest.approx([1.9, 2.4, 1.7], rel=1e-9)


def test_tangent_stress_ratio_by_tenth_reads_each_tenth_up_and_down():
    """A single loading whose column takes 2.0 times the soil's increment over the first five tenths
    and 1.5 times over the last five, and gives back 1.8 times on every tenth down, gives those back."""
    rows = [{"phase": "start", "load_fraction": 0.0, "pile_stress_kPa": 1.0, "soil_stress_kPa": 1.0}]
    pile, soil = 1.0, 1.0
    for k in range(1, 11):
        soil += 0.5
        pile += (2.0 if k <= 5 else 1.5) * 0.5
        rows.append({"phase": "loading", "load_fraction": k / 10, "pile_stress_kPa": pile, "soil_stress_kPa": soil})
    for k in range(9, -1, -1):
        soil -= 0.5
        pile -= 1.8 * 0.5
        rows.append({"phase": "unloading", "load_fraction": k / 10, "pile_stress_kPa": pile, "soil_stress_kPa": soil})
    t = stress_ratio.tangent_stress_ratio_by_tenth(pd.DataFrame(rows))
    up, down = t[t["phase"] == "loading"], t[t["phase"] == "unloading"]
    assert up["load_fraction"].tolist() == pytest.approx([k / 10 for k in range(1, 11)])
    assert up["n_tangent"].tolist() == pytest.approx([2.0] * 5 + [1.5] * 5)
    assert down["load_fraction"].tolist() == pytest.approx([k / 10 for k in range(9, -1, -1)])
    assert down["n_tangent"].tolist() == pytest.approx([1.8] * 10)
    with pytest.raises(ValueError, match="at rest"):
        stress_ratio.tangent_stress_ratio_by_tenth(pd.DataFrame(rows[1:]))


def test_hoop_tie_pressure_is_the_ties_tension_over_the_columns_sides():
    """Two ties in tension (10 N and 30 N, one inclined) and one in compression (-4 N) over one
    column 250 mm long and 1 m deep: (10 + 30 - 4) N / 0.25 m2 = 0.144 kPa."""
    rows = []
    for tension, lx, ly in ((10.0, 25.0, 0.0), (30.0, 24.0, 7.0), (-4.0, -25.0, 0.0)):
        L = math.hypot(lx, ly)
        # the force on body 2 pulls it back towards body 1 in tension
        rows.append({"id1": 1, "id2": 2, "kind": "tie", "fx_N": -tension * lx / L, "fy_N": -tension * ly / L,
                     "lx_mm": lx, "ly_mm": ly})
    rows.append({"id1": 3, "id2": 4, "kind": "spring", "fx_N": -50.0, "fy_N": 0.0, "lx_mm": 10.0, "ly_mm": 0.0})
    info = {"column_x_mm": [300.0], "column_length_mm": 250.0, "out_of_plane_thickness_mm": 1000.0}
    p, n, compressed = bulge.hoop_tie_pressure(pd.DataFrame(rows), info)
    assert p == pytest.approx(0.144) and n == 3 and compressed == 1
    assert np.isnan(bulge.hoop_tie_pressure(pd.DataFrame(rows[3:]), info)[0])
