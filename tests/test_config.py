"""config.yaml and its validation: the shipped config is valid; bad values are refused early."""
import copy
import os
from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml

from gesc.config import (ConfigError, effective_config, for_case, load_config, read_yaml, unresolved_cases,
                         validate_config)
from tests.conftest import REPO, copy_workflow, run, snakemake_exe

BASE = read_yaml(os.path.join(REPO, "config.yaml"))


def test_shipped_config_is_valid_at_every_scale():
    for scale in BASE["scales"]:
        eff = load_config(scale=scale)
        assert eff["scale"] == scale
        subset = BASE["scales"][scale].get("cases")
        if subset:      # a check scale (`long`) runs the cases it names, exactly
            assert sorted(eff["cases"]) == sorted(subset)
    for scale in ("smoke", "quick", "paper"):     # the study scales run every case of Table 1
        assert set(load_config(scale=scale)["cases"]) >= {"A", "B", "C", "D", "E", "F"}


def test_paper_values_are_in_the_config():
    eff = load_config(scale="paper")
    assert eff["model"]["width_mm"] == 600 and eff["model"]["height_mm"] == 330
    assert eff["model"]["cushion_thickness_mm"] == 30 and eff["model"]["underlying_layer_thickness_mm"] == 80
    assert eff["plate"]["width_mm"] == 290
    assert eff["packing"]["particle_count"] == 22286
    assert eff["load"] == {"waveform": "half_sine", "peak_load_N": 1500.0, "frequency_Hz": 1.0, "cycles": 1500}
    s, a = eff["materials"]["sand"], eff["materials"]["aggregate"]
    assert (s["youngs_modulus_MPa"], s["poisson_ratio"]) == (10.0, 0.3)
    assert (a["youngs_modulus_MPa"], a["poisson_ratio"], a["friction_angle_deg"]) == (30.0, 0.25, 35.0)
    assert (eff["theory"]["beta_R"], eff["theory"]["xi_R"], eff["theory"]["lambda"]) == (0.65, 0.65, 0.75)
    geo = {k: (c["column_radius_mm"], c["column_length_mm"]) for k, c in eff["cases"].items()}
    assert geo == {"A": (None, None), "B": (7.5, 250), "C": (10, 250), "D": (12.5, 250),
                   "E": (12.5, 150), "F": (12.5, 200)}


def test_scale_overrides_only_what_it_sets():
    smoke = effective_config(BASE, "smoke")
    assert smoke["packing"]["particle_count"] == BASE["scales"]["smoke"]["packing"]["particle_count"]
    assert smoke["packing"]["min_area_fraction"] == BASE["packing"]["min_area_fraction"]
    assert smoke["packing"]["aggregate_radius_max_mm"] == BASE["scales"]["smoke"]["packing"]["aggregate_radius_max_mm"]
    assert smoke["materials"] == BASE["materials"]


def test_every_scale_resolves_the_narrowest_column():
    for scale in BASE["scales"]:
        assert unresolved_cases(load_config(scale=scale)) == []


def test_a_case_G_is_a_config_edit():
    cfg = copy.deepcopy(BASE)
    cfg["cases"]["G"] = {"column_radius_mm": 11.0, "column_length_mm": 220.0}
    assert "G" in validate_config(cfg)["cases"]


def _set(cfg, dotted, value):
    keys = dotted.split(".")
    node = cfg
    for k in keys[:-1]:
        node = node[k]
    if value is DELETE:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value


DELETE = object()

