"""Wall time of each stage of a study, from Snakemake's benchmark files (``make bench``)."""
import glob
import os
import sys

import pandas as pd


def stage_times(results_dir):
    rows = []
    for path in sorted(glob.glob(os.path.join(results_dir, "benchmarks", "*.tsv"))):
        df = pd.read_csv(path, sep="\t")
        rows.append({"job": os.path.basename(path)[:-4], "wall_s": float(df["s"].iloc[0]),
                     "cpu_s": float(df["cpu_time"].iloc[0]) if "cpu_time" in df else float("nan"),
                     "max_rss_mb": float(df["max_rss"].iloc[0]) if "max_rss" in df else float("nan")})
    return pd.DataFrame(rows)


def main(argv=None):
    argv = argv if argv is not None else sys.argv[1:]
    results_dir = argv[0] if argv else "results/quick"
    df = stage_times(results_dir)
    if df.empty:
        print("no benchmark files under %s/benchmarks: run the study first" % results_dir)
        return 1
    print(df.to_string(index=False, float_format=lambda v: "%.1f" % v))
    print("sum of job wall times: %.1f s (jobs run side by side on the cores)" % df["wall_s"].sum())
    # CPU time is what a job consumed, not the time it waited for a core; it still grows when the
    # host slows the cores (steal, shared caches), so it is no estimate for a different machine
    print("sum of job CPU times: %.1f s; / 2 cores = %.1f s (the wall time this CPU work needs on two cores"
          " with no waiting, at this run's speed per CPU second)" % (df["cpu_s"].sum(), df["cpu_s"].sum() / 2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
