import os
import shutil
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPO)

DEBIAN_PYTHON = "/usr/bin/python3"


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
    for d in ("rules", "schemas", "gesc", "theory", "profiles", "yade_scripts", "analysis", "report"):
        src = os.path.join(REPO, d)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(dest, d), ignore=shutil.ignore_patterns("__pycache__"))
    return dest


def run(cmd, cwd=None, timeout=600, env=None):
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