# (what is wrong, dotted key set, value, text the message must contain)
BAD = [
    ("wrong type", "load.peak_load_N", "1500 N", "load.peak_load_N"),
    ("out of range", "materials.sand.poisson_ratio", 0.5, "materials.sand.poisson_ratio"),
    ("negative size", "model.width_mm", -600.0, "model.width_mm"),
    ("theory constant out of the paper's range", "theory.beta_R", 1.5, "theory.beta_R"),
    ("unknown key (typo)", "plate.widht_mm", 290.0, "widht_mm"),
    ("missing key", "load.cycles", DELETE, "cycles"),
    ("bad enum", "theory.cyclic_ratio_m", "guess", "theory.cyclic_ratio_m"),
    ("scale that does not exist", "scale", "huge", "scale"),
    ("column longer than the depth below the cushion", "cases.B.column_length_mm", 320.0, "cases.B.column_length_mm"),
    ("column wider than the plate", "cases.D.column_radius_mm", 150.0, "cases.D.column_radius_mm"),
    ("column wider than the spacing", "columns.spacing_mm", 20.0, "columns.spacing_mm"),
    ("row of columns wider than the plate", "columns.count_under_plate", 5, "columns.spacing_mm"),
    ("particle count does not fit the box", "packing.particle_count", 40000, "packing.particle_count"),
    ("particle count too small to fill the box", "packing.particle_count", 9000, "packing.particle_count"),
    ("gradation min above max", "packing.sand_radius_min_mm", 2.5, "packing.sand_radius_min_mm"),
    ("half a column", "cases.C.column_length_mm", None, "cases.C.column_radius_mm"),
    ("record cycle beyond the last", "dem.fine_record_cycles", [2000], "dem.fine_record_cycles"),
    ("seed of the wrong type", "seeds", ["one"], "seeds"),
    ("calibration start outside the search bounds", "materials.aggregate.calibration_start.kn_N_per_m", 1.0e+12,
     "materials.aggregate.calibration_start.kn_N_per_m"),
    ("unknown key of the calibration start", "materials.sand.calibration_start.kn", 1.0e+7, "kn"),
    ("negative rolling friction", "materials.sand.rolling_friction", -0.1, "materials.sand.rolling_friction"),
    ("rolling friction missing", "materials.aggregate.rolling_friction", DELETE, "rolling_friction"),
    ("stress band longer than the shortest column", "dem.stress_band_mm", 200.0, "dem.stress_band_mm"),
    ("stress band of zero height", "dem.stress_band_mm", 0.0, "dem.stress_band_mm"),
    ("unknown source of the steps per cycle", "dem.steps_per_cycle_source", "guess", "dem.steps_per_cycle_source"),
    ("search candidates not each twice the one before", "dem.step_calibration.candidates_s",
     [0.1, 0.3, 0.6], "dem.step_calibration.candidates_s"),
    ("search tolerance out of range", "dem.step_calibration.tolerance", 0.9, "dem.step_calibration.tolerance"),
    ("a case's own J below zero", "cases.D.encasement", {"tensile_stiffness_kN_per_m": -3.0},
     "cases.D.encasement.tensile_stiffness_kN_per_m"),
    ("a case's own aggregate key (calibrated once per study)", "cases.D.encasement", {"youngs_modulus_MPa": 60.0},
     "youngs_modulus_MPa"),
]


def test_a_case_entry_sets_its_own_encasement_and_nothing_else():
    cfg = copy.deepcopy(BASE)
    cfg["cases"]["J3"] = {"column_radius_mm": 12.5, "column_length_mm": 250.0,
                          "encasement": {"tensile_stiffness_kN_per_m": 3.0}}
    eff = validate_config(cfg)
    own, d = for_case(eff, "J3"), for_case(eff, "D")
    assert own["materials"]["encasement"]["tensile_stiffness_kN_per_m"] == 3.0
    assert d["materials"]["encasement"]["tensile_stiffness_kN_per_m"] == \
        BASE["materials"]["encasement"]["tensile_stiffness_kN_per_m"] != 3.0
    assert eff["materials"]["encasement"]["tensile_stiffness_kN_per_m"] != 3.0     # the study's own is kept
    for key in eff["materials"]["encasement"]:
        if key != "tensile_stiffness_kN_per_m":
            assert own["materials"]["encasement"][key] == d["materials"]["encasement"][key]
    assert own["materials"]["sand"] == d["materials"]["sand"] and own["dem"] == d["dem"]


@pytest.mark.parametrize("consolidation, build, expansion, named", [
    ("frictionless", "material_swap", 0.02, "columns.installation_expansion"),
    ("none", "encased_membrane", 0.002, "columns.consolidation"),
    ("frictionless", "encased_grains", 0.002, "columns.build"),
])
def test_a_column_is_compacted_at_installation_only_when_consolidated(consolidation, build, expansion, named):
    cfg = copy.deepcopy(BASE)
    cfg["columns"].update(consolidation=consolidation, build=build, installation_expansion=expansion)
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert "columns.installation_expansion" in str(err.value) and named in str(err.value), str(err.value)
    cfg["columns"].update(consolidation="frictionless", build="encased_membrane", installation_expansion=0.002)
    assert validate_config(cfg)["columns"]["installation_expansion"] == 0.002


