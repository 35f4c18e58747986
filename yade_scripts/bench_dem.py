"""Benchmark of the DEM model: cost per step and per cycle, measured against baselines in one run.

    yade -n -x -j1 yade_scripts/bench_dem.py [--scale paper] [--case D] [--steps 2000] [--out FILE.json] \
        [--materials DIR] [--from-built results/<scale>/dem/D/seed1/built.yade.gz]

Builds (or loads) the packing of the scale, builds the case (or loads the scene that
``build_case.py`` saved: the paper-scale build is hours, worth doing once and as its
own logged job), saves the scene in memory, then
runs the same number of steps from that state:
1. naive: YADE's default collider (targetInterv=100, verletDist=-0.5), ScGeom6D with rotation
   updates, time-step safety 0.8 (the mass scaling of the small particles stays: it is part
   of the built scene; its gain is the dt ratio printed by a run with dem.*_mass_scale = 1);
2. bare: this project's engine settings, no recorders;
3. full: the same cycle loop (``loading.run_cycles``) with the recorders of a real run
   (stresses at the load peak, bond states, CSV rows once per cycle); checkpoints and the
   step-by-step cycles are left out (they cost per checkpoint, not per step).
Steps are rounded to whole cycles for 2 and 3, which alternate ``--repeats`` times (default 3)
from the same state; their medians give the overhead (one pair alone differs by several per
cent by chance on a shared machine).
It prints steps/s, dt, the physical time simulated per wall second, the recorder overhead
(goal <= 5 %), seconds per cycle at the steps per cycle a run of the config takes, and the
projected wall time of 1500 cycles. Timings on a shared machine vary by up to 2x: compare ratios within one run.
"""
import glob
import json
import os
import statistics
import sys
import tempfile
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
from gesc.config import ConfigError, exit_on_config_error, load_config  # noqa: E402
from checkpoints import load_scene, load_tmp  # noqa: E402
from loading import install_load, peak_record, run_cycles, stress_geometry, unloaded_record  # noqa: E402
from scene import build  # noqa: E402
from steps_search import count_at, steps_at_model_time, steps_per_cycle  # noqa: E402



def recorder_seconds(cfg, scene, repeats=3):
    """CPU seconds of one cycle's recording (stresses at the peak and at the cycle's end, bonds, CSV rows),
    median of ``repeats``."""
    import recorders as rec
    geometry = stress_geometry(cfg, scene)
    log = rec.CsvLog(os.path.join(tempfile.mkdtemp(prefix="bench_rec_"), "history.csv"), rec.HISTORY_COLUMNS)
    times = []
    for _ in range(repeats):
        c0 = time.process_time()
        peak = peak_record(scene, geometry)
        broken, _ = rec.bond_state(scene.pairs)
        unloaded = unloaded_record(scene, geometry)
        log.append([dict(peak, cycle=1, settlement_residual_mm=0.0, broken_bonds=broken, elapsed_s=0.0, **unloaded)])
        times.append(time.process_time() - c0)
    return statistics.median(times)


def timed(steps):
    t = time.time()
    O.run(steps, True)
    return steps / (time.time() - t)


