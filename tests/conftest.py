import csv
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPO)

DEBIAN_PYTHON = "/usr/bin/python3"

# ----------------------------------------------------------------------------- the `dem` marker
# `dem`: the test runs YADE or Snakemake jobs (not a dry run): a module's `pytestmark` or a test's
# @pytest.mark.dem, and here every test using a fixture below (directly or through another
# fixture). `make test-fast` runs the others (`pytest -m "not dem"`). run() below refuses a yade
# or a Snakemake job in a test not marked dem, so a missing mark fails instead of slowing the fast
# tests down.
DEM_FIXTURES = {"smoke_packing", "smoke_biaxial", "smoke_study"}
# `subprocess`: no YADE, but a Snakemake dry run or Debian's Python in a subprocess (seconds each):
# in `make test`, not in `make test-fast` (-m "not dem and not subprocess"); @pytest.mark.subprocess,
# and here every test using a fixture below
SUBPROCESS_FIXTURES = {"bad_config_dry_runs"}
_DEM_ALLOWED = "GESC_TEST_DEM_ALLOWED"     # "1" in a dem test, "0" in another, unset outside pytest


# the marks dem and subprocess are registered in pyproject.toml (--strict-markers)


@pytest.hookimpl(tryfirst=True)      # before -m deselects by mark
def pytest_collection_modifyitems(config, items):
    for item in items:
        fixtures = set(getattr(item, "fixturenames", ()))
        if DEM_FIXTURES & fixtures:
            item.add_marker(pytest.mark.dem)
        elif SUBPROCESS_FIXTURES & fixtures:
            item.add_marker(pytest.mark.subprocess)


@pytest.hookimpl(tryfirst=True)      # before the test's fixtures are set up
def pytest_runtest_setup(item):
    os.environ[_DEM_ALLOWED] = "1" if item.get_closest_marker("dem") else "0"


@pytest.fixture(scope="session")
def repo():
    return REPO


def snakemake_exe():
    exe = os.path.join(os.path.dirname(sys.executable), "snakemake")
    return exe if os.path.exists(exe) else shutil.which("snakemake")


def copy_workflow(dest):
    """A minimal copy of the workflow (code, schema, config) in ``dest``."""
    for item in ("Snakefile", "config.yaml"):
        shutil.copy(os.path.join(REPO, item), dest)
    for d in ("rules", "schemas", "configs", "gesc", "theory", "continuum", "validation", "profiles", "yade_scripts", "analysis", "report"):
        src = os.path.join(REPO, d)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(dest, d), ignore=shutil.ignore_patterns("__pycache__"))
    return dest


def runs_dem(cmd):
    """Whether ``cmd`` runs YADE or Snakemake jobs (a dry run, -n, runs none)."""
    exe = os.path.basename(str(cmd[0]))
    return exe == "yade" or (exe == "snakemake" and not {"-n", "--dry-run", "--dryrun"} & set(cmd))


def run(cmd, cwd=None, timeout=600, env=None):
    if runs_dem(cmd) and os.environ.get(_DEM_ALLOWED) == "0":
        raise AssertionError("%s runs in a test not marked dem: use a fixture of tests/conftest.py DEM_FIXTURES"
                             " or mark it @pytest.mark.dem (make test-fast must not run it)" % " ".join(cmd[:2]))
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)


def yade(*args, timeout=600):
    """``yade -n -x -j1 ARGS`` in the repository (a missing yade is a failure)."""
    exe = shutil.which("yade")
    assert exe, "yade is not installed (make test installs it with apt-get)"
    return run([exe, "-n", "-x", "-j1"] + list(args), cwd=REPO, timeout=timeout)


# ----------------------------------------------------------------------------- shared DEM work
def write_nominal_config(directory):
    """config.yaml with the config's own contact values (calibration.micro_parameters: config) in
    ``directory``: the DEM alone, no biaxial calibration needed. Returns its path."""
    text = open(os.path.join(REPO, "config.yaml")).read()
    old = "micro_parameters: calibrated"
    assert text.count(old) == 1, "config.yaml no longer says '%s'" % old
    path = os.path.join(str(directory), "config.yaml")
    with open(path, "w") as fh:
        fh.write(text.replace(old, "micro_parameters: config"))
    return path


