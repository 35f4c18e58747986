"""YADE's speed-up at two threads, side by side on a quick and a paper-scale build, and what it implies.

    python -m validation.bench_threads RUN.json ... [--out-json FILE] [--out-md FILE] [--cores 16]
    python -m validation.bench_threads --publish REPORT.json --command "make bench-threads ..."

``--publish`` copies a report with its commit, date and machine to docs/data/bench/threads.json,
the record the performance page's table is made from (``make docs``).

Each RUN.json is one ``yade_scripts/bench_threads.py`` run (one scene, one thread count). Per scene:
the step rate at each thread count, the speed-up over one thread, the parallel fraction p that a
two-thread speed-up S implies by Amdahl's law (S = 1 / ((1 - p) + p / 2), so p = 2 (1 - 1/S)), and
what that p gives on ``--cores`` threads: an upper bound, since a speed-up measured at two threads
says nothing of the memory bandwidth and the load balance at sixteen. The time per cycle is the
scene's steps per cycle (the loading run's count at its model time) over the step rate.
"""
import argparse
import json
import os
import sys

RECORD = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs", "data", "bench",
                      "threads.json")

CYCLES = 1500   # the paper's


def amdahl_fraction(speedup_2):
    """The parallel fraction p of Amdahl's law from the speed-up at two threads (p = 2 (1 - 1/S))."""
    return 2.0 * (1.0 - 1.0 / speedup_2)


def amdahl_speedup(p, threads):
    """Amdahl's law: the speed-up on ``threads`` threads of work whose fraction ``p`` runs in parallel."""
    return 1.0 / ((1.0 - p) + p / threads)


def _range(run):
    each = run.get("steps_per_s_each") or [run["steps_per_s"]]
    return [min(each), max(each)]


def summarise(runs, cores=16):
    """One row per scene (by scale): the rates at 1 and 2 threads and the projection to ``cores``."""
    by_scale = {}
    for r in runs:
        by_scale.setdefault(r["scale"], {})[int(r["threads"])] = r
    rows = []
    for scale, at in by_scale.items():
        if 1 not in at or 2 not in at:
            raise ValueError("bench_threads: the %s scene needs a run at 1 and at 2 threads (has %s)"
                             % (scale, sorted(at)))
        one, two = at[1], at[2]
        s2 = two["steps_per_s"] / one["steps_per_s"]
        p = min(max(amdahl_fraction(s2), 0.0), 1.0)
        s_n = amdahl_speedup(p, cores)
        spc = one["steps_per_cycle"]
        rows.append({
            "scale": scale, "particles": one["particles"], "interactions": one["interactions"],
            "steps_per_cycle": spc, "steps_per_s_1": one["steps_per_s"], "steps_per_s_2": two["steps_per_s"],
            "steps_per_s_1_range": _range(one), "steps_per_s_2_range": _range(two),
            "speedup_2": s2, "parallel_fraction": p, "cores": cores, "speedup_cores": s_n,
            "s_per_cycle_1": spc / one["steps_per_s"], "s_per_cycle_2": spc / two["steps_per_s"],
            "s_per_cycle_cores": spc / (one["steps_per_s"] * s_n),
            "h_%d_cycles_1" % CYCLES: CYCLES * spc / one["steps_per_s"] / 3600.0,
            "h_%d_cycles_2" % CYCLES: CYCLES * spc / two["steps_per_s"] / 3600.0,
            "h_%d_cycles_cores" % CYCLES: CYCLES * spc / (one["steps_per_s"] * s_n) / 3600.0,
        })
    return rows


def markdown(rows):
    cores = rows[0]["cores"] if rows else 16
    head = ("| scene | discs | steps per cycle | steps/s, 1 thread (the repeats) | 2 threads | speed-up | parallel fraction |"
            " s per cycle, 1 / 2 threads | %d threads (Amdahl) | 1500 cycles, h: 1 / 2 / %d threads |" % (cores, cores))
    lines = [head, "|" + "---|" * 10]
    for r in rows:
        lines.append("| %s, case D | %d | %d | %.1f (%.1f–%.1f) | %.1f (%.1f–%.1f) | %.2f | %.2f | %.1f / %.1f | %.2f× → %.1f s |"
                     " %.0f / %.0f / %.0f |" % (
            r["scale"], r["particles"], r["steps_per_cycle"], r["steps_per_s_1"], *r["steps_per_s_1_range"],
            r["steps_per_s_2"], *r["steps_per_s_2_range"],
            r["speedup_2"], r["parallel_fraction"], r["s_per_cycle_1"], r["s_per_cycle_2"], r["speedup_cores"],
            r["s_per_cycle_cores"], r["h_1500_cycles_1"], r["h_1500_cycles_2"], r["h_1500_cycles_cores"]))
    return "\n".join(lines) + "\n"


def publish(report_path, command, record=RECORD):
    """The report with its provenance and the command that made it, as the committed record."""
    from analysis.provenance import provenance
    with open(report_path) as fh:
        report = json.load(fh)
    report.update(provenance(), command=command)
    os.makedirs(os.path.dirname(record), exist_ok=True)
    with open(record, "w") as fh:
        json.dump(report, fh, indent=1)
    return record


def record_table(record=RECORD):
    """The performance page's table from the committed record, with its command and provenance."""
    with open(record) as fh:
        report = json.load(fh)
    return markdown(report["rows"]) + "\n`%s`; commit %s; %s; %s.\n" % (
        report["command"], report["commit"], report["date"], report["machine"])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m validation.bench_threads", description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--publish", default=None, metavar="REPORT.json")
    ap.add_argument("--command", default="make bench-threads")
    ap.add_argument("--cores", type=int, default=16)
    ap.add_argument("--out-json", default=None)
    ap.add_argument("--out-md", default=None)
    a = ap.parse_args(argv)
    if a.publish:
        sys.stdout.write("bench_threads: the record is %s\n" % publish(a.publish, a.command))
        return
    if not a.runs:
        raise SystemExit("bench_threads: give the runs' RUN.json files (or --publish REPORT.json)")
    if a.cores < 2:
        raise SystemExit("bench_threads: --cores %r: must be >= 2" % a.cores)
    runs = []
    for path in a.runs:
        with open(path) as fh:
            runs.append(json.load(fh))
    try:
        rows = summarise(runs, a.cores)
    except ValueError as err:
        raise SystemExit(str(err)) from None
    table = markdown(rows)
    sys.stdout.write(table)
    if a.out_json:
        with open(a.out_json, "w") as fh:
            json.dump({"rows": rows, "runs": runs}, fh, indent=1)
    if a.out_md:
        with open(a.out_md, "w") as fh:
            fh.write(table)


if __name__ == "__main__":
    main()
