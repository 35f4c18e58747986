"""The staged load cycle's schedule and rest criterion (gesc/staged_loading.py), without YADE."""
import math
import os

import pytest

from gesc import staged_loading as sl
from gesc.config import ConfigError, load_config
from tests.conftest import REPO


def test_levels_sample_the_half_sine_and_end_at_zero():
    levels = sl.cycle_levels(1500.0, 4)
    assert len(levels) == 8
    for j, f in enumerate(levels, start=1):
        assert f == pytest.approx(1500.0 * math.sin(math.pi * j / 8), abs=1e-9)
    assert levels[sl.peak_level_index(4)] == 1500.0 and max(levels) == 1500.0
    assert levels[-1] == 0.0
    assert sl.cycle_levels(1000.0, 1) == [1000.0, 0.0]


def test_levels_refuse_a_count_below_one():
    with pytest.raises(ValueError, match="levels_per_half_cycle"):
        sl.cycle_levels(1500.0, 0)


def test_at_rest_needs_both_a_still_plate_and_a_small_unbalanced_force():
    assert sl.at_rest(0.0005, 0.005, 0.001, 0.01)
    assert sl.at_rest(-0.0005, 0.005, 0.001, 0.01)        # a rebound counts like a settlement
    assert not sl.at_rest(0.002, 0.005, 0.001, 0.01)
    assert not sl.at_rest(-0.002, 0.005, 0.001, 0.01)
    assert not sl.at_rest(0.0005, 0.02, 0.001, 0.01)


def test_the_rest_tolerance_is_absolute_or_a_fraction_of_the_levels_own_settlement_with_a_floor():
    assert sl.rest_tolerance_mm(0.5, 0.001, 0.0) == 0.001              # absolute: the level size does not count
    assert sl.rest_tolerance_mm(0.5, 0.0001, 0.01) == pytest.approx(0.005)
    assert sl.rest_tolerance_mm(-0.2, 0.0001, 0.01) == pytest.approx(0.002)     # a rebound's own size
    assert sl.rest_tolerance_mm(0.001, 0.0001, 0.01) == 0.0001         # a level that hardly moves: the floor
    # the point of it: a level half the size gets half the tolerance
    assert sl.rest_tolerance_mm(0.1, 1e-6, 0.01) == pytest.approx(sl.rest_tolerance_mm(0.2, 1e-6, 0.01) / 2)


def _with_dem(tmp_path, **dem):
    import yaml
    cfg = yaml.safe_load(open(os.path.join(REPO, "config.yaml")))
    for k, v in dem.items():
        if isinstance(v, dict):
            cfg["dem"][k].update(v)
        else:
            cfg["dem"][k] = v
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return str(path)


def test_bad_staged_settings_are_refused_by_name(tmp_path):
    with pytest.raises(ConfigError, match="loading_protocol"):
        load_config(_with_dem(tmp_path, loading_protocol="stepwise"), "smoke")
    with pytest.raises(ConfigError, match="levels_per_half_cycle"):
        load_config(_with_dem(tmp_path, staged_loading={"levels_per_half_cycle": 0}), "smoke")
    with pytest.raises(ConfigError, match="rest_fraction"):
        load_config(_with_dem(tmp_path, staged_loading={"rest_fraction": 0.9}), "smoke")
    with pytest.raises(ConfigError, match="max_steps_per_level"):
        load_config(_with_dem(tmp_path, staged_loading={"window_steps": 5000, "max_steps_per_level": 1000}), "smoke")


def test_the_default_protocol_is_continuous():
    assert load_config(None, "quick")["dem"]["loading_protocol"] == "continuous"


def test_settings_on_the_command_line_have_the_last_word_and_are_validated():
    cfg = load_config(None, "smoke", settings=["dem.loading_protocol=staged",
                                               "dem.staged_loading.rest_settlement_mm=0.002",
                                               "dem.steps_per_cycle=800"])     # a key the scale sets itself
    assert cfg["dem"]["loading_protocol"] == "staged"
    assert cfg["dem"]["staged_loading"]["rest_settlement_mm"] == 0.002
    assert cfg["dem"]["staged_loading"]["levels_per_half_cycle"] == 4        # the rest of the block stays
    assert cfg["dem"]["steps_per_cycle"] == 800
    with pytest.raises(ConfigError, match="rest_settlement_mm"):
        load_config(None, "smoke", settings=["dem.staged_loading.rest_settlement_mm=-1"])
    # 1e-9 is a number on the command line (plain YAML 1.1 would read a string); words stay words
    assert load_config(None, "smoke", settings=["dem.staged_loading.rest_settlement_mm=1e-9"])[
        "dem"]["staged_loading"]["rest_settlement_mm"] == 1e-9
    with pytest.raises(ConfigError, match="loading_protocol"):
        load_config(None, "smoke", settings=["dem.loading_protocol=fast"])
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        load_config(None, "smoke", settings=["dem.loading_protocol"])
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        load_config(None, "smoke", settings=["dem..x=1"])


def test_the_protocol_is_required_and_staged_needs_its_block(tmp_path):
    import yaml
    cfg = yaml.safe_load(open(os.path.join(REPO, "config.yaml")))
    del cfg["dem"]["staged_loading"]
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(cfg))
    assert load_config(str(path), "smoke")["dem"]["loading_protocol"] == "continuous"   # continuous: not needed
    cfg["dem"]["loading_protocol"] = "staged"
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError, match="needs the `dem.staged_loading` block"):
        load_config(str(path), "smoke")
    del cfg["dem"]["loading_protocol"]
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError, match="loading_protocol"):
        load_config(str(path), "smoke")