def test_hoop_ties_need_a_membrane():
    cfg = copy.deepcopy(BASE)
    cfg["columns"].update(build="encased_grains", hoop="ties")
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert "columns.hoop" in str(err.value) and "encased_membrane" in str(err.value), str(err.value)
    cfg["columns"]["build"] = "encased_membrane"
    assert validate_config(cfg)["columns"]["hoop"] == "ties"


def _bad_config(dotted, value):
    cfg = copy.deepcopy(BASE)
    cfg["scale"] = "paper"     # the scale whose keys the top level sets (no override hides them)
    cfg["scales"]["paper"] = {}
    _set(cfg, dotted, value)
    return cfg


@pytest.mark.parametrize("what,key,value,named", BAD, ids=[b[0] for b in BAD])
def test_loader_refuses_bad_config_naming_the_key(what, key, value, named):
    with pytest.raises(ConfigError) as err:
        validate_config(_bad_config(key, value))
    assert named in str(err.value), "expected %r in: %s" % (named, err.value)


# The loader's test above refuses every entry of BAD; `snakemake -n` is run on one of each kind of
# check (the schema's type, key and enum checks, the scale, a geometric and a case-entry check):
# the Snakefile calls the same validate_config before anything else, so these show that its
# refusal reaches the user through Snakemake before any job; all 29 cost a minute of the suite.
DRY_RUN_BAD = [b for b in BAD if b[0] in {
    "wrong type", "unknown key (typo)", "missing key", "bad enum", "scale that does not exist",
    "column longer than the depth below the cushion", "particle count does not fit the box",
    "a case's own J below zero"}]
assert len(DRY_RUN_BAD) == 8, "a name of DRY_RUN_BAD is no longer one of BAD's"


@pytest.fixture(scope="module")
def bad_config_dry_runs(request, tmp_path_factory):
    """{what: (workflow copy, result)}: `snakemake -n` on each bad config of the tests selected below,
    run side by side, one per core (each is a second or two of Snakemake's start-up)."""
    selected = {item.callspec.params["what"] for item in request.session.items
                if getattr(item, "originalname", None) == "test_snakemake_refuses_bad_config_before_any_job"}
    works = {}
    for what, key, value, _ in DRY_RUN_BAD:
        if what in selected:
            works[what] = copy_workflow(str(tmp_path_factory.mktemp("bad_config")))
            with open(os.path.join(works[what], "config.yaml"), "w") as fh:
                yaml.safe_dump(_bad_config(key, value), fh)

    def dry_run(work):
        try:
            return run([snakemake_exe(), "-n", "--cores", "1"], cwd=work, timeout=120)
        except Exception as err:        # (a timeout): that test's failure, not the others'
            return err

    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        results = list(pool.map(dry_run, works.values()))
    return {what: (works[what], res) for what, res in zip(works, results, strict=True)}


@pytest.mark.subprocess
@pytest.mark.parametrize("what,key,value,named", DRY_RUN_BAD, ids=[b[0] for b in DRY_RUN_BAD])
def test_snakemake_refuses_bad_config_before_any_job(bad_config_dry_runs, what, key, value, named):
    work, res = bad_config_dry_runs[what]
    if isinstance(res, Exception):
        raise res
    out = res.stdout + res.stderr
    assert res.returncode != 0, "snakemake accepted a bad config (%s):\n%s" % (what, out[-2000:])
    assert named in out, "expected %r in snakemake's message:\n%s" % (named, out[-3000:])
    assert not os.path.exists(os.path.join(work, "results", "theory")), "a job ran before the config was refused"


@pytest.mark.subprocess
def test_dry_run_of_the_shipped_workflow(tmp_path):
    work = copy_workflow(str(tmp_path))
    res = run([snakemake_exe(), "-n", "--cores", "1"], cwd=work, timeout=120)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]


def test_a_setting_reaches_a_section_no_scale_may_override():
    # materials is not a scale's to override: --set merges it into the file's own section
    cfg = load_config(None, "quick", settings=["materials.encasement.tensile_stiffness_kN_per_m=300"])
    assert cfg["materials"]["encasement"]["tensile_stiffness_kN_per_m"] == 300
    assert load_config(None, "quick")["materials"]["encasement"]["tensile_stiffness_kN_per_m"] == 30.0
    with pytest.raises(ConfigError, match="tensile_stiffness_kN_per_m"):
        load_config(None, "quick", settings=["materials.encasement.tensile_stiffness_kN_per_m=-1"])


def _variants():
    folder = os.path.join(REPO, "configs", "variants")
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml"))


