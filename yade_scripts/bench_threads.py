"""The loading's step rate of one built scene at the thread count YADE was started with.

    yade -n -x -jN yade_scripts/bench_threads.py [--config FILE] [--scale SCALE] --from-built FILE \
        --out FILE.json [--materials DIR] [--set KEY=VALUE ...] [--steps 1500] [--repeats 3]

Loads the scene of case D that ``build_case.py`` saved, installs the cyclic plate load as a loading run does,
and runs ``--steps`` steps of it ``--repeats`` times from the same state (the first cycle's rise),
with this project's engine settings and no recorders. It writes the median steps per wall second
and per CPU second, with the thread count (``O.numThreads``), the discs and the interactions.
The target ``bench_threads`` (``make bench-threads``) runs it at one and two threads on a quick and a
paper-scale build and puts the four side by side (``python -m validation.bench_threads``).
"""
import json
import os
import statistics
import sys
import time

# `from yade import *` rebinds __name__ (to "yade"): whether this file runs as the script is read first
AS_SCRIPT = __name__ == "__main__"
REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

from yade import *  # noqa: E402,F401,F403

import dem2d  # noqa: E402
from gesc.calibration import with_micro_parameters  # noqa: E402
from gesc.config import ConfigError, exit_on_config_error, for_case, load_config  # noqa: E402
from checkpoints import load_scene, load_tmp  # noqa: E402
from loading import install_load  # noqa: E402
from steps_search import count_at, steps_per_cycle  # noqa: E402


def main(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="bench_threads.py")
    ap.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    ap.add_argument("--scale", default=None)
    ap.add_argument("--from-built", required=True, help="a scene saved by build_case.py (of this scale)")
    ap.add_argument("--materials", default=None, help="calibration directory (default: results/<scale>/materials)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a config setting of the build (a model variant's, as build_case.py had it)")
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    if a.steps < 1 or a.repeats < 1:
        raise ConfigError(["--steps %r, --repeats %r: each must be >= 1" % (a.steps, a.repeats)])
    if not os.path.exists(a.from_built):
        raise ConfigError(["--from-built %r: no such file (build_case.py writes it)" % a.from_built])
    cfg = load_config(a.config, a.scale, settings=a.set)
    scene_case = "D"
    cfg = for_case(cfg, scene_case)
    cfg, _ = with_micro_parameters(cfg, a.materials or os.path.join(REPO, "results", cfg["scale"], "materials"))
    scene = load_scene(a.from_built, cfg)
    if scene.case != scene_case:
        raise ConfigError(["--from-built %s: holds case %s, not D" % (a.from_built, scene.case)])
    spc = count_at(cfg, steps_per_cycle(cfg, argparse.Namespace(steps_per_cycle=None, steps_file=None)), scene.dt)
    install_load(cfg, scene, spc)
    O.saveTmp("bench_threads")
    wall, cpu = [], []
    for k in range(a.repeats):
        load_tmp("bench_threads", cfg, scene)
        t, c = time.time(), time.process_time()
        O.run(a.steps, True)
        wall.append(a.steps / (time.time() - t))
        cpu.append(a.steps / (time.process_time() - c))
        dem2d.log("bench_threads: repeat %d of %d: %.1f steps per wall s (%d threads)" % (
            k + 1, a.repeats, wall[-1], O.numThreads))
    report = {"scale": cfg["scale"], "case": scene.case, "from_built": a.from_built, "threads": O.numThreads,
              "particles": sum(1 for b in O.bodies if b.shape.__class__.__name__ == "Sphere"),
              "interactions": len(O.interactions), "dt_s": O.dt, "steps": a.steps, "repeats": a.repeats,
              "steps_per_cycle": spc, "steps_per_s": statistics.median(wall), "steps_per_s_each": wall,
              "steps_per_cpu_s": statistics.median(cpu)}
    with open(a.out, "w") as fh:
        json.dump(report, fh, indent=1)
    dem2d.log("bench_threads: %s, %d discs, %d threads: %.1f steps/s (median of %d runs of %d steps)" % (
        cfg["scale"], report["particles"], O.numThreads, report["steps_per_s"], a.repeats, a.steps))


if AS_SCRIPT:
    exit_on_config_error(main, sys.argv[1:])
