"""Reading a DEM run's files; an incomplete run is refused, never mistaken for a good one."""
import json
import os

import pandas as pd

from gesc.dem_files import ENCASEMENT_COLUMNS, HISTORY_COLUMNS, HISTORY_COLUMNS_ADDED


STAGE_COLUMNS_READ = ["cycle", "level", "plate_force_N", "settlement_mm", "level_steps", "at_rest"]


class IncompleteRun(RuntimeError):
    pass


def read_run(run_dir):
    """run.json of a finished run (raises :class:`IncompleteRun` otherwise)."""
    return _read_complete_json(run_dir, "run.json", "run")


def _read_complete_json(run_dir, name, what):
    path = os.path.join(run_dir, name)
    if not os.path.exists(path):
        raise IncompleteRun("%s has no %s: the %s did not finish" % (run_dir, name, what))
    with open(path) as fh:
        info = json.load(fh)
    if not info.get("complete"):
        raise IncompleteRun("%s: %s does not say complete" % (run_dir, name))
    return info


def read_single_loading(path):
    """single_loading.json of a finished single loading (single_loading.py), given its directory or
    the file itself; raises :class:`IncompleteRun` otherwise."""
    if os.path.isdir(path):
        return _read_complete_json(path, "single_loading.json", "single loading")
    return _read_complete_json(os.path.dirname(path) or ".", os.path.basename(path), "single loading")


def read_single_loading_tenths(path):
    """single_loading.csv of a single loading (its rows tenth by tenth: phase, load_fraction, ...)
    as a DataFrame, given its directory or its single_loading.json; None if it has none."""
    csv = os.path.join(path if os.path.isdir(path) else os.path.dirname(path) or ".", "single_loading.csv")
    return pd.read_csv(csv) if os.path.exists(csv) else None


def read_creep(run_dir):
    """(creep.json, creep.csv as a DataFrame) of a finished creep test or zero-load hold
    (creep_test.py; raises :class:`IncompleteRun` otherwise)."""
    info = _read_complete_json(run_dir, "creep.json", "creep test")
    return info, pd.read_csv(os.path.join(run_dir, "creep.csv"))


def steps_per_cycle_source(run):
    """Where a run's steps per cycle came from, as its run.json says (format 1, before 2026-12-17, did not say)."""
    return run.get("steps_per_cycle_source", "not recorded (run.json format %d)" % run_format_version(run))


def run_format_version(run):
    """The layout of a run.json: its ``format_version``; 2 for a file with the count's source but no
    version, 1 for one with neither (written before 2026-12-17)."""
    if "format_version" in run:
        return int(run["format_version"])
    return 2 if "steps_per_cycle_source" in run else 1


def _history_csv(run_dir):
    """history.csv with every documented column (raises :class:`IncompleteRun` otherwise; the columns
    added since, absent from an earlier run's file, are read as NaN)."""
    df = pd.read_csv(os.path.join(run_dir, "history.csv"))
    missing = [c for c in HISTORY_COLUMNS if c not in df.columns and c not in HISTORY_COLUMNS_ADDED]
    if missing:
        raise IncompleteRun("%s/history.csv lacks columns %s" % (run_dir, missing))
    for c in HISTORY_COLUMNS_ADDED:
        if c not in df.columns:
            df[c] = float("nan")
    return df


def read_history(run_dir):
    run = read_run(run_dir)
    df = _history_csv(run_dir)
    if len(df) != run["cycles"] or list(df["cycle"]) != list(range(1, run["cycles"] + 1)):
        raise IncompleteRun("%s/history.csv has %d rows for %d cycles" % (run_dir, len(df), run["cycles"]))
    return df


def read_history_so_far(run_dir):
    """history.csv of a run that may still be going (or was stopped): the cycles recorded so far.

    For looking at a long run before it ends (``extrapolation_check --so-far``); the study's
    steps use :func:`read_history`, which refuses such a run.
    """
    df = _history_csv(run_dir)
    if df.empty:
        raise IncompleteRun("%s/history.csv has no cycle yet" % run_dir)
    if list(df["cycle"]) != list(range(1, len(df) + 1)):
        raise IncompleteRun("%s/history.csv: the cycles are not 1, 2, ... %d" % (run_dir, len(df)))
    return df


def read_encasement(run_dir):
    read_run(run_dir)
    df = pd.read_csv(os.path.join(run_dir, "encasement.csv"))
    missing = [c for c in ENCASEMENT_COLUMNS if c not in df.columns]
    if missing:
        raise IncompleteRun("%s/encasement.csv lacks columns %s" % (run_dir, missing))
    return df


def read_stages(run_dir, run):
    """stages.csv of a finished staged run, or None for a continuous run (``run``: its run.json).

    A staged run without the file, or without the columns the readers use, is refused (runs
    made before 2026-12-16 have no ``rest_tolerance_mm``, which nothing reads).
    """
    if run.get("loading_protocol") != "staged":
        return None
    path = os.path.join(run_dir, "stages.csv")
    if not os.path.exists(path):
        raise IncompleteRun("%s: a staged run without stages.csv" % run_dir)
    df = pd.read_csv(path)
    missing = [c for c in STAGE_COLUMNS_READ if c not in df.columns]
    if missing:
        raise IncompleteRun("%s/stages.csv lacks columns %s" % (run_dir, missing))
    return df