def main(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="bench_dem.py")
    ap.add_argument("--scale", default="paper")
    ap.add_argument("--case", default="D")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=3, help="bare and full runs, alternated (medians reported)")
    ap.add_argument("--out", default=None)
    ap.add_argument("--from-built", default=None,
                    help="start from a scene saved by build_case.py (of this scale and case) instead"
                         " of building it here; the build's own wall time is then read from the file")
    ap.add_argument("--materials", default=None,
                    help="material calibration directory whose micro-parameters to use (default: results/<scale>/materials;"
                         " linear contacts of radius-independent stiffness carry over between gradations)")
    a = ap.parse_args(argv)
    cfg = load_config(None, a.scale)
    cal_dir = a.materials or os.path.join(REPO, "results", a.scale, "materials")
    try:       # the calibrated micro-parameters when the scale has them, as a real run
        cfg, micro = with_micro_parameters(cfg, cal_dir)
        micro_source = ("material calibration %s" % cal_dir if cfg["calibration"]["micro_parameters"] == "calibrated"
                        else "config")
    except ConfigError:
        micro_source = "config (no material calibration files in %s)" % cal_dir
    if a.repeats < 1:
        raise ConfigError(["--repeats %r: must be >= 1" % a.repeats])
    if a.from_built and not os.path.exists(a.from_built):
        raise ConfigError(["--from-built %r: no such file (build_case.py writes it)" % a.from_built])
    packing = os.path.join(REPO, "results", a.scale, "packing", "seed%d.txt" % a.seed)
    if not a.from_built and not os.path.exists(packing):
        dem2d.log("bench: building the %s packing first" % a.scale)
        os.system("yade -n -x -j1 %s --scale %s --seed %d --out %s > /dev/null 2>&1" % (
            os.path.join(REPO, "yade_scripts", "packing.py"), a.scale, a.seed, packing))
    # the count a run of this config takes, chosen as a loading run chooses it (dem.steps_per_cycle_source)
    spc_choice = argparse.Namespace(steps_per_cycle=None, steps_file=None)
    spc = steps_per_cycle(cfg, spc_choice)
    spc_source = spc_choice.steps_per_cycle_source
    if a.from_built:
        scene = load_scene(a.from_built, cfg)
        if scene.case != a.case or scene.seed != a.seed:
            raise ConfigError(["--from-built %s: holds case %s seed %d, not case %s seed %d"
                               % (a.from_built, scene.case, scene.seed, a.case, a.seed)])
        build_s = scene.build_wall_s
    else:
        t0 = time.time()
        scene = build(cfg, a.case, packing, a.seed)
        build_s = time.time() - t0
    spc = count_at(cfg, spc, scene.dt)     # (dem.steps_per_cycle_source: model_time: from the scene's dt)
    install_load(cfg, scene, spc)
    O.saveTmp("bench")
    n = a.steps
    particles = sum(1 for b in O.bodies if b.shape.__class__.__name__ == "Sphere")

    # 1. naive engines from the same state
    coll = O.engines[[e.label for e in O.engines].index("collider")]
    coll.targetInterv, coll.verletDist = 100, -0.5
    O.engines[[e.label for e in O.engines].index("interactionLoop")].geomDispatcher.functors[0].updateRotations = True
    ts = O.engines[[e.label for e in O.engines].index("timestepper")]
    ts.timestepSafetyCoefficient = 0.8
    dt_tuned = O.dt
    dem2d.freeze_timestep()
    dt_naive_safety = O.dt
    runs_before = coll.numAction
    naive_rate = timed(n)
    naive_collider = coll.numAction - runs_before

    # 2. bare: this project's settings, the same cycle loop without recorders, and
    # 3. full: the real cycle loop (loading.run_cycles) with its recorders (no checkpoints, no
    #    step-by-step cycles: those cost per checkpoint, not per step).
    # Both from the same saved state, --repeats times, in alternating order: on a shared machine one pair
    # of runs differs by several per cent by chance; the medians are reported.
    cycles = max(1, n // spc)
    run_cfg = dict(cfg, dem=dict(cfg["dem"], checkpoint_every_cycles=10 ** 9, fine_record_cycles=[]))
    bare_rates, full_rates, bare_cpu, full_cpu, bare_collider = [], [], [], [], None
    def bare_run():
        nonlocal bare_collider
        load_tmp("bench", cfg, scene)
        coll = O.engines[[e.label for e in O.engines].index("collider")]
        runs_before = coll.numAction
        scene.cycle, scene.loading_wall_s = 0, 0.0
        t_bare, c_bare = time.time(), time.process_time()
        run_cycles(cfg, scene, spc, cycles, None, bare=True)
        bare_rates.append(cycles * spc / (time.time() - t_bare))
        bare_cpu.append(cycles * spc / (time.process_time() - c_bare))
        if bare_collider is None:
            bare_collider = coll.numAction - runs_before

    def full_run():
        load_tmp("bench", cfg, scene)
        scene.cycle, scene.loading_wall_s = 0, 0.0
        t_start, c_start = time.time(), time.process_time()
        run_cycles(run_cfg, scene, spc, cycles, tempfile.mkdtemp(prefix="bench_"))
        full_rates.append(cycles * spc / (time.time() - t_start))
        full_cpu.append(cycles * spc / (time.process_time() - c_start))

    for rep in range(a.repeats):
        for run in ((bare_run, full_run) if rep % 2 == 0 else (full_run, bare_run)):   # order alternates
            run()
        dem2d.log("bench: repeat %d of %d: bare %.1f, full %.1f steps per wall s; %.1f, %.1f per CPU s" % (
            rep + 1, a.repeats, bare_rates[-1], full_rates[-1], bare_cpu[-1], full_cpu[-1]))
    bare_rate, full_rate = statistics.median(bare_rates), statistics.median(full_rates)
    # the recorders' own work in one cycle, timed directly on the final state (no run-to-run noise)
    rec_s = recorder_seconds(run_cfg, scene)

    per_cycle = spc / full_rate
    report = {
        "scale": a.scale, "case": a.case, "particles": particles, "interactions": len(O.interactions),
        "threads": O.numThreads, "steps_measured": n, "build_s": build_s, "from_built": a.from_built,
        "build_steps": scene.build_steps,
        "naive": {"steps_per_s": naive_rate, "dt_s": dt_naive_safety, "collider_runs": naive_collider},
        "bare": {"steps_per_s": bare_rate, "dt_s": dt_tuned, "collider_runs": bare_collider,
                 "steps_per_s_each": bare_rates},
        "full": {"steps_per_s": full_rate, "dt_s": dt_tuned, "steps_per_s_each": full_rates},
        "repeats": a.repeats, "steps_per_run": cycles * spc,
        "recorder_overhead_pct_each": [100.0 * (b / f_ - 1.0) for b, f_ in zip(bare_rates, full_rates, strict=True)],
        "cpu_steps_per_s": {"bare": statistics.median(bare_cpu), "full": statistics.median(full_cpu),
                            "bare_each": bare_cpu, "full_each": full_cpu},
        "recorder_overhead_cpu_pct": 100.0 * (statistics.median(bare_cpu) / statistics.median(full_cpu) - 1.0),
        "recorder_cpu_s_per_cycle": rec_s,
        "recorder_share_of_cycle_pct": 100.0 * rec_s / (spc / statistics.median(bare_cpu)),
        "recorder_overhead_pct": 100.0 * (bare_rate / full_rate - 1.0),
        "physical_time_per_wall_s_gain_vs_naive": (bare_rate * dt_tuned) / (naive_rate * dt_naive_safety),
        "steps_per_cycle": spc, "steps_per_cycle_source": spc_source, "micro_parameters": micro_source,
        "seconds_per_cycle": per_cycle, "projected_1500_cycles_h": 1500 * per_cycle / 3600.0,
        # the same rate at the search's other model times per cycle (count = T / dt)
        "projected_1500_cycles_h_at": {"%g s" % T: 1500 * steps_at_model_time(T, dt_tuned) / full_rate / 3600.0
                                       for T in cfg["dem"]["step_calibration"]["candidates_s"]},
    }
    # the step counts other scales calibrated (a finer scale needs at least as many: more grain layers)
    others = {}
    for path in sorted(glob.glob(os.path.join(REPO, "results", "*", "steps_per_cycle.json"))):
        sc = os.path.basename(os.path.dirname(os.path.dirname(path)))
        if sc != a.scale:
            with open(path) as fh:
                st = json.load(fh)
            others[sc] = {"steps_per_cycle": st["steps_per_cycle"], "converged": st.get("converged"),
                          "cycle_model_time_s": st.get("cycle_model_time_s"),
                          "projected_1500_cycles_h": 1500 * st["steps_per_cycle"] / full_rate / 3600.0}
    report["steps_per_cycle_of_other_scales"] = others
    lines = [
        "DEM benchmark, %s scale, case %s: %d discs, %d interactions, %d thread(s), %d steps each,"
        " micro-parameters from %s" % (a.scale, a.case, particles, report["interactions"], O.numThreads, n,
                                       micro_source),
        "  build: %.0f s, %d steps%s" % (build_s, scene.build_steps,
                                        " (read from %s)" % a.from_built if a.from_built else ""),
        "  naive engines : %8.1f steps/s  dt %.3g s  collider runs %d" % (naive_rate, dt_naive_safety, naive_collider),
        "  bare (tuned)  : %8.1f steps/s  dt %.3g s  collider runs %d" % (bare_rate, dt_tuned, bare_collider),
        "  full recorders: %8.1f steps/s  overhead %.1f %% (goal <= 5 %%; medians of %d alternated runs of %d"
        " steps, each: %s %%)" % (full_rate, report["recorder_overhead_pct"], a.repeats, cycles * spc,
                                  ", ".join("%.1f" % x for x in report["recorder_overhead_pct_each"])),
        "  in CPU time: bare %.1f, full %.1f steps/s: overhead %.1f %%; the recorders' own work, timed alone:"
        " %.3f s per cycle = %.2f %% of a cycle" % (report["cpu_steps_per_s"]["bare"], report["cpu_steps_per_s"]["full"],
                                                  report["recorder_overhead_cpu_pct"], rec_s,
                                                  report["recorder_share_of_cycle_pct"]),
        "  physical time per wall second, tuned / naive: %.2fx" % report["physical_time_per_wall_s_gain_vs_naive"],
        "  steps per cycle %d (%s): %.1f s per cycle, 1500 cycles -> %.1f h per case" % (
            spc, spc_source, per_cycle, report["projected_1500_cycles_h"]),
        "  1500 cycles at other steps per cycle: " + ", ".join(
            "%s -> %.1f h" % kv for kv in report["projected_1500_cycles_h_at"].items()),
    ] + ["  steps per cycle searched at the %s scale: %d (%s s per cycle, converged: %s) -> 1500 cycles here"
         " %.1f h per case" % (sc, o["steps_per_cycle"], o["cycle_model_time_s"], o["converged"],
                               o["projected_1500_cycles_h"]) for sc, o in others.items()]
    sys.stderr.write("\n".join(lines) + "\n")
    if a.out:
        with open(a.out, "w") as fh:
            json.dump(report, fh, indent=1)


if AS_SCRIPT:
    exit_on_config_error(main, sys.argv[1:])
