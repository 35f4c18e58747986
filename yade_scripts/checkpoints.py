"""Saving, loading and resuming scenes: the built model, checkpoints with a copy of the records, the
check that a saved scene is run under the config it was built with.
"""
import glob
import json
import os
import shutil

from yade import *  # noqa: F401,F403

import dem2d
from gesc.config import ConfigError
from scene import Scene, build_settings, particle_counts, restore_weight_compensation, set_cycle_damping


def save_scene(scene, path):
    """O.save with the Python side of the scene in O.tags, written atomically (tmp, then rename)."""
    O.tags["gesc_scene"] = scene.to_json()
    tmp = path.replace(".yade.gz", ".tmp.yade.gz")
    O.save(tmp)
    os.replace(tmp, path)


# the per-cycle records of a run; a copy as they stood at the last checkpoint is kept beside it
RECORD_FILES = ("history.csv", "fine.csv", "encasement.csv", "stages.csv")

RECORDS_AT, RECORDS_GLOB = "records_at_cycle_%d", "records_at_cycle_*"


def checkpoint(scene, out):
    """The scene, and beside it a copy of the records as they stand (``records_at_cycle_K/``).

    The copy is what a resume starts its records from: the workflow (Snakemake) deletes a job's
    declared outputs (history.csv, ...) before it runs the job again, so an interrupted run
    resumed by the workflow finds no records of the cycles before its checkpoint but this copy.
    The copy is made before the scene is saved and the older one removed after, so there is
    always a copy for the checkpoint on disk.
    """
    keep = os.path.join(out, RECORDS_AT % scene.cycle)
    tmp = keep + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    for f in RECORD_FILES:
        if os.path.exists(os.path.join(out, f)):
            shutil.copy2(os.path.join(out, f), os.path.join(tmp, f))
    shutil.rmtree(keep, ignore_errors=True)
    os.replace(tmp, keep)
    save_scene(scene, os.path.join(out, "checkpoint.yade.gz"))
    remove_record_copies(out, but=keep)


def remove_record_copies(out, but=None):
    for d in glob.glob(os.path.join(out, RECORDS_GLOB)):
        if d != but:
            shutil.rmtree(d, ignore_errors=True)


def restore_records(out, cycle):
    """The records of a run resumed from its checkpoint after ``cycle``, as they stood then.

    From the copy kept with the checkpoint; a checkpoint without one (written before 2026-12-17)
    keeps the records it finds (they are truncated after ``cycle``), and without those the run
    cannot be resumed.
    """
    keep = os.path.join(out, RECORDS_AT % cycle)
    if os.path.isdir(keep):
        for f in RECORD_FILES:
            if os.path.exists(os.path.join(keep, f)):
                shutil.copy2(os.path.join(keep, f), os.path.join(out, f + ".tmp"))
                os.replace(os.path.join(out, f + ".tmp"), os.path.join(out, f))
    elif not os.path.exists(os.path.join(out, "history.csv")):
        raise SystemExit("cannot resume %s: the checkpoint after cycle %d has no copy of the records (%s) and"
                         " history.csv is gone; start afresh without --resume" % (out, cycle, RECORDS_AT % cycle))


def _flat(data, prefix=""):
    """Nested dicts as {dotted key: value} (lists stay values)."""
    if not isinstance(data, dict):
        return {prefix: data}
    flat = {}
    for key, value in data.items():
        flat.update(_flat(value, "%s.%s" % (prefix, key) if prefix else str(key)))
    return flat


def check_build_settings(cfg, scene, path):
    """Refuse to load a scene under a config that differs from the one it was built with.

    Geometry, contact micro-parameters, masses and dt live in the saved scene; a run under other
    values of them would silently run the file's (or, for the mass scales, compensate the weight
    of the wrong masses). Each difference is named; a scene saved before the settings were
    recorded is loaded unchecked, with a line in the log.
    """
    built = getattr(scene, "build_settings", None)
    if built is None:
        dem2d.log("%s records no build settings (saved before they were): its config is not checked" % path)
        return
    was, now = _flat(built), _flat(build_settings(cfg, scene.case))
    differ = sorted(k for k in set(was) | set(now) if was.get(k) != now.get(k))
    if differ:
        raise ConfigError(["%s: built with %s = %r, this config has %r" % (path, k, was.get(k), now.get(k))
                           for k in differ] + ["build the case again with this config (build_case.py), or run"
                                               " with the config it was built with"])


def load_scene(path, cfg):
    """A scene saved by :func:`save_scene`, with what lives only in Python and the cycles' damping."""
    O.load(path)
    scene = Scene.from_json(O.tags["gesc_scene"])
    check_build_settings(cfg, scene, path)
    restore_weight_compensation(cfg, scene)
    set_cycle_damping(cfg)
    return scene


def load_tmp(name, cfg, scene):
    """O.loadTmp(name) with the permanent forces set again: like a file, a saved scene holds none.

    Every in-memory reload (the step calibration's candidates, the benchmark's repeats) goes
    through here, so none of them loads the mass-scaled discs at their scaled weight.
    """
    O.loadTmp(name)
    restore_weight_compensation(cfg, scene)


def resume(out, cfg):
    path = os.path.join(out, "checkpoint.yade.gz")
    if not os.path.exists(path):
        return None
    scene = load_scene(path, cfg)
    scene.resumed_from = list(scene.resumed_from) + [scene.cycle]
    dem2d.log("resumed from the checkpoint after cycle %d" % scene.cycle)
    return scene


def save_built(scene, cfg, out):
    """The equilibrated scene before any load (built.yade.gz) and its build report (built.json)."""
    save_scene(scene, os.path.join(out, "built.yade.gz"))
    write_json(os.path.join(out, "built.json"), {
        "case": scene.case, "scale": cfg["scale"], "seed": scene.seed, "dt_s": scene.dt,
        "build_wall_s": scene.build_wall_s, "build_steps": scene.build_steps,
        "zero_load_drift_mm": scene.zero_load_drift_mm, "zero_load_drift_ok": scene.drift_ok,
        "drift_window_steps": scene.drift_window_steps,
        "particles": particle_counts(scene), "bonds": len(scene.pairs)})


def write_json(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
    os.replace(tmp, path)