@pytest.fixture(scope="session")
def smoke_packing(tmp_path_factory):
    """The smoke packing of seed 1 under the config's own contact law (packing.py from config.yaml with
    micro_parameters: config), shared by the DEM tests of tests/test_dem_*.py."""
    out = str(tmp_path_factory.mktemp("packing") / "seed1.txt")
    config = write_nominal_config(tmp_path_factory.mktemp("packing_config"))
    res = yade(os.path.join(REPO, "yade_scripts", "packing.py"), "--config", config, "--scale", "smoke", "--seed", "1",
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    return out


SMOKE_STUDY = ["--profile", "profiles/default", "--cores", "2", "--config", "scale=smoke"]
SMOKE_STUDY_TIMEOUT_S = 3000     # (1500 s when it ran alone; now it shares the two cores with the other tests)


def _stop(proc):
    """Stop a process started in a session of its own, and what it started."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        if proc.poll() is None:
            os.killpg(proc.pid, sig)
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                pass


@pytest.fixture(scope="session", autouse=True)
def smoke_study_started(request, tmp_path_factory):
    """The smoke study of tests/test_workflow.py, started in the background as the first test begins.

    The study is the suite's longest job (about 8 minutes on two cores) and leaves a core idle in
    its one-job stages, while the other DEM tests run one single-thread yade at a time: side by
    side they share both cores. Started only when a test selected needs it (not with -m "not dem");
    with GESC_TEST_SERIAL=1 it runs when tests/test_workflow.py needs it, as before.
    Yields (work directory, process, log file, start time) or None; the study is stopped if the
    tests end first.
    """
    if os.environ.get("GESC_TEST_SERIAL") == "1" or \
            not any("smoke_study" in getattr(item, "fixturenames", ()) for item in request.session.items):
        yield None
        return
    work = copy_workflow(str(tmp_path_factory.mktemp("study")))
    log = os.path.join(work, "pytest_smoke_study.log")
    with open(log, "w") as fh:
        proc = subprocess.Popen([snakemake_exe()] + SMOKE_STUDY, cwd=work, stdout=fh, stderr=subprocess.STDOUT,
                                start_new_session=True)
    yield work, proc, log, time.time()
    _stop(proc)


def smoke_study_result(started, tmp_path_factory):
    """(work directory, exit status, output) of the smoke study: the one started in the background
    (waited for), else run now."""
    if started is None:
        work = copy_workflow(str(tmp_path_factory.mktemp("study")))
        res = run([snakemake_exe()] + SMOKE_STUDY, cwd=work, timeout=1500)
        return work, res.returncode, res.stdout[-4000:] + res.stderr[-4000:]
    work, proc, log, t0 = started
    try:
        rc = proc.wait(timeout=max(60.0, SMOKE_STUDY_TIMEOUT_S - (time.time() - t0)))
    except subprocess.TimeoutExpired:
        _stop(proc)
        rc = "stopped after %d s" % SMOKE_STUDY_TIMEOUT_S
    with open(log) as fh:
        return work, rc, fh.read()[-8000:]


# ----------------------------------------------------------------------------- the DEM modules' shared runs
# (tests/test_dem_smoke.py, test_dem_staged.py, test_dem_builds.py: each made once per session)
def script(job):
    """The entry script of one job on a case (yade_scripts/case_cli.py)."""
    return os.path.join(REPO, "yade_scripts", {"build": "build_case.py", "steps_per_cycle": "steps_per_cycle.py",
                                                "load": "load_case.py", "creep_test": "creep_test.py",
                                                "single_loading": "single_loading.py",
                                                "build_state": "build_state.py"}[job])

@pytest.fixture(scope="session")
def nominal_config(tmp_path_factory):
    """config.yaml with the config's own contact values (no biaxial calibration needed).

    These tests check the DEM model alone; the calibrated micro-parameters are checked end to end
    in tests/test_workflow.py.
    """
    return write_nominal_config(tmp_path_factory.mktemp("config"))


def read_csv(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="session")
def built_D(smoke_packing, nominal_config, tmp_path_factory):
    out = str(tmp_path_factory.mktemp("builtD"))
    res = yade(script("build"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    return os.path.join(out, "built.yade.gz")


# ----------------------------------------------------------------------------- the smoke study
# (tests/test_workflow.py and test_workflow_reruns.py)
@pytest.fixture(scope="session")
def smoke_study(smoke_study_started, tmp_path_factory):
    """The whole smoke study (started in the background as the tests began: tests/conftest.py)."""
    assert shutil.which("yade"), "yade is not installed (make test installs it)"
    work, returncode, output = smoke_study_result(smoke_study_started, tmp_path_factory)
    assert returncode == 0, output
    res = run([snakemake_exe(), "--profile", "profiles/default", "--cores", "1", "--config", "scale=smoke",
               "--report", "results/smoke/report.html"], cwd=work, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    return work