def test_every_model_variant_is_valid_at_every_scale_and_has_its_own_results():
    from gesc.config import DEFAULT_VARIANT, results_dir
    names = _variants()
    assert DEFAULT_VARIANT in names and "paper_regime" in names
    seen = {}
    for name in names:
        over = read_yaml(os.path.join(REPO, "configs", "variants", name + ".yaml"))
        assert over["model_variant"] == name, "configs/variants/%s.yaml names itself %r" % (name, over["model_variant"])
        for scale in BASE["scales"]:
            eff = load_config(scale=scale, overrides=over)
            where = results_dir(eff)
            assert where not in seen, "%s and %s write to %s" % (name, seen.get(where), where)
            seen[where] = name
    assert results_dir(load_config(scale="quick")) == "results/quick"     # the default keeps its place


def test_the_paper_regime_variant_pours_its_ground_with_friction_under_the_default_calibration():
    over = read_yaml(os.path.join(REPO, "configs", "variants", "paper_regime.yaml"))
    eff = load_config(scale="quick", overrides=over)
    assert eff["packing"]["deposit"] == "frictional"
    assert eff["calibration"].get("sample_preparation", "frictionless") == "frictionless"
    assert eff["materials"] == load_config(scale="quick")["materials"]


def test_a_bad_model_variant_name_is_refused():
    with pytest.raises(ConfigError, match="model_variant"):
        load_config(scale="quick", overrides={"model_variant": "Paper Regime"})


def test_the_rate_band_is_every_case_none_or_the_cases_named():
    from gesc.config import rate_band_cases
    assert rate_band_cases(load_config(scale="quick")) == ["A", "D"]                  # the shipped default
    assert rate_band_cases(load_config(scale="quick", settings=["dem.rate_band=true"])) == ["A", "B", "C", "D", "E", "F"]
    assert rate_band_cases(load_config(scale="quick", settings=["dem.rate_band=[A, D]"])) == ["A", "D"]
    assert rate_band_cases(load_config(scale="quick", settings=["dem.rate_band=false"])) == []
    assert rate_band_cases(load_config(scale="long", settings=["dem.rate_band=[A, B]"])) == ["A"]   # long runs A, D
    with pytest.raises(ConfigError, match="dem.rate_band.*'Q'"):
        load_config(scale="quick", settings=["dem.rate_band=[A, Q]"])


def test_a_variants_model_settings_are_given_to_the_scripts_and_the_workflows_keys_are_not(capsys):
    from gesc import where
    assert where.model_settings({"model_variant": "x", "dem": {"rate_band": ["A"], "threads": 2},
                                 "packing": {"deposit": "frictional", "seeds_used": [1, 2]}}) == [
        "dem.threads=2", 'packing.deposit="frictional"', "packing.seeds_used=[1,2]"]
    where.main(["--sets", "configs/variants/paper_regime.yaml"])
    args = capsys.readouterr().out.strip()
    assert args == ("--set dem.cycle_model_time_s=0.135 --set 'dem.steps_per_cycle_source=\"model_time\"'"
                    " --set 'packing.deposit=\"frictional\"'")
    # read back as the scripts read --set: the values keep their types
    from gesc.config import parse_settings
    import shlex
    settings = [a for a in shlex.split(args) if a != "--set"]
    assert parse_settings(settings) == {"dem": {"cycle_model_time_s": 0.135, "steps_per_cycle_source": "model_time"},
                                           "packing": {"deposit": "frictional"}}
    where.main(["configs/variants/paper_regime.yaml"])
    assert capsys.readouterr().out.strip() == os.path.join("results", "paper_regime", "quick")


def test_every_column_build_of_the_schema_is_one_function_of_the_table():
    # yade_scripts/column_builds.py's BUILDS names every build the schema allows, one function each
    # (read from the source: the module needs YADE)
    import ast
    tree = ast.parse(open(os.path.join(REPO, "yade_scripts", "column_builds.py")).read())
    table = next(n.value for n in tree.body if isinstance(n, ast.Assign)
                 and any(isinstance(t, ast.Name) and t.id == "BUILDS" for t in n.targets))
    builds = {k.value: v.id for k, v in zip(table.keys, table.values, strict=True)}
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    schema = read_yaml(os.path.join(REPO, "schemas", "config.schema.yaml"))
    assert set(builds) == set(schema["$defs"]["columns"]["properties"]["build"]["enum"])
    assert all(name in functions for name in builds.values()), builds
